#pragma once
// The motion of a prescribed body (scene keys prescribed_*, data/scenes/README.md): set, not
// integrated, whatever the forces on it, and no rotation. Either a velocity reached linearly over a
// ramp (a wall translated away from the soil; a smooth start excites no stress wave in soil), or a
// shaking from rest, a = A sin(w tau) for whole cycles, so v = A (1 - cos w tau) / w, zero again
// after them (a moving base, the cross-check of forces.base_motion's frame).
#include "core/particles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sph {

struct PrescribedMotion {
  double from = 0;                  // s; at rest before
  Vec2 velocity = Vec2::Zero();     // m/s
  double ramp = 0;                  // s, the velocity rises linearly from 0 over this time
  Vec2 acceleration = Vec2::Zero(); // m/s^2, the shaking's amplitude A
  double frequency = 0;             // Hz; > 0 marks the shaking
  int cycles = 0;

  bool shaking() const { return frequency > 0; }
  Vec2 velocity_at(double t) const {
    if (t < from) return Vec2::Zero();
    if (shaking()) {
      const double w = 2 * std::numbers::pi * frequency;
      const double tau = std::min(t - from, cycles / frequency);
      return ((1 - std::cos(w * tau)) / w) * acceleration;
    }
    if (t >= from + ramp) return velocity;
    return ((t - from) / ramp) * velocity;
  }
};

}  // namespace sph
