#include "contact/particle_contact.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <sstream>
#include <cmath>
#include <limits>
#include <set>

namespace sph {

ParticleContact::ParticleContact(const Scene& scene, Kind kind) : setup_(scene, kind) {}

// Soil-block springs are keyed (soil index, soil count + boundary index): both parts move when soil
// particles are removed; the springs of a removed particle go with it. Block pairs are keyed by
// boundary indices alone.
void ParticleContact::soil_removed(State& s, const std::vector<std::size_t>& new_index, std::size_t old_count) {
  if (setup_.kind != Kind::soil_block) return;
  Springs next;
  for (const auto& [k, v] : shear_) {
    const auto a = static_cast<std::size_t>(k >> 32), b = static_cast<std::size_t>(k & 0xffffffffu);
    if (a >= old_count || b < old_count || new_index[a] == kRemoved) continue;
    next.emplace(key(new_index[a], s.soil.size() + (b - old_count)), v);
  }
  shear_.swap(next);
}

void ParticleContact::initialise(State& s) {
  if (s.rigid.bodies.empty())
    throw InputError("effect '" + name() + "' found no bodies: list 'rigid_bodies' before it in effects");
  const auto& bodies = s.rigid.bodies;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (setup_.covers_soil(bodies[i]))
      for (const ContactSide& soil : setup_.lightest_soil_sides(s)) classes_.emplace_back(soil, setup_.body_side(s, i));
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      if (setup_.covers(bodies[i], bodies[j]))
        classes_.emplace_back(setup_.body_side(s, i), setup_.body_side(s, j));
    }
  }
}

double ParticleContact::interaction_radius(const State&) const {
  double r = 0;
  for (const auto& [a, b] : classes_) r = std::max(r, pair_law(a, b).reach);
  return r;
}

double ParticleContact::stable_dt(const State&) const {
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : classes_) {
    const PairLaw law = pair_law(a, b);
    const double delta = std::max(max_overlap_, setup_.reference_overlap * law.h_eq);
    const double k = std::max(law.normal_stiffness(delta), setup_.friction ? law.shear_stiffness(delta) : 0.0);
    dt = std::min(dt, setup_.dt_factor * std::sqrt(law.m_eff / k));
  }
  return dt;
}

void ParticleContact::forces(State& s) {
  energy_ = 0;
  max_overlap_ = 0;
  active_ = sliding_ = 0;
  if (setup_.kind == Kind::soil_block) soil_forces(s);
  else body_pair_forces(s);
}

// Soil particle a against block particle i, once per step, from the block particle's list.
// Guard 'through a block': a soil particle inside a block's outline has passed the whole contact
// reach (contact starts dx/2 outside it), which a sound step never allows.
static void check_not_inside(const State& s, const RigidBody& b, std::size_t soil) {
  const double c = std::cos(b.angle), sn = std::sin(b.angle);
  const Vec2 d = s.soil.x[soil] - b.com;
  const Vec2 q(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y());  // in the body frame
  const auto& o = b.outline;
  for (std::size_t k = 0; k < o.size(); ++k) {
    const Vec2 e = o[(k + 1) % o.size()] - o[k], r = q - o[k];
    if (e.x() * r.y() - e.y() * r.x() <= 0.0) return;  // outside this (counter-clockwise) edge
  }
  std::ostringstream m;
  m << "guard 'through a block': soil particle " << s.soil.id[soil] << " at (" << s.soil.x[soil].x() << ", "
    << s.soil.x[soil].y() << ") m is inside block '" << b.name << "' at t = " << s.t
    << " s; likely cause: an impact too fast for the time step (lower time.cfl or [contact] dt_factor)";
  throw RunAborted(m.str());
}

void ParticleContact::soil_forces(State& s) {
  RigidBodies& rigid = s.rigid;
  const BoundaryParticles& P = rigid.particles;
  const std::size_t ns = s.boundary_offset();
  Springs next;
  next.reserve(shear_.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto bi = static_cast<std::size_t>(P.body[i]);
    const RigidBody& Bi = rigid.bodies[bi];
    if (Bi.wall()) continue;  // soil meets fixed walls through boundary.walls
    ContactSide b = setup_.body_side(s, bi);
    b.x = P.x[i];
    b.v = P.v[i];
    for (const std::uint32_t* it = s.neighbours.begin(ns + i); it != s.neighbours.end(ns + i); ++it) {
      const std::size_t j = *it;
      if (j >= ns) continue;
      const int mat = s.soil.material[j];
      ContactSide a = setup_.soil_side(s, j);
      a.x = s.soil.x[j];
      a.v = s.soil.v[j];
      const ContactParameters p = setup_.parameters(mat, Bi.material);
      const std::uint64_t k = key(j, ns + i);
      Vec2 shear = Vec2::Zero();
      if (p.friction)
        if (auto f = shear_.find(k); f != shear_.end()) shear = f->second;
      const ContactForce f = contact_force(pair_law(a, b), a, b, p, shear, s.dt);
      if (!f.active) continue;
      check_not_inside(s, Bi, j);
      if (p.friction) next.emplace(k, shear);
      ++active_;
      sliding_ += f.sliding;
      energy_ += f.energy;
      max_overlap_ = std::max(max_overlap_, f.overlap);
      rigid.add_force(i, -f.on_a);
      s.soil.a[j] += f.on_a / s.soil.m[j];  // f_ext of eq. 2
    }
  }
  shear_.swap(next);
}

