#pragma once
// Body force rho g of eq. 1 on soil, and M g on moving rigid bodies (eq. 14).
#include "state/effect.hpp"
#include "scene/scene.hpp"

namespace sph {

class Gravity : public Effect {
 public:
  explicit Gravity(const Scene& scene) : g_(scene.gravity) {}
  std::string name() const override { return "gravity"; }
  void forces(State& s) override;
  void body_forces(State& s) override;
  double potential_energy(const State& s) const override;

 private:
  Vec2 g_;
};

}  // namespace sph
