#include "rigid/rigid_bodies.hpp"

#include "core/error.hpp"
#include "body/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace sph {

RigidBodiesEffect::RigidBodiesEffect(const Scene& scene) : specs_(read_bodies(scene)) {
  if (specs_.empty()) throw InputError(scene.file + ": effect 'rigid_bodies' is named but the scene has no [[bodies]]");
  for (const auto& b : specs_) density_.push_back(scene.materials[static_cast<std::size_t>(b.material)].density);
  check_overlaps(scene.file);
  soil_contact_ = scene.has_effect("contact.soil_block");
}

// Bodies that overlap at t = 0 store a contact energy no scene means: released, it flings them
// apart. Allowed: the static overlap of resting contact, under 1e-5 m for the scenes' blocks
// (Hertz overlap under a stack's weight) and far below 5 % of a boundary spacing (0.125 mm at the
// paper's 2.5 mm), the bound used. Two fixed bodies never interact and may overlap.
static std::vector<Vec2> world_outline(const BodySpec& b) {
  std::vector<Vec2> w;
  const double c = std::cos(b.angle), s = std::sin(b.angle);
  for (const auto& q : b.outline) w.push_back(b.centroid + Vec2(c * q.x() - s * q.y(), s * q.x() + c * q.y()));
  return w;
}

void RigidBodiesEffect::check_overlaps(const std::string& file) const {
  const auto world = world_outline;
  for (std::size_t i = 0; i < specs_.size(); ++i)
    for (std::size_t j = i + 1; j < specs_.size(); ++j) {
      if (specs_[i].wall && specs_[j].wall) continue;
      const double depth = penetration_depth(world(specs_[i]), world(specs_[j]));
      const double allowed = 0.05 * std::min(specs_[i].spacing, specs_[j].spacing);
      if (depth > allowed) {
        std::ostringstream o;
        o << file << ": [[bodies]] '" << specs_[i].name << "' and '" << specs_[j].name << "' overlap by " << depth
          << " m at t = 0; allowed: the static overlap of resting contact, at most " << allowed
          << " m (5 % of the smaller boundary spacing); place the outlines touching or apart";
        throw InputError(o.str());
      }
    }
}

// Soil whose particle centres lie inside a body it meets (contact.soil_block) at t = 0: the contact
// cannot push a centre out, and the guard 'through a block' would stop the first force evaluation
// with a diagnosis of the time step. So it is an input error at any depth: the 5 % tolerance of the
// body-body check is for overlaps a contact resolves, and a soil particle whose centre is outside
// the outline but whose disc reaches into it (a lattice cut along a stepped face, up to 0.4 dx in
// the six-block scenes) is such an overlap and is allowed.
void RigidBodiesEffect::check_soil_inside(const State& s) const {
  for (const BodySpec& b : specs_) {
    if (b.wall) continue;
    const std::vector<Vec2> outline = world_outline(b);
    double deepest = 0;
    std::size_t which = 0;
    for (std::size_t a = 0; a < s.soil.size(); ++a) {
      const double depth = -nearest_on_outline(outline, s.soil.x[a]).distance;
      if (depth > deepest) {
        deepest = depth;
        which = a;
      }
    }
    if (deepest > 0) {
      std::ostringstream o;
      o << b.where << ": [[bodies]] '" << b.name << "': the soil reaches " << deepest << " m into it at t = 0 (soil particle at ("
        << s.soil.x[which].x() << ", " << s.soil.x[which].y() << ") m inside its outline); no soil particle's centre may lie "
           "inside a body it meets through contact.soil_block: move the body out of the soil or cut the [[soil]] polygon "
           "along its outline";
      throw InputError(o.str());
    }
  }
}