// The boundary pairs of the current list that this effect can bring into contact: block-block
// pairs once (a > b), block-wall pairs with b the block's particle. Springs carry over by pair.
void ParticleContact::rebuild_candidates(const State& s) {
  for (const auto& c : candidates_)
    if (c.shear.squaredNorm() > 0) shear_[key(c.a, c.b)] = c.shear;
  std::vector<Candidate> next;
  const BoundaryParticles& P = s.rigid.particles;
  const std::size_t ns = s.boundary_offset(), ghosts = s.ghost_offset();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const RigidBody& Bi = s.rigid.bodies[static_cast<std::size_t>(P.body[i])];
    if (Bi.wall()) continue;
    for (const std::uint32_t* it = s.neighbours.begin(ns + i); it != s.neighbours.end(ns + i); ++it) {
      if (*it < ns || *it >= ghosts) continue;
      const std::size_t j = *it - ns;
      if (P.body[j] == P.body[i]) continue;
      const RigidBody& Bj = s.rigid.bodies[static_cast<std::size_t>(P.body[j])];
      const bool wanted = setup_.covers(Bi, Bj) && (setup_.kind == Kind::block_block ? j > i : Bj.wall());
      if (!wanted) continue;
      const ContactSide a = setup_.body_side(s, static_cast<std::size_t>(P.body[j])), b = setup_.body_side(s, static_cast<std::size_t>(P.body[i]));
      Candidate c{static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(i), Vec2::Zero(), pair_law(a, b),
                  setup_.parameters(Bj.material, Bi.material)};
      if (auto f = shear_.find(key(j, i)); f != shear_.end()) c.shear = f->second;
      next.push_back(c);
    }
  }
  candidates_.swap(next);
  shear_.clear();
  generation_ = s.neighbours.generation();
}

void ParticleContact::body_pair_forces(State& s) {
  if (s.neighbours.generation() != generation_ || candidates_.empty()) rebuild_candidates(s);
  RigidBodies& rigid = s.rigid;
  const BoundaryParticles& P = rigid.particles;
  // Pass 1: each pair's overlap, and each contact's stiffness for its dashpots.
  overlap_.resize(candidates_.size());
  dashpots_.reset(rigid.bodies);
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    const Candidate& c = candidates_[k];
    overlap_[k] = c.law.reach - (P.x[c.a] - P.x[c.b]).norm();  // eq. 21
    if (overlap_[k] > 0)
      dashpots_.add(body(s, c.a), body(s, c.b), c.law.normal_stiffness(overlap_[k]), c.law.shear_stiffness(overlap_[k]));
  }
  // Pass 2: the forces.
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    Candidate& c = candidates_[k];
    const Vec2 dx = P.x[c.a] - P.x[c.b];
    if (!(overlap_[k] > 0) || dx.isZero(0.0)) {
      c.shear.setZero();  // the pair separated: its history is dropped
      continue;
    }
    const double m = dashpots_.mass(body(s, c.a), body(s, c.b), c.law.normal_stiffness(overlap_[k]));
    const ContactForce f =
        contact_force_along(c.law, dx.normalized(), overlap_[k], P.v[c.a] - P.v[c.b], c.parameters, c.shear, s.dt, m);
    ++active_;
    sliding_ += f.sliding;
    energy_ += f.energy;
    max_overlap_ = std::max(max_overlap_, f.overlap);
    rigid.add_force(c.b, -f.on_a);
    rigid.add_force(c.a, f.on_a);
  }
}

void ParticleContact::save(std::ostream& o) const {
  Springs all = shear_;
  for (const auto& c : candidates_)
    if (c.shear.squaredNorm() > 0) all[key(c.a, c.b)] = c.shear;
  save_springs(o, all, max_overlap_, energy_);
}

void ParticleContact::restore(std::istream& i) {
  restore_springs(i, shear_, max_overlap_, energy_);
  candidates_.clear();  // rebuilt from shear_ with the restored neighbour list
}

}  // namespace sph
