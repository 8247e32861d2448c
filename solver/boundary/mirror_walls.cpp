#include "core/parallel.hpp"
#include "boundary/mirror_walls.hpp"

#include "core/count_limits.hpp"
#include "core/error.hpp"
#include "io/binary.hpp"
#include "soil/linear_elastic.hpp"
#include "soil/sph_neighbour.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

MirrorWalls::MirrorWalls(const Scene& scene) {
  if (scene.walls.empty())
    throw InputError(scene.file + ": effect 'boundary.walls' needs at least one [[walls]] entry");
  for (const auto& w : scene.walls) {
    walls_.push_back({w.point, w.normal, w.free_slip});
    names_.push_back(w.name);
  }
  file_ = scene.file;
  r0_ = 0.5 * scene.soil_spacing;
  for (const auto& m : scene.materials) friction_.push_back(m.has_strength ? std::tan(m.friction_angle) : 0.0);
  for (const auto& b : scene.soil) {
    const Material& m = scene.materials[static_cast<std::size_t>(b.material)];
    const double c2 = ElasticModuli::from_young_poisson(m.young, m.poisson).constrained() / m.density;
    stiffness_ = std::max(stiffness_, c2 / scene.soil_spacing);
  }
  if (scene.has_effect("gravity")) g_ = scene.gravity;
}

void MirrorWalls::initialise(State& st) {
  for (std::size_t k = 0; k < walls_.size(); ++k)
    for (std::size_t a = 0; a < st.soil.size(); ++a) {
      const double d = walls_[k].distance(st.soil.x[a]);
      if (d < 0.0) {
        std::ostringstream o;
        o << file_ << ": wall '" << names_[k] << "': soil particle at (" << st.soil.x[a].x() << ", " << st.soil.x[a].y()
          << ") m lies behind it; walls.point must bound the soil and walls.normal point into it";
        throw InputError(o.str());
      }
      // A particle on the wall line coincides with its own image: no SPH gradient between them and the
      // full no-penetration push, which throws it off (a lattice anchored so that a row of cell centres
      // falls on the wall). 1 % of dx: far below the dx/2 of a well-placed first row, far above round-off.
      if (d < 0.01 * 2.0 * r0_) {
        std::ostringstream o;
        o << file_ << ": wall '" << names_[k] << "': soil particle at (" << st.soil.x[a].x() << ", " << st.soil.x[a].y()
          << ") m lies on the wall (distance " << d << " m, must be >= 1 % of the spacing); particles sit at the "
          << "cell centres of a lattice anchored at domain.min: make the wall's distance from domain.min a whole "
          << "number of soil spacings (then the first row is dx/2 off it)";
        throw InputError(o.str());
      }
    }
}

Vec2 MirrorWalls::mirror_velocity(const Image& w, const Vec2& v) const {
  return w.free_slip ? Vec2(v - 2.0 * v.dot(w.normal) * w.normal) : Vec2(-v);
}

static Stress reflect(const Stress& s, const Vec2& n, bool free_slip) {
  if (!free_slip) return s;
  // R sigma R with R = I - 2 n n^T (in-plane part; zz unchanged).
  const double r00 = 1 - 2 * n.x() * n.x(), r01 = -2 * n.x() * n.y(), r11 = 1 - 2 * n.y() * n.y();
  const double a = s.xx, b = s.xy, c = s.yy;
  // (R S R)_ij with S = [[a, b], [b, c]], R symmetric.
  const double m00 = r00 * a + r01 * b, m01 = r00 * b + r01 * c;
  const double m10 = r01 * a + r11 * b, m11 = r01 * b + r11 * c;
  return {m00 * r00 + m01 * r01, m10 * r01 + m11 * r11, m00 * r01 + m01 * r11, s.zz};
}

// The image's normal stress is the particle's extended by the weight of the soil between them,
// which that soil carries only when it rests on the wall. A particle resting on the wall carries at
// least the weight above its centre, rho g d (d: its distance to the wall), and the extension across
// the layer is rho g 2d: at most twice the particle's own compression. A larger extension would be a
// pressure the soil does not carry: a stress-free grain (cohesionless, lifted or separating) would
// be pushed off the wall by its image alone and slide on that cushion without friction, since its
// own stress (the only shear the image copies) is zero. So |extension| <= 2 max(0, -sigma_nn):
// unchanged for any soil at rest on the wall, zero for a stress-free particle.
double hydrostatic_extension(double extension, double sigma_nn) {
  const double bound = 2.0 * std::max(0.0, -sigma_nn);
  return std::clamp(extension, -bound, bound);
}

