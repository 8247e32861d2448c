#pragma once
// The [[bodies]] tables of a scene, checked: shape, material, boundary spacing, wall / held /
// free. Read by the rigid_bodies effect (to build the bodies) and by the contact effects (to know
// which pairs of materials can touch before anything runs).
#include "core/particles.hpp"
#include "body/prescribed_motion.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace sph {

struct BodySpec {
  std::string name;
  std::string where;  // file:line:col of its [[bodies]] table, for input errors found later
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
  // A body whose motion is set (body/prescribed_motion.hpp); infinite mass in contacts.
  bool prescribed = false;
  PrescribedMotion motion;
  bool block() const { return !wall; }
};

std::vector<BodySpec> read_bodies(const Scene& scene);

}  // namespace sph
