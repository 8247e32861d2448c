#include "core/parallel.hpp"
#include "soil/continuum.hpp"

#include "core/error.hpp"
#include "soil/sph_neighbour.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace sph {

SoilContinuum::SoilContinuum(const Scene& scene, std::string name, std::vector<std::unique_ptr<SoilLaw>> laws)
    : name_(std::move(name)), laws_(std::move(laws)), cfl_(scene.cfl), corrected_(scene.corrected_velocity_gradient) {
  for (std::size_t m = 0; m < laws_.size(); ++m)
    if (laws_[m]) {
      const double c = std::sqrt(laws_[m]->moduli().constrained() / scene.materials[m].density);
      c_max_ = std::max(c_max_, c);
    }
}

void SoilContinuum::initialise(State& s) {
  members_.assign(laws_.size(), {});
  for (std::size_t a = 0; a < s.soil.size(); ++a) {
    const int m = s.soil.material[a];
    if (m < 0 || static_cast<std::size_t>(m) >= laws_.size() || !laws_[static_cast<std::size_t>(m)])
      throw InputError(name_ + ": soil particle " + std::to_string(a) + " has a material without soil properties");
    members_[static_cast<std::size_t>(m)].push_back(a);
  }
}

// Per-point factors of the pair sums, once per point instead of once per pair: the same operations
// on the same values, so the sums are unchanged to the bit.
template <class F>
static void per_sph_point(const State& st, F&& f) {
  const std::size_t ns = st.soil.size(), g0 = st.ghost_offset(), ng = st.ghosts.size();
#pragma omp parallel for schedule(static) if(ns >= kMinParallel)
  for (std::size_t a = 0; a < ns; ++a) f(a, st.soil.m[a], st.soil.rho[a], st.soil.s[a]);
  for (std::size_t g = 0; g < ng; ++g) f(g0 + g, st.ghosts.m[g], st.ghosts.rho[g], st.ghosts.s[g]);
}

// The kernel-gradient correction of Bonet & Lok (1999): A^{ab} = sum_b (m_b/rho_b) (x_b - x_a)^a
// (grad_a W_ab)^b is the plain sum's gradient of v = x, so L A^-1 is exact for a linear field
// wherever A is invertible. A particle whose support is nearly empty in some direction (A's smaller
// singular value below kMinCorrection: a particle thrown loose) keeps the plain sum (A^-1 = I), as
// A^-1 would amplify its noise. Computed once per set of kernel pairs, for the forces and the
// velocity gradient at those positions.
void SoilContinuum::update_correction(const State& st) {
  constexpr double kMinCorrection = 0.25;  // A ~ I inside; ~0.5 normal to a straight free surface
  const KernelPairs& P = current_pairs(st);
  if (correction_generation_ == P.generation && correction_.size() == st.soil.size()) return;
  correction_.resize(st.soil.size());
#pragma omp parallel for schedule(static) if(st.soil.size() >= kMinParallel)
  for (std::size_t a = 0; a < st.soil.size(); ++a) {
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    for_each_sph_pair(st, P, a, [&](const SphNeighbour& nb, const Vec2& xab, double dwr, std::uint32_t) {
      A.noalias() -= ((nb.m / nb.rho) * xab) * (dwr * xab).transpose();
    });
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(A);
    correction_[a] = svd.singularValues()(1) >= kMinCorrection ? Eigen::Matrix2d(A.inverse()) : Eigen::Matrix2d::Identity();
  }
  correction_generation_ = P.generation;
}

// grad v at particle a (eqs 10, 12): L^{ab} = sum_b (m_b/rho_b) (v_b - v_a)^a (grad_a W_ab)^b, or
// L A^-1 with the correction.
void SoilContinuum::velocity_gradient(State& st) {
  auto& soil = st.soil;
  const KernelPairs& P = current_pairs(st);
  volume_.resize(st.ghost_offset() + st.ghosts.size());
  per_sph_point(st, [&](std::size_t k, double m, double rho, const Stress&) { volume_[k] = m / rho; });
  if (corrected_) update_correction(st);
  const std::size_t g0 = st.ghost_offset();
  const Vec2 *jump = st.ghosts.jump.data(), *jump_normal = st.ghosts.jump_normal.data();
#pragma omp parallel for schedule(static) if(soil.size() >= kMinParallel)
  for (std::size_t a = 0; a < soil.size(); ++a) {
    double lxx = 0, lxy = 0, lyx = 0, lyy = 0;
    const Vec2 va = soil.v[a];
    for_each_sph_pair(st, P, a, [&](const SphNeighbour& nb, const Vec2& xab, double dwr, std::uint32_t b) {
      const Vec2 grad = dwr * xab;
      const Vec2 dv = (*nb.v - va) * volume_[b];
      lxx += dv.x() * grad.x();
      lxy += dv.x() * grad.y();
      lyx += dv.y() * grad.x();
      lyy += dv.y() * grad.y();
      if (b < g0) return;
      // A no-slip wall's velocity jump counts by its derivative normal to the wall only: its part
      // along the wall is taken out again (GhostParticles::jump).
      const Vec2& n = jump_normal[b - g0];
      if (n.squaredNorm() == 0) return;
      const Vec2 dj = jump[b - g0] * volume_[b];
      const Vec2 along = grad - n.dot(grad) * n;
      lxx -= dj.x() * along.x();
      lxy -= dj.x() * along.y();
      lyx -= dj.y() * along.x();
      lyy -= dj.y() * along.y();
    });
    if (corrected_) {
      const Eigen::Matrix2d L = (Eigen::Matrix2d() << lxx, lxy, lyx, lyy).finished() * correction_[a];
      lxx = L(0, 0), lxy = L(0, 1), lyx = L(1, 0), lyy = L(1, 1);
    }
    soil.d[a] = {lxx, lyy, 0.5 * (lxy + lyx), 0.5 * (lxy - lyx)};
    soil.drho[a] = -soil.rho[a] * (lxx + lyy);
  }
}

