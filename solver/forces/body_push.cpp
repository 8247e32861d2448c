#include "forces/body_push.hpp"

#include "core/error.hpp"

#include <cmath>
#include <limits>

namespace sph {

BodyPush::BodyPush(const Scene& scene) : file_(scene.file) {
  if (!scene.has_effect("rigid_bodies"))
    throw InputError(scene.file + ": effect 'forces.body_push' needs the effect 'rigid_bodies' (and its [[bodies]])");
  Keys k = scene.section("body_push");
  names_ = k.texts("bodies");
  if (names_.empty()) k.fail("bodies", "must name at least one body");
  start_ = k.number("start", "N/m", Range::non_negative(), 0.0);
  rate_ = k.number("rate", "N/m/s", Range::non_negative());
  direction_ = k.vec2("direction", "-", Vec2(1, 0));
  if (!(direction_.norm() > 0)) k.fail("direction", "must be a non-zero vector");
  direction_.normalize();
  k.finish();
}

void BodyPush::initialise(State& s) {
  const auto& bodies = s.rigid.bodies;
  for (const auto& n : names_) {
    std::size_t found = bodies.size();
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].name == n) found = b;
    if (found == bodies.size())
      throw InputError(file_ + ": [body_push] bodies names \"" + n + "\", which is no [[bodies]] entry");
    if (bodies[found].wall())
      throw InputError(file_ + ": [body_push] bodies names the fixed body \"" + n + "\", which cannot be pushed");
    // The back face: the edge whose outward normal points most against the load (in the body's
    // initial frame; the load is applied at the same material point as the body turns).
    const RigidBody& b = bodies[found];
    const double c = std::cos(b.angle), sn = std::sin(b.angle);
    const Vec2 d(c * direction_.x() + sn * direction_.y(), -sn * direction_.x() + c * direction_.y());
    double best = std::numeric_limits<double>::infinity();
    Vec2 point = Vec2::Zero();
    for (std::size_t e = 0; e < b.outline.size(); ++e) {
      const Vec2& p = b.outline[e];
      const Vec2& q = b.outline[(e + 1) % b.outline.size()];
      const Vec2 normal = Vec2(q.y() - p.y(), p.x() - q.x()).normalized();  // outward, counter-clockwise
      if (const double along = normal.dot(d); along < best) {
        best = along;
        point = 0.5 * (p + q);
      }
    }
    bodies_.push_back(found);
    points_.push_back(point);
  }
}

void BodyPush::body_forces(State& s) {
  const Vec2 f = (total(s.t) / static_cast<double>(bodies_.size())) * direction_;
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const RigidBody& b = s.rigid.bodies[bodies_[k]];
    const double c = std::cos(b.angle), sn = std::sin(b.angle);
    const Vec2& q = points_[k];
    s.rigid.add_force_at(bodies_[k], b.com + Vec2(c * q.x() - sn * q.y(), sn * q.x() + c * q.y()), f);
  }
}

}  // namespace sph
