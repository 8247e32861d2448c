#pragma once
// Effect `rigid_bodies` ([[bodies]]): rigid blocks with full 2D degrees of freedom (eqs 14-18).
// Mass, centre of mass and moment of inertia per unit thickness come from the polygon and the
// material density. The body's force and torque (eqs 16-17) are summed by the contact effects
// through RigidBodies::add_force, and gravity / damping add to them directly, so this effect only
// integrates: kick V += F/M dt/2, Omega += T/I dt/2 (eqs 14-15) in both half kicks of the
// leapfrog, drift R += V dt, theta += Omega dt, then places the boundary particles rigidly
// (eq. 18: x_i = R + Rot(theta) r_i, v_i = V + Omega x (x_i - R)). In 2D the rotation update is
// exact for the half-step Omega, so |Omega| and particle distances are kept to round-off.
#include "body/body_spec.hpp"
#include "state/effect.hpp"
#include "scene/scene.hpp"

namespace sph {

class RigidBodiesEffect : public Effect {
 public:
  explicit RigidBodiesEffect(const Scene& scene);
  std::string name() const override { return "rigid_bodies"; }
  // A body shaken by a prescribed acceleration does work on what it carries: the energy guard
  // cannot judge such a run (as with forces.base_motion).
  bool adds_energy() const override;
  void initialise(State& s) override;
  // Called by the time loop (run/simulation.cpp), not through the generic hooks, because the bodies
  // are sub-cycled: begin_step fixes which bodies move in this step (a held body takes part in a
  // whole step or not at all), kick_bodies adds half_dt * (fast + slow) force / mass (eqs 14-17) and,
  // with `place`, sets the particles' velocities from it; move_bodies advances com and angle and
  // places the particles. A sub-step's kicks need not place: move_bodies places right after the
  // first, and the next sub-step's move after the last (only the step's last kick must).
  void begin_step(const State& s);
  void kick_bodies(State& s, double half_dt, bool place);
  void move_bodies(State& s, double dt);

  // Sets every boundary particle's position and velocity from its body (eq. 18).
  static void place_particles(RigidBodies& r);
  static void place_particles(RigidBodies& r, std::size_t body);

 private:
  void check_overlaps(const std::string& file) const;
  void check_soil_inside(const State& s) const;
  bool soil_contact_ = false;  // contact.soil_block: soil meets the bodies that are not walls
  std::vector<BodySpec> specs_;
  std::vector<bool> active_;   // bodies that move in the current step
  std::vector<double> density_;
};

}  // namespace sph
