#pragma once
// A clamp: the soil particles that start inside a rectangle ([clamp] min, max) are held where they
// are (velocity zero at every kick, so they never move) while they keep their place in every SPH
// sum, so the free part of the body meets a built-in end through its own material, as in the
// oscillating plate of Gray, Monaghan & Swift (2001) whose root is held in a clamp region.
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace sph {

class Clamp : public Effect {
 public:
  explicit Clamp(const Scene& scene);
  std::string name() const override { return "boundary.clamp"; }
  void initialise(State& s) override;
  void kick(State& s, double half_dt) override;
  void soil_removed(State& s, const std::vector<std::size_t>& new_index, std::size_t old_count) override;

  const std::vector<std::size_t>& held() const { return held_; }

 private:
  std::string file_;
  Vec2 lo_ = Vec2::Zero(), hi_ = Vec2::Zero();
  std::vector<std::size_t> held_;  // soil indices
};

}  // namespace sph
