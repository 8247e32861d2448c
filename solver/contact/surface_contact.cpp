#include "contact/surface_contact.hpp"

#include "core/error.hpp"
#include "body/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sph {

SurfaceContact::SurfaceContact(const Scene& scene, ContactKind kind) : setup_(scene, kind) {}

double SurfaceContact::pass_weight(const RigidBody& a, std::size_t ia, const RigidBody& b, std::size_t ib) const {
  if (b.disc_radius > 0) return a.disc_radius > 0 && ia < ib ? 1.0 : 0.0;  // two discs: one pass
  if (a.disc_radius > 0) return 1.0;                                       // a disc on a polygon
  return 0.5;                                                              // two polygons: both passes
}

void SurfaceContact::initialise(State& s) {
  const auto& bodies = s.rigid.bodies;
  if (bodies.empty()) throw InputError("effect '" + name() + "' found no bodies: list 'rigid_bodies' before it in effects");
  cover_.assign(bodies.size(), 0.0);
  box_.assign(bodies.size(), OutlineBox{});
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (bodies[b].disc_radius == 0) {
      const auto& P = s.rigid.particles;
      const std::vector<Vec2> local(P.local.begin() + static_cast<std::ptrdiff_t>(bodies[b].first),
                                    P.local.begin() + static_cast<std::ptrdiff_t>(bodies[b].first + bodies[b].count));
      cover_[b] = outline_cover(bodies[b].outline, local);
      box_[b] = outline_box(bodies[b].outline);
    }
  // A particle of side `src` against body b's outline: the law and the search radius it needs.
  auto add = [&](const ContactSide& src, std::size_t b) {
    const ContactSide tgt = setup_.body_side(s, b);
    const bool disc = bodies[b].disc_radius > 0;
    laws_.push_back(disc ? pair_law(src, tgt) : surface_law(src, tgt));
    radius_ = std::max(radius_, laws_.back().reach + cover_[b]);
  };
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (setup_.covers_soil(bodies[i]))
      for (const ContactSide& soil : setup_.lightest_soil_sides(s)) add(soil, i);
    for (std::size_t j = 0; j < bodies.size(); ++j)
      if (j != i && setup_.covers(bodies[i], bodies[j]) && pass_weight(bodies[i], i, bodies[j], j) > 0)
        add(setup_.body_side(s, i), j);
  }
}

// Soil-block springs are keyed (soil index, body): the soil index moves when particles are
// removed, and a removed particle's springs go with it. The candidates are rebuilt.
void SurfaceContact::soil_removed(State&, const std::vector<std::size_t>& new_index, std::size_t) {
  if (setup_.kind != ContactKind::soil_block) return;
  Springs all = shear_, next;
  for (const auto& c : candidates_)
    if (c.shear.squaredNorm() > 0) all[key(c.particle, c.body)] = c.shear;
  for (const auto& [k, v] : all) {
    const auto a = static_cast<std::size_t>(k >> 32);
    if (new_index[a] != kRemoved) next.emplace(key(new_index[a], k & 0xffffffffu), v);
  }
  shear_.swap(next);
  candidates_.clear();
  built_ = false;
}

double SurfaceContact::interaction_radius(const State&) const { return radius_; }

double SurfaceContact::stable_dt(const State&) const {
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& law : laws_) {
    const double delta = std::max(max_overlap_, setup_.reference_overlap * law.h_eq);
    const double k = std::max(law.normal_stiffness(delta), setup_.friction ? law.shear_stiffness(delta) : 0.0);
    dt = std::min(dt, setup_.dt_factor * std::sqrt(law.m_eff / k));
  }
  return dt;
}

