#pragma once
// Viscous (mass-proportional) damping a -= c v for settling phases (dynamic relaxation), on soil
// and moving bodies, active until a scene-set time. Not physics: a scene uses it to reach a static
// state, and the summary reports the energy it removed.
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <cmath>

namespace sph {

class Damping : public Effect {
 public:
  explicit Damping(const Scene& scene);
  std::string name() const override { return "damping"; }
  void forces(State& s) override;
  void body_forces(State& s) override;
  double stable_dt(const State&) const override;
  double release_time() const override { return std::isfinite(until_) ? until_ : 0.0; }

 private:
  double c_ = 0;      // 1/s
  double until_ = 0;  // s
  bool bodies_ = true;
};

}  // namespace sph
