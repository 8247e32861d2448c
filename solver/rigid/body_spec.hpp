#pragma once
// The [[bodies]] tables of a scene, checked: shape, material, boundary spacing, wall / held /
// free. Read by the rigid_bodies effect (to build the bodies) and by the contact effects (to know
// which pairs of materials can touch before anything runs).
#include "core/particles.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace sph {

struct BodySpec {
  std::string name;
  int material = -1;
  std::vector<Vec2> outline;  // body frame, relative to the centroid, counter-clockwise
  Vec2 centroid = Vec2::Zero();
  double angle = 0;           // rad, initial orientation of the body frame
  double disc_diameter = 0;   // > 0: a disc carried by one contact particle at its centre
  double spacing = 0;         // m, boundary particle spacing (the disc's diameter for a disc)
  bool wall = false;          // fixed for the whole run
  double release_time = -1;   // s; >= 0: held fixed until then
  Vec2 velocity = Vec2::Zero();
  double angular_velocity = 0;
  // A body driven at a set velocity (a wall translated away from the soil): at rest before
  // prescribed_from, then prescribed_velocity whatever the forces on it; infinite mass in contacts.
  bool prescribed = false;
  Vec2 prescribed_velocity = Vec2::Zero();
  double prescribed_from = 0;  // s
  double prescribed_ramp = 0;  // s, the velocity rises linearly from 0 over this time
  // Or a prescribed shaking from rest: acceleration A sin(2 pi f tau), tau = t - prescribed_from,
  // for prescribed_cycles cycles (a moving base, to cross-check forces.base_motion's frame).
  Vec2 prescribed_acceleration = Vec2::Zero();  // m/s^2, A
  double prescribed_frequency = 0;              // Hz, f (> 0 marks the shaking)
  int prescribed_cycles = 0;
  bool block() const { return !wall; }
};

std::vector<BodySpec> read_bodies(const Scene& scene);

}  // namespace sph
