#pragma once
// An effect is one piece of physics a scene asks for by name. The time loop (run/simulation.cpp)
// calls its hooks in a fixed order within each leapfrog (kick-drift-kick) step:
//   kick(dt/2) -> after_kick -> advance(dt) -> drift(dt) -> [bodies sub-cycled: body_forces and the
//   forces of fast effects] -> prepare -> [neighbour search] -> forces -> kick(dt/2)
// and times each effect separately, so a run reports what every effect cost.
#include "state/state.hpp"

#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace sph {

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string name() const = 0;

  // Called once after the initial particles exist (allocate per-particle state, initial stress).
  virtual void initialise(State&) {}
  virtual void kick(State&, double /*half_dt*/) {}
  virtual void after_kick(State&) {}              // velocities are at the half step
  virtual void advance(State&, double /*dt*/) {}  // internal variables (stress, density, history)
  virtual void drift(State&, double /*dt*/) {}
  virtual void prepare(State&) {}                 // before the neighbour search (ghosts)
  virtual void forces(State&) {}                  // add accelerations / forces at the new positions
  // Forces on rigid bodies only (gravity, damping): evaluated with the bodies' sub-steps.
  virtual void body_forces(State&) {}
  // A fast effect (stiff block-block / block-wall contact) acts between rigid bodies only and is
  // sub-cycled with them inside the soil's step: its forces() runs every sub-step (State::dt is
  // the sub-step then), and its stable_dt bounds the sub-step, not the soil's step.
  virtual bool fast() const { return false; }

  virtual double interaction_radius(const State&) const { return 0.0; }
  virtual double stable_dt(const State&) const { return std::numeric_limits<double>::infinity(); }
  // Energy this effect stores (J/m), for the run summary and the energy guard.
  virtual double potential_energy(const State&) const { return 0.0; }
  // The time from which this effect no longer holds the motion back (the end of a settling phase);
  // 0 when it never stops. run.stop_at_rest takes the kinetic energy's peak from the last release.
  virtual double release_time() const { return 0.0; }
  // True for effects that feed energy in (a manufactured body force): the energy guard is off then.
  virtual bool adds_energy() const { return false; }

  // Soil particles were removed (run.remove_escaped): new_index[a] is particle a's index now, or
  // kRemoved; old_count the count before. Effects that keep per-particle indices remap them here.
  static constexpr std::size_t kRemoved = static_cast<std::size_t>(-1);
  virtual void soil_removed(State&, const std::vector<std::size_t>& /*new_index*/, std::size_t /*old_count*/) {}

  // Internal state that is not in State (e.g. contact history), for checkpoint and resume.
  virtual void save(std::ostream&) const {}
  virtual void restore(std::istream&) {}
};

}  // namespace sph
