#include "core/parallel.hpp"
#include "soil/artificial_stress.hpp"

#include "core/error.hpp"
#include "soil/sph_neighbour.hpp"

#include <cmath>
#include <limits>

namespace sph {

Stress artificial_stress(const Stress& s, double rho, double epsilon) {
  const double c = 0.5 * (s.xx + s.yy), hd = 0.5 * (s.xx - s.yy);
  const double rad = std::sqrt(hd * hd + s.xy * s.xy);
  const double s1 = c + rad, s2 = c - rad;  // in-plane principal stresses, s1 >= s2
  const double k = -epsilon / (rho * rho);
  if (s2 > 0) return k * Stress{s.xx, s.yy, s.xy, 0.0};  // both tensile: R = k sigma (any frame)
  if (!(s1 > 0)) return {};                             // no tension
  // s1 > 0 >= s2, so s1 - s2 >= s1 > 0: R = k s1 P1, P1 = (sigma - s2 I) / (s1 - s2).
  const double f = k * s1 / (s1 - s2);
  return {f * (s.xx - s2), f * (s.yy - s2), f * s.xy, 0.0};
}

ArtificialStress::ArtificialStress(const Scene& scene) {
  Keys k = scene.section("artificial_stress");
  epsilon_ = k.number("epsilon", "-", {0.0, 1.0, false, false});
  n_ = k.number("n", "-", {1.0, std::numeric_limits<double>::infinity(), false, false});
  k.finish();
  if (scene.soil.empty()) throw InputError(scene.file + ": effect 'stabilisation.artificial_stress' needs soil ([[soil]])");
  dx_ = scene.soil_spacing;
}

void ArtificialStress::initialise(State& st) { inv_w_dx_ = 1.0 / st.kernel->W(dx_); }

// Eq. 2's C_ab, artificial-stress part: a_a += sum_b m_b (R_a + R_b) f_ab^n . grad_a W_ab.
void ArtificialStress::forces(State& st) {
  auto& soil = st.soil;
  const KernelPairs& P = current_pairs(st);
  const auto& W = *st.kernel;
  const std::size_t ns = soil.size(), g0 = st.ghost_offset(), ng = st.ghosts.size();
  r_.resize(g0 + ng);
  bool tension = false;
  auto r_of = [&](std::size_t k, const Stress& s, double rho) {
    r_[k] = artificial_stress(s, rho, epsilon_);
    return r_[k].xx != 0.0 || r_[k].yy != 0.0 || r_[k].xy != 0.0;
  };
#pragma omp parallel for schedule(static) reduction(|| : tension) if(ns >= kMinParallel)
  for (std::size_t a = 0; a < ns; ++a) tension = r_of(a, soil.s[a], soil.rho[a]) || tension;
#pragma omp parallel for schedule(static) reduction(|| : tension) if(ng >= kMinParallel)
  for (std::size_t g = 0; g < ng; ++g) tension = r_of(g0 + g, st.ghosts.s[g], st.ghosts.rho[g]) || tension;
  // R is exactly zero without tension (cohesionless soil in compression): the sum is exactly zero.
  if (!tension) return;
#pragma omp parallel for schedule(static) if(ns >= kMinParallel)
  for (std::size_t a = 0; a < ns; ++a) {
    const Stress& ra = r_[a];
    Vec2 acc = Vec2::Zero();
    for_each_sph_pair(st, P, a, [&](const SphNeighbour& nb, const Vec2& xab, double dwr, std::uint32_t b) {
      const Stress& rb = r_[b];
      const double txx = ra.xx + rb.xx, tyy = ra.yy + rb.yy, txy = ra.xy + rb.xy;
      if (txx == 0.0 && tyy == 0.0 && txy == 0.0) return;  // no tension at either end (exactly zero R)
      const double fn = std::pow(W.W(xab.norm()) * inv_w_dx_, n_);
      const Vec2 grad = dwr * xab;
      acc += (nb.m * fn) * Vec2(txx * grad.x() + txy * grad.y(), txy * grad.x() + tyy * grad.y());
    });
    soil.a[a] += acc;
  }
}

}  // namespace sph