void RigidBodiesEffect::initialise(State& s) {
  if (soil_contact_) check_soil_inside(s);
  RigidBodies& r = s.rigid;
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const BodySpec& spec = specs_[k];
    RigidBody b;
    b.name = spec.name;
    b.material = spec.material;
    b.com = spec.centroid;
    b.angle = spec.angle;
    b.vel = spec.velocity;
    b.omega = spec.angular_velocity;
    b.outline = spec.outline;
    b.fixed = spec.wall || spec.release_time >= 0;
    b.prescribed = spec.prescribed;
    b.motion = spec.motion;
    if (spec.release_time >= 0) b.release_time = spec.release_time;
    std::vector<Vec2> local;
    if (spec.disc_diameter > 0) {
      const double rad = 0.5 * spec.disc_diameter;
      b.mass = density_[k] * std::numbers::pi * rad * rad;
      b.inertia = 0.5 * b.mass * rad * rad;
      b.disc_radius = rad;
      local = {Vec2::Zero()};
    } else {
      const MassProperties m = mass_properties(spec.outline);  // outline is centred: centroid 0
      b.mass = density_[k] * m.area;
      b.inertia = density_[k] * m.polar_moment;
      local = outline_points(inset(spec.outline, 0.5 * spec.spacing), spec.spacing);
    }
    b.first = r.particles.local.size();
    b.count = local.size();
    for (const auto& q : local) {
      r.particles.local.push_back(q);
      r.particles.spacing.push_back(spec.spacing);
      r.particles.body.push_back(static_cast<int>(k));
    }
    r.bodies.push_back(std::move(b));
  }
  const std::size_t n = r.particles.local.size();
  r.particles.x.assign(n, Vec2::Zero());
  r.particles.v.assign(n, Vec2::Zero());
  r.particles.f.assign(n, Vec2::Zero());
  place_particles(r);
}

bool RigidBodiesEffect::adds_energy() const {
  return std::any_of(specs_.begin(), specs_.end(), [](const BodySpec& b) { return b.motion.shaking(); });
}

void RigidBodiesEffect::place_particles(RigidBodies& r) {
  for (std::size_t b = 0; b < r.bodies.size(); ++b) place_particles(r, b);
}

// Only bodies that move are placed again: a sub-step touches the blocks' particles, not the base's.
void RigidBodiesEffect::place_particles(RigidBodies& r, std::size_t body) {
  const RigidBody& b = r.bodies[body];
  const double c = std::cos(b.angle), sn = std::sin(b.angle);
  for (std::size_t i = b.first; i < b.first + b.count; ++i) {
    const Vec2& q = r.particles.local[i];
    const Vec2 d(c * q.x() - sn * q.y(), sn * q.x() + c * q.y());
    r.particles.x[i] = b.com + d;
    r.particles.v[i] = b.velocity_at_offset(d);
  }
}

void RigidBodiesEffect::begin_step(const State& s) {
  active_.resize(s.rigid.bodies.size());
  for (std::size_t i = 0; i < active_.size(); ++i) active_[i] = s.rigid.bodies[i].moving(s.t);
}

void RigidBodiesEffect::kick_bodies(State& s, double half_dt, bool place) {
  auto& bodies = s.rigid.bodies;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (!active_[i]) continue;
    RigidBody& b = bodies[i];
    if (b.prescribed) {
      // Set, not integrated: the velocity of the drift that follows this kick.
      b.vel = b.motion.velocity_at(s.t);
      b.omega = 0;
    } else {
      b.vel += (half_dt / b.mass) * (b.force_fast + b.force);          // eqs 14, 16
      b.omega += (half_dt / b.inertia) * (b.torque_fast + b.torque);  // eqs 15, 17
    }
    if (place) place_particles(s.rigid, i);
  }
}

void RigidBodiesEffect::move_bodies(State& s, double dt) {
  auto& bodies = s.rigid.bodies;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (!active_[i]) continue;
    bodies[i].com += dt * bodies[i].vel;
    bodies[i].angle += dt * bodies[i].omega;
    place_particles(s.rigid, i);
  }
}

}  // namespace sph
