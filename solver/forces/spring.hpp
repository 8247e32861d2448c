#pragma once
// Linear spring on every soil particle, a = -w^2 (x - x0 - offset): turns each particle into a
// harmonic oscillator about x0 + offset. A verification effect (the leapfrog's order in dt through
// the real time loop, case V1); no physical soil feels it. Section [spring]: angular_frequency
// (rad/s), offset = [dx, dy] (m, the rest position relative to the initial one).
#include "state/effect.hpp"
#include "scene/scene.hpp"

namespace sph {

class Spring : public Effect {
 public:
  explicit Spring(const Scene& scene);
  std::string name() const override { return "forces.spring"; }
  void forces(State& s) override;
  double stable_dt(const State& s) const override;
  double potential_energy(const State& s) const override;

 private:
  double w_ = 0;
  Vec2 offset_ = Vec2::Zero();
};

}  // namespace sph