void MirrorWalls::build(State& st, bool positions) {
  auto& soil = st.soil;
  auto& gh = st.ghosts;
  if (positions) {
    gh.clear();
    chain_.clear();
    const double reach = st.kernel->support() + st.neighbour_skin;  // images serve the list until its next build
    std::vector<int> near;
    for (std::size_t a = 0; a < soil.size(); ++a) {
      near.clear();
      for (std::size_t k = 0; k < walls_.size(); ++k) {
        const double d = walls_[k].distance(soil.x[a]);
        if (d < reach) near.push_back(static_cast<int>(k));
      }
      // One image per near wall and one per pair of them (corners), bounded before they are stored.
      const double images = static_cast<double>(gh.source.size() + near.size() * (near.size() + 1) / 2);
      if (auto why = exceeds(static_cast<double>(walls_.size()), "walls", images, count_limits().particles,
                             "image particles (soil particles near each wall and corner)"))
        throw InputError(file_ + ": [[walls]]: " + *why);
      for (std::size_t i = 0; i < near.size(); ++i) {
        gh.source.push_back(static_cast<int>(a));
        chain_.push_back({near[i]});
        for (std::size_t j = i + 1; j < near.size(); ++j) {  // corner image
          gh.source.push_back(static_cast<int>(a));
          chain_.push_back({near[i], near[j]});
        }
      }
    }
    gh.resize(gh.source.size());
  }
#pragma omp parallel for schedule(static) if(gh.source.size() >= kMinParallel)
  for (std::size_t g = 0; g < gh.source.size(); ++g) {
    const auto a = static_cast<std::size_t>(gh.source[g]);
    Vec2 x = soil.x[a], v = soil.v[a], v_slip = v;  // the image's velocity, and what it would be on free-slip walls
    Vec2 fixed_normal = Vec2::Zero();
    int fixed = 0;
    Stress s = soil.s[a];
    for (int k : chain_[g]) {
      const Image& w = walls_[static_cast<std::size_t>(k)];
      const Vec2 x_img = x - 2.0 * w.distance(x) * w.normal;
      s = reflect(s, w.normal, w.free_slip);
      // Normal stress extended with the hydrostatic gradient: d sigma_nn / dn = -rho g.n; bounded by
      // twice the particle's own normal compression (hydrostatic_extension).
      const double snn = s.xx * w.normal.x() * w.normal.x() + s.yy * w.normal.y() * w.normal.y() +
                         2.0 * s.xy * w.normal.x() * w.normal.y();
      const double dsnn = hydrostatic_extension(-soil.rho[a] * g_.dot(x_img - x), snn);
      s.xx += dsnn * w.normal.x() * w.normal.x();
      s.yy += dsnn * w.normal.y() * w.normal.y();
      s.xy += dsnn * w.normal.x() * w.normal.y();
      v = mirror_velocity(w, v);
      v_slip -= 2.0 * v_slip.dot(w.normal) * w.normal;
      if (!w.free_slip) {
        fixed_normal = w.normal;
        ++fixed;
      }
      x = x_img;
    }
    gh.x[g] = x;
    gh.v[g] = v;
    gh.jump[g] = v - v_slip;
    gh.jump_normal[g] = fixed == 1 ? fixed_normal : Vec2::Zero();
    gh.s[g] = s;
    gh.m[g] = soil.m[a];
    gh.rho[g] = soil.rho[a];
  }
}

double MirrorWalls::push(double d) const {
  if (d >= r0_) return 0.0;
  const double q = (r0_ - d) / r0_;
  return stiffness_ * q * q;
}

// Coulomb friction of the fixed walls as an impulse on the kicked velocity: the wall adds what the
// images' shear leaves short of stopping the particle's tangential motion, up to mu N half_dt. A
// particle whose load the Coulomb limit can carry thus ends every half kick at rest along the wall
// (static friction holds a steady load); one whose load exceeds it slides against mu N (kinetic).
// Applied as a force that stops at most the velocity already there (the former cap |v_t| / dt), the
// friction could only remove motion, never balance the load: a particle under a steady tangential
// load a_t crept at about a_t dt, and a slope held by the base crept in proportion to the step.
// The step's end kick and the next step's first kick see the same positions, stresses and pairs, so a
// reaction computed in one is kept (stamped with the step) for the other.
void MirrorWalls::kick(State& st, double half_dt) {
  const std::size_t n = st.soil.size();
  const double reach = st.kernel->support();
  reactions_.resize(n * walls_.size());
#pragma omp parallel for schedule(static) if(n >= kMinParallel)
  for (std::size_t a = 0; a < n; ++a) {
    const double mu = friction_[static_cast<std::size_t>(st.soil.material[a])];
    if (mu <= 0.0) continue;
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      if (walls_[k].free_slip) continue;
      const double d = walls_[k].distance(st.soil.x[a]);
      if (d >= reach || d < 0.0) continue;
      const Vec2& nw = walls_[k].normal;
      Vec2& v = st.soil.v[a];
      const Vec2 vt = v - v.dot(nw) * nw;
      const double speed = vt.norm();
      if (speed <= 0.0) continue;
      Stamped& kept = reactions_[a * walls_.size() + k];
      if (kept.step != st.step) kept = {st.step, image_reaction(st, a, k)};
      const Reaction& r = kept.reaction;
      const Vec2 dir = vt / speed;
      const double given = std::max(0.0, -r.tangential.dot(dir));  // what the images' shear resists already
      const double room = (mu * (std::max(0.0, r.normal) + push(d)) - given) * half_dt;
      if (room > 0.0) v -= std::min(speed, room) * dir;
    }
  }
}

