#pragma once
// Periodic soil box as a ghost layer: every soil particle within the kernel support of a box edge
// (plus the neighbour list's skin) gets an image shifted by the period (and a corner image near two edges). An image copies its
// source's velocity, stress, mass and density, so the SPH sums (eqs 2, 10-12) see an unbounded,
// periodic continuum: no boundary error (the MMS case V1 needs exactly that).
// Section [periodic]: min = [x, y] (m, the box corner; default domain.min), period = [Lx, Ly] (m).
// Positions are wrapped back into the box in the drift hook (x0 keeps the unwrapped origin).
#include "state/effect.hpp"
#include "scene/scene.hpp"

namespace sph {

class PeriodicBox : public Effect {
 public:
  explicit PeriodicBox(const Scene& scene);
  std::string name() const override { return "boundary.periodic"; }
  void initialise(State& s) override;  // checks the soil tiles the box
  void after_kick(State& s) override;  // images take the half-step velocities
  void drift(State& s, double dt) override;  // wraps positions into the box
  void prepare(State& s) override;     // images of the new positions and fields
  void save(std::ostream& o) const override;  // the image shifts (the set outlives a step with a skin)
  void restore(std::istream& i) override;

 private:
  void build(State& s, bool positions);
  std::string file_;
  double dx_;
  Vec2 lo_, period_;
  std::vector<Vec2> shift_;  // per ghost: the period shift added to its source's position
};

}  // namespace sph