void SoilContinuum::advance(State& st, double dt) {
  velocity_gradient(st);
  for (std::size_t m = 0; m < laws_.size(); ++m)
    if (laws_[m]) laws_[m]->update(st.soil.s, st.soil.d, st.soil.plastic_strain, members_[m], dt);
  auto& soil = st.soil;
#pragma omp parallel for schedule(static) if(soil.size() >= kMinParallel)
  for (std::size_t a = 0; a < soil.size(); ++a) soil.rho[a] += dt * soil.drho[a];
}

// Eq. 2 without C_ab (the stabilisation effects add theirs):
//   a_a += sum_b m_b (sigma_a A_a^-T / rho_a^2 + sigma_b A_b^-T / rho_b^2) . grad_a W_ab
// with A^-1 = I for the plain velocity gradient, so one loop serves both. With the correction each
// stress meets its particle's corrected kernel gradient: the force that does the work the corrected
// strain rate stores (the power sum_a V_a sigma_a : L_a of L = L_plain A^-1, rearranged by pairs),
// so the elastic energy is conserved as in the plain scheme; pairwise antisymmetric, so linear
// momentum is conserved too. Wall images keep A = I. The plain path stores sigma / rho^2 itself
// (no product with I), so its sums are those of the former separate plain loop, bit for bit.
void SoilContinuum::forces(State& st) {
  auto& soil = st.soil;
  const KernelPairs& P = current_pairs(st);
  if (corrected_) update_correction(st);
  traction_rho2_.resize(st.ghost_offset() + st.ghosts.size());
  const std::size_t ns = soil.size();
  per_sph_point(st, [&](std::size_t k, double, double rho, const Stress& s) {
    const double i = 1.0 / (rho * rho);
    const Eigen::Matrix2d sigma = (Eigen::Matrix2d() << s.xx * i, s.xy * i, s.xy * i, s.yy * i).finished();
    traction_rho2_[k] = corrected_ && k < ns ? Eigen::Matrix2d(sigma * correction_[k].transpose()) : sigma;
  });
#pragma omp parallel for schedule(static) if(ns >= kMinParallel)
  for (std::size_t a = 0; a < ns; ++a) {
    const Eigen::Matrix2d& ta = traction_rho2_[a];
    Vec2 acc = Vec2::Zero();
    for_each_sph_pair(st, P, a, [&](const SphNeighbour& nb, const Vec2& xab, double dwr, std::uint32_t b) {
      const Eigen::Matrix2d t = ta + traction_rho2_[b];
      const Vec2 grad = dwr * xab;
      acc += nb.m * Vec2(t(0, 0) * grad.x() + t(0, 1) * grad.y(), t(1, 0) * grad.x() + t(1, 1) * grad.y());
    });
    soil.a[a] += acc;
  }
}

// CFL condition with the elastic (P-wave) speed: dt <= cfl * h / (c_p + |v|_max).
double SoilContinuum::stable_dt(const State& st) const {
  const auto& v = st.soil.v;
  double v2 = 0;
#pragma omp parallel for schedule(static) reduction(max : v2) if(v.size() >= kMinParallel)
  for (std::size_t a = 0; a < v.size(); ++a) v2 = std::max(v2, v[a].squaredNorm());
  return cfl_ * st.kernel->h() / (c_max_ + std::sqrt(v2));
}

// Complementary elastic energy sum (m / rho) (sigma : C^-1 : sigma) / 2 per unit thickness.
double SoilContinuum::potential_energy(const State& st) const {
  double e = 0;
  for (std::size_t m = 0; m < laws_.size(); ++m) {
    if (!laws_[m]) continue;
    const ElasticModuli mod = laws_[m]->moduli();
    for (std::size_t a : members_[m]) {
      const Stress& s = st.soil.s[a];
      const double p = s.mean();
      const double w = p * p / (2.0 * mod.bulk) + s.J2() / (2.0 * mod.shear);
      e += w * st.soil.m[a] / st.soil.rho[a];
    }
  }
  return e;
}

namespace {

class ElasticLaw : public SoilLaw {
 public:
  explicit ElasticLaw(ElasticModuli m) : m_(m) {}
  ElasticModuli moduli() const override { return m_; }
  void update(std::vector<Stress>& s, const std::vector<StrainRate>& d, std::vector<double>&,
              const std::vector<std::size_t>& which, double dt) const override {
#pragma omp parallel for schedule(static) if(which.size() >= kMinParallel)
    for (std::size_t k = 0; k < which.size(); ++k) {
      const std::size_t a = which[k];
      s[a] += dt * (jaumann_rate(s[a], d[a].spin) + elastic_rate(d[a], m_));
    }
  }

 private:
  ElasticModuli m_;
};

}  // namespace

std::unique_ptr<Effect> make_elastic_soil(const Scene& scene) {
  std::vector<std::unique_ptr<SoilLaw>> laws(scene.materials.size());
  std::vector<bool> used(scene.materials.size(), false);
  for (const auto& b : scene.soil) used[static_cast<std::size_t>(b.material)] = true;
  for (std::size_t m = 0; m < laws.size(); ++m)
    if (used[m])
      laws[m] = std::make_unique<ElasticLaw>(
          ElasticModuli::from_young_poisson(scene.materials[m].young, scene.materials[m].poisson));
  return std::make_unique<SoilContinuum>(scene, "soil.elastic", std::move(laws));
}

}  // namespace sph