void MirrorWalls::after_kick(State& s) { build(s, false); }

// The images' sources are in State (saved with it); the walls each was reflected across are ours.
void MirrorWalls::save(std::ostream& o) const {
  std::vector<int> flat;
  for (const auto& c : chain_) {
    flat.push_back(static_cast<int>(c.size()));
    flat.insert(flat.end(), c.begin(), c.end());
  }
  binary::put(o, flat);
}

void MirrorWalls::restore(std::istream& i) {
  std::vector<int> flat;
  binary::get(i, flat);
  chain_.clear();
  for (std::size_t k = 0; k < flat.size();) {
    const auto n = static_cast<std::size_t>(flat[k++]);
    if (k + n > flat.size()) throw std::runtime_error("checkpoint is corrupt (wall images)");
    chain_.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(k), flat.begin() + static_cast<std::ptrdiff_t>(k + n));
    k += n;
  }
}
void MirrorWalls::prepare(State& s) { build(s, s.rebuild_neighbours); }

// The wall's tangential resistance on particle a from wall k: what its images across k give through
// the stress term of eq. 2 (the soil's own shear, which the image copies), and the normal reaction
// they and the no-penetration push give. Both per unit mass.
MirrorWalls::Reaction MirrorWalls::image_reaction(const State& st, std::size_t a, std::size_t k) const {
  const std::size_t g0 = st.ghost_offset();
  const auto& soil = st.soil;
  const double ia = 1.0 / (soil.rho[a] * soil.rho[a]);
  const Stress& sa = soil.s[a];
  Vec2 f = Vec2::Zero();
  for_each_sph_pair(st, current_pairs(st), a, [&](const SphNeighbour& nb, const Vec2& xab, double dwr, std::uint32_t b) {
    if (b < g0) return;
    const auto& c = chain_[b - g0];
    if (c.size() != 1 || static_cast<std::size_t>(c[0]) != k) return;
    const double ib = 1.0 / (nb.rho * nb.rho);
    const double txx = sa.xx * ia + nb.s->xx * ib, tyy = sa.yy * ia + nb.s->yy * ib, txy = sa.xy * ia + nb.s->xy * ib;
    const Vec2 grad = dwr * xab;
    f += nb.m * Vec2(txx * grad.x() + txy * grad.y(), txy * grad.x() + tyy * grad.y());
  });
  return {f.dot(walls_[k].normal), f - f.dot(walls_[k].normal) * walls_[k].normal};
}

void MirrorWalls::forces(State& st) {
  const std::size_t n = st.soil.size();
  const double reach = st.kernel->support();
  std::size_t crossed = n;  // the lowest index of a particle behind a wall (deterministic report)
#pragma omp parallel for schedule(static) reduction(min : crossed) if(n >= kMinParallel)
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      const double d = walls_[k].distance(st.soil.x[a]);
      if (d >= reach) continue;
      if (d < 0.0) {
        crossed = std::min(crossed, a);
        continue;
      }
      st.soil.a[a] += push(d) * walls_[k].normal;
    }
  if (crossed == n) return;
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (walls_[k].distance(st.soil.x[crossed]) < 0.0) {
      std::ostringstream o;
      o << "guard 'wall crossing': soil particle " << st.soil.id[crossed] << " at (" << st.soil.x[crossed].x() << ", "
        << st.soil.x[crossed].y() << ") m crossed wall '" << names_[k] << "' at t = " << st.t
        << " s; likely cause: a time step too large for the impact speed (lower time.cfl)";
      throw RunAborted(o.str());
    }
}

}  // namespace sph
