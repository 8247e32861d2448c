#pragma once
// Effect `forces.body_push` ([body_push]): a horizontal load on named rigid bodies that grows
// linearly in time, P(t) = start + rate t (N/m in total), shared equally by the bodies and applied
// to each at the midpoint of its back face (the outline edge facing -direction), so the moment it
// puts on a stack is that of a uniform pressure over the stack's back. A verification load (case
// wall_push): it stands in for a thrust whose size is known exactly at every instant.
//   bodies    = ["block1", ...]  names of [[bodies]], not fixed
//   start     N/m, >= 0, default 0: the total at t = 0
//   rate      N/m/s, >= 0: how fast the total grows
//   direction [x, y], default [1, 0]: the load's direction (normalised)
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace sph {

class BodyPush : public Effect {
 public:
  explicit BodyPush(const Scene& scene);
  std::string name() const override { return "forces.body_push"; }
  void initialise(State& s) override;
  void body_forces(State& s) override;
  bool adds_energy() const override { return true; }  // it does work on the bodies
  double total(double t) const { return start_ + rate_ * t; }

 private:
  std::vector<std::string> names_;
  std::vector<std::size_t> bodies_;
  std::vector<Vec2> points_;  // the back faces' midpoints, body frame
  double start_ = 0, rate_ = 0;
  Vec2 direction_ = Vec2(1, 0);
  std::string file_;
};

}  // namespace sph