// Candidates from the current neighbour list: a particle within the search radius of one of a
// body's particles may touch that body's outline before the list is rebuilt.
void SurfaceContact::rebuild(const State& s) {
  for (const auto& c : candidates_)
    if (c.shear.squaredNorm() > 0) shear_[key(c.particle, c.body)] = c.shear;
  const auto& bodies = s.rigid.bodies;
  const BoundaryParticles& P = s.rigid.particles;
  const std::size_t ns = s.boundary_offset(), ghosts = s.ghost_offset();
  const bool soil = setup_.kind == ContactKind::soil_block;
  std::vector<std::uint64_t> found;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto bi = static_cast<std::size_t>(P.body[i]);
    const RigidBody& Bi = bodies[bi];
    if (Bi.wall() || (soil && !setup_.covers_soil(Bi))) continue;
    for (const std::uint32_t* it = s.neighbours.begin(ns + i); it != s.neighbours.end(ns + i); ++it) {
      if (soil) {
        if (*it < ns) found.push_back(key(*it, bi));
        continue;
      }
      if (*it < ns || *it >= ghosts) continue;
      const std::size_t j = *it - ns;
      const auto bj = static_cast<std::size_t>(P.body[j]);
      if (bj == bi || !setup_.covers(Bi, bodies[bj])) continue;
      if (pass_weight(Bi, bi, bodies[bj], bj) > 0) found.push_back(key(i, bj));
      if (pass_weight(bodies[bj], bj, Bi, bi) > 0) found.push_back(key(j, bi));
    }
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  std::vector<Candidate> next;
  next.reserve(found.size());
  for (const std::uint64_t k : found) {
    const auto p = static_cast<std::uint32_t>(k >> 32), b = static_cast<std::uint32_t>(k & 0xffffffffu);
    const RigidBody& B = bodies[b];
    ContactSide src;
    int material = 0;
    double weight = 1;
    if (soil) {
      src = setup_.soil_side(s, p);
      material = s.soil.material[p];
    } else {
      const auto bp = static_cast<std::size_t>(P.body[p]);
      src = setup_.body_side(s, bp);
      material = bodies[bp].material;
      weight = pass_weight(bodies[bp], bp, B, b);
    }
    const ContactSide tgt = setup_.body_side(s, b);
    Candidate c{p, b, weight, B.disc_radius > 0 ? pair_law(src, tgt) : surface_law(src, tgt),
                setup_.parameters(material, B.material), Vec2::Zero()};
    if (auto f = shear_.find(k); f != shear_.end()) c.shear = f->second;
    next.push_back(c);
  }
  candidates_.swap(next);
  shear_.clear();
  generation_ = s.neighbours.generation();
  built_ = true;
}

// Guard 'through a block': a particle whose centre is inside another body's outline has an
// overlap of more than its radius, which a sound step never allows.
[[noreturn]] static void through(const State& s, const std::string& what, const Vec2& x, const RigidBody& b) {
  std::ostringstream m;
  m << "guard 'through a block': " << what << " at (" << x.x() << ", " << x.y() << ") m is inside body '" << b.name
    << "' at t = " << s.t << " s; likely cause: an impact too fast for the time step (lower time.cfl or [contact] dt_factor)";
  throw RunAborted(m.str());
}

