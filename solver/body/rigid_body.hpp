#pragma once
// Rigid blocks (paper sect. 2.2) and the boundary particles that carry their contacts.
// Bodies exist only in scenes that name the rigid_bodies effect.
#include "core/particles.hpp"
#include "body/prescribed_motion.hpp"

#include <limits>
#include <string>
#include <vector>

namespace sph {

struct RigidBody {
  std::string name;
  int material = -1;
  double mass = 0, inertia = 0;  // per unit thickness: kg/m, kg m^2/m (from geometry and density)
  Vec2 com = Vec2::Zero(), vel = Vec2::Zero();
  double angle = 0, omega = 0;   // rad, rad/s (counter-clockwise)
  Vec2 force = Vec2::Zero();     // slow forces (soil contact), accumulated per step (eq. 16)
  double torque = 0;             // eq. 17, a scalar in 2D
  Vec2 force_fast = Vec2::Zero();// fast forces (stiff contacts, gravity, damping), per sub-step
  double torque_fast = 0;
  bool fixed = false;            // walls and held bodies do not move
  double release_time = std::numeric_limits<double>::infinity();  // a held body moves from this time on
  // Prescribed motion (body/prescribed_motion.hpp): contact forces still add to force and torque
  // (the thrust on the wall is read from there) but never move it, so contacts treat it as
  // infinitely heavy, like a wall.
  bool prescribed = false;
  PrescribedMotion motion;
  // Eq. 18: the velocity of the body's material point at offset r from its centre, v + Omega x r.
  Vec2 velocity_at_offset(const Vec2& r) const { return vel + omega * Vec2(-r.y(), r.x()); }
  std::vector<Vec2> outline;     // polygon vertices relative to com in the body frame
  double disc_radius = 0;        // > 0 for a disc (its outline is then a polygon for pictures only)
  std::size_t first = 0, count = 0;  // its boundary particles
  bool moving(double t) const { return !fixed || t >= release_time; }
  // A wall never moves (fixed, never released): contacts treat it as infinitely heavy.
  bool wall() const { return fixed && !(release_time < std::numeric_limits<double>::infinity()); }
  // Its motion does not follow from forces (a wall or a prescribed body): infinitely heavy in
  // contacts, and two such bodies never meet through a contact (the pair has no finite mass).
  bool kinematic() const { return wall() || prescribed; }
  // The mass share one boundary particle stands for in a contact's effective mass (kg/m).
  double particle_mass() const {
    return kinematic() ? std::numeric_limits<double>::infinity() : mass / static_cast<double>(count);
  }
};

struct BoundaryParticles {
  std::vector<Vec2> x, v, f;  // position, velocity, contact force on the particle (N/m)
  std::vector<Vec2> local;    // offset from the body's com in the body frame
  std::vector<double> spacing;// h_i of eq. 19: the spacing of the body's outline particles
  std::vector<int> body;
  std::size_t size() const { return x.size(); }
};

struct RigidBodies {
  std::vector<RigidBody> bodies;
  BoundaryParticles particles;
  bool empty() const { return bodies.empty(); }
  bool fast = false;  // set by the time loop while the sub-cycled (fast) forces are computed
  // A contact force on boundary particle i (N/m): kept on the particle (output, diagnostics) and
  // summed at once into its body's force and torque, eqs 16-17 (2D: torque = (r_i - R) x f_i).
  // Contact effects call this, so the sums never depend on the order effects run in.
  void add_force(std::size_t i, const Vec2& f) {
    particles.f[i] += f;
    RigidBody& b = bodies[static_cast<std::size_t>(particles.body[i])];
    const Vec2 r = particles.x[i] - b.com;
    (fast ? b.force_fast : b.force) += f;
    (fast ? b.torque_fast : b.torque) += r.x() * f.y() - r.y() * f.x();
  }
  // A force applied at a point of a body that is not one of its particles (the contact point on
  // an outline): force and torque only.
  void add_force_at(std::size_t body, const Vec2& point, const Vec2& f) {
    RigidBody& b = bodies[body];
    const Vec2 r = point - b.com;
    (fast ? b.force_fast : b.force) += f;
    (fast ? b.torque_fast : b.torque) += r.x() * f.y() - r.y() * f.x();
  }
};

}  // namespace sph
