#include "core/parallel.hpp"
#include "soil/artificial_viscosity.hpp"

#include "core/error.hpp"
#include "soil/linear_elastic.hpp"
#include "soil/sph_neighbour.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

ArtificialViscosity::ArtificialViscosity(const Scene& scene) {
  Keys k = scene.section("artificial_viscosity");
  alpha_ = k.number("alpha", "-", Range::non_negative());
  beta_ = k.number("beta", "-", Range::non_negative());
  k.finish();
  for (const auto& b : scene.soil) {
    const Material& m = scene.materials[static_cast<std::size_t>(b.material)];
    c_ = std::max(c_, std::sqrt(ElasticModuli::from_young_poisson(m.young, m.poisson).constrained() / m.density));
  }
  if (c_ <= 0) throw InputError(scene.file + ": effect 'stabilisation.artificial_viscosity' needs soil ([[soil]])");
}

void ArtificialViscosity::forces(State& st) {
  auto& soil = st.soil;
  const KernelPairs& P = current_pairs(st);
  const double h = st.kernel->h(), eps = 0.01 * h * h;
#pragma omp parallel for schedule(static) if(soil.size() >= kMinParallel)
  for (std::size_t a = 0; a < soil.size(); ++a) {
    Vec2 acc = Vec2::Zero();
    const Vec2 va = soil.v[a];
    const double rho_a = soil.rho[a];
    for_each_sph_pair(st, P, a, [&](const SphNeighbour& nb, const Vec2& xab, double dwr, std::uint32_t) {
      // Approaching pairs only (v_ab . x_ab < 0); receding ones get mu = 0 and so no term. Without
      // a branch: at rest the sign of v_ab . x_ab is noise and a branch on it mostly mispredicted.
      const double w = (va - *nb.v).dot(xab), vx = 0.5 * (w - std::abs(w));  // min(w, 0), exactly
      const double mu = h * vx / (xab.squaredNorm() + eps);
      const double pi = (-alpha_ * c_ * mu + beta_ * mu * mu) / (0.5 * (rho_a + nb.rho));
      acc -= nb.m * pi * (dwr * xab);
    });
    soil.a[a] += acc;
  }
}

}  // namespace sph