void SurfaceContact::forces(State& s) {
  energy_ = 0;
  max_overlap_ = 0;
  active_ = 0;
  if (!built_ || s.neighbours.generation() != generation_) rebuild(s);
  RigidBodies& rigid = s.rigid;
  BoundaryParticles& P = rigid.particles;
  const bool soil = setup_.kind == ContactKind::soil_block;
  rotation_.resize(rigid.bodies.size());  // each body's orientation, once per call, not per candidate
  for (std::size_t b = 0; b < rigid.bodies.size(); ++b)
    rotation_[b] = {std::cos(rigid.bodies[b].angle), std::sin(rigid.bodies[b].angle)};
  // Pass 1: each candidate's geometry, and (between bodies) each contact's stiffness for its dashpots.
  touches_.resize(candidates_.size());
  if (!soil) dashpots_.reset(rigid.bodies);
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    Candidate& c = candidates_[k];
    Touch& t = touches_[k];
    const RigidBody& B = rigid.bodies[c.body];
    const Vec2 x = soil ? s.soil.x[c.particle] : P.x[c.particle];
    const Vec2 v = soil ? s.soil.v[c.particle] : P.v[c.particle];
    if (B.disc_radius > 0) {
      // A disc's outline is a circle about its one particle: the particle model's pair exactly.
      t.point = P.x[B.first];
      const Vec2 d = x - t.point;
      const double dist = d.norm();
      t.delta = dist > 0 ? c.law.reach - dist : 0.0;
      t.normal = dist > 0 ? Vec2(d / dist) : Vec2::Zero();
      t.vrel = v - P.v[B.first];
    } else {
      const double co = rotation_[c.body].first, sn = rotation_[c.body].second;
      const Vec2 d = x - B.com;
      const Vec2 q(co * d.x() + sn * d.y(), -sn * d.x() + co * d.y());  // body frame
      if (out_of_reach(box_[c.body], q, c.law.reach)) {
        // Apart, known without the outline query: most candidates (from the neighbour list's
        // radius, far beyond the reach) are.
        t.delta = 0;
        c.shear.setZero();
        continue;
      }
      const OutlinePoint o = nearest_on_outline(B.outline, q);
      t.delta = c.law.reach - o.distance;
      if (t.delta > 0 && o.distance < 0)
        through(s, soil ? "soil particle " + std::to_string(s.soil.id[c.particle])
                        : "a particle of body '" + rigid.bodies[static_cast<std::size_t>(P.body[c.particle])].name + "'",
                x, B);
      t.normal = Vec2(co * o.normal.x() - sn * o.normal.y(), sn * o.normal.x() + co * o.normal.y());
      const Vec2 r(co * o.point.x() - sn * o.point.y(), sn * o.point.x() + co * o.point.y());
      t.point = B.com + r;
      // The particle's side at the same point: a body's particle moves with its body, so its
      // velocity there includes its own spin (a block's particle sits half a spacing inside its
      // outline). The forces act at this point, so the slip must be measured there too, or
      // friction's torque goes unseen by friction (a rolling disc spins up).
      Vec2 va = v;
      if (!soil) {
        const RigidBody& A = rigid.bodies[static_cast<std::size_t>(P.body[c.particle])];
        va = A.velocity_at_offset(t.point - A.com);
      }
      t.vrel = va - B.velocity_at_offset(r);  // eq. 18 at the contact point
    }
    if (!(t.delta > 0)) {
      c.shear.setZero();  // apart: the history is dropped
      continue;
    }
    if (!soil)
      dashpots_.add(static_cast<std::size_t>(P.body[c.particle]), c.body, c.weight * c.law.normal_stiffness(t.delta),
                    c.weight * c.law.shear_stiffness(t.delta));
  }
  // Pass 2: the forces.
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    Candidate& c = candidates_[k];
    const Touch& t = touches_[k];
    if (!(t.delta > 0)) continue;
    const RigidBody& B = rigid.bodies[c.body];
    // The share of the unweighted spring: its force is weighted below, so its dashpot is
    // weight x 2 zeta sqrt(M* / K) k, and the weighted dashpots sum to 2 zeta sqrt(M* K).
    const double m = soil ? c.law.m_eff
                          : dashpots_.mass(static_cast<std::size_t>(P.body[c.particle]), c.body, c.law.normal_stiffness(t.delta));
    const ContactForce f = contact_force_along(c.law, t.normal, t.delta, t.vrel, c.parameters, c.shear, s.dt, m);
    ++active_;
    energy_ += c.weight * f.energy;
    max_overlap_ = std::max(max_overlap_, f.overlap);
    const Vec2 F = c.weight * f.on_a;
    if (soil) {
      s.soil.a[c.particle] += F / s.soil.m[c.particle];  // f_ext of eq. 2
    } else if (B.disc_radius > 0) {
      rigid.add_force(c.particle, F);
    } else {
      P.f[c.particle] += F;
      rigid.add_force_at(static_cast<std::size_t>(P.body[c.particle]), t.point, F);
    }
    if (B.disc_radius > 0) rigid.add_force(B.first, -F);
    else rigid.add_force_at(c.body, t.point, -F);
  }
}

void SurfaceContact::save(std::ostream& o) const {
  Springs all = shear_;
  for (const auto& c : candidates_)
    if (c.shear.squaredNorm() > 0) all[key(c.particle, c.body)] = c.shear;
  save_springs(o, all, max_overlap_, energy_);
}

void SurfaceContact::restore(std::istream& i) {
  restore_springs(i, shear_, max_overlap_, energy_);
  candidates_.clear();
  built_ = false;  // rebuilt from shear_ with the restored neighbour list
}

}  // namespace sph
