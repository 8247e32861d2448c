#pragma once
// Effect `forces.base_motion` ([base_motion]): shaking of the base that carries the scene. The
// scene is solved in the base's frame: the fixed walls and fixed bodies stay where they are and
// every moving particle and body feels the inertial (d'Alembert) force -m a_g(t) of the base's
// acceleration a_g. Velocities and displacements in the output are relative to the base.
// Why the frame and not moving walls: the base is rigid, so the two are the same dynamics
// (Galilean frame change plus a uniform inertial force), and the frame keeps the mirror walls, the
// fixed bodies, the neighbour lists and the contact history of resting contacts untouched.
//
//   motion     "harmonic" | "sweep" | "record"
//   start      s, >= 0, default 0: the motion begins here (a_g = 0 before)
//   harmonic:  amplitude [ax, ay] m/s^2, frequency Hz > 0, phase deg (default 0),
//              cycles > 0 (default: no end), ramp_cycles >= 0 (default 0: a linear envelope over
//              the first ramp_cycles cycles), a_g = A env(tau) sin(2 pi f tau + phase), tau = t - start
//   sweep:     amplitude [ax, ay] m/s^2, frequency_start, frequency_end Hz > 0, duration s > 0: a
//              linear chirp a_g = A sin(2 pi (f0 tau + (f1 - f0) tau^2 / (2 D))), zero after D
//   record:    file = CSV (relative to the scene file), header "time_s,ax,ay", then rows; units =
//              "m/s2" | "g" (multiplied by 9.80665); scale (default 1); linear interpolation
//              (GSL), zero before the first and after the last row.
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sph {

// The base acceleration a_g(t), m/s^2, as the scene defines it (also used by reference solutions).
class BaseAcceleration {
 public:
  explicit BaseAcceleration(const Scene& scene);
  ~BaseAcceleration();
  BaseAcceleration(BaseAcceleration&&) noexcept;
  Vec2 at(double t) const;
  double end() const { return end_; }  // s: a_g = 0 after this (infinity for an endless harmonic)

 private:
  enum class Motion { harmonic, sweep, record } motion_ = Motion::harmonic;
  Vec2 amplitude_ = Vec2::Zero();
  double start_ = 0, end_ = 0, frequency_ = 0, phase_ = 0, ramp_ = 0, f1_ = 0, duration_ = 0;
  std::vector<double> time_, ax_, ay_;
  struct Interp;
  std::unique_ptr<Interp> interp_;
};

class BaseMotion : public Effect {
 public:
  explicit BaseMotion(const Scene& scene) : a_g_(scene) {}
  std::string name() const override { return "forces.base_motion"; }
  void forces(State& s) override;
  void body_forces(State& s) override;
  bool adds_energy() const override { return true; }  // the base does work on what it carries
  const BaseAcceleration& acceleration() const { return a_g_; }

 private:
  BaseAcceleration a_g_;
};

}  // namespace sph
