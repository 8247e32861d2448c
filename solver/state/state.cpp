#include "core/parallel.hpp"
#include "state/state.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

void State::gather_points() {
  points.clear();
  points.reserve(soil.size() + rigid.particles.size() + ghosts.size());
  points.insert(points.end(), soil.x.begin(), soil.x.end());
  points.insert(points.end(), rigid.particles.x.begin(), rigid.particles.x.end());
  points.insert(points.end(), ghosts.x.begin(), ghosts.x.end());
}

void State::build_neighbours(double cutoff) {
  gather_points();
  neighbours.build(points, ghost_offset(), cutoff);
  refresh_kernel_pairs();
}

// dW/dr / r in place of r^2 over [begin, end). Also compiled for AVX2 and chosen at load time where
// the CPU has it: four pairs per square root and division instead of two, and no FMA in either
// version, so the same bits on any CPU.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
static void kernel_factors(const CubicSpline W, double* begin, double* end) {
  for (double* p = begin; p != end; ++p) *p = W.dW_over_r(std::sqrt(*p));
}

void State::refresh_kernel_pairs() {
  const std::size_t ns = soil.size(), g0 = ghost_offset();
  auto& P = pairs;
  P.step = step;
  ++P.generation;
  P.first.resize(ns);
  P.last.resize(ns);
  P.j.resize(neighbours.pairs());
  P.dw_over_r.resize(neighbours.pairs());
  if (!kernel || neighbours.size() < ns) {  // no SPH effect: no list, no pairs
    std::fill(P.first.begin(), P.first.end(), 0u);
    std::fill(P.last.begin(), P.last.end(), 0u);
    return;
  }
  const CubicSpline& W = *kernel;
  const double support2 = W.support() * W.support();
  // Raw pointers: the stores below would otherwise make the compiler reload every vector's data.
  const Vec2* xs = soil.x.data();
  const Vec2* xg = ghosts.x.data();
  std::uint32_t* pj = P.j.data();
  double* pw = P.dw_over_r.data();
#pragma omp parallel for schedule(static) if(ns >= kMinParallel)
  for (std::size_t a = 0; a < ns; ++a) {
    std::uint32_t k = neighbours.first(a);
    P.first[a] = k;
    const Vec2 xa = xs[a];
    for (const std::uint32_t *it = neighbours.begin(a), *end = neighbours.end(a); it != end; ++it) {
      const std::uint32_t b = *it;
      if (b >= ns && b < g0) continue;  // a rigid-body particle: contact, not SPH
      const Vec2 xab = xa - (b < ns ? xs[b] : xg[b - g0]);
      const double r2 = xab.squaredNorm();
      // Written always, kept when inside the support: no mispredicted branch per pair. The slot
      // holds r^2 until the loop below turns it into the factor.
      pj[k] = b;
      pw[k] = r2;
      k += r2 < support2 ? 1u : 0u;
    }
    P.last[a] = k;
    // The kernel factor of the pairs kept only (about 4 in 5 of the list's with the skin), in a loop
    // of its own over contiguous slots, so it vectorises: the same operations on each r, the same bits.
    kernel_factors(W, pw + P.first[a], pw + k);
  }
}

State::Pair State::closest_soil_pair() const {
  Pair p;
  double r2 = std::numeric_limits<double>::infinity();
  const std::size_t ns = soil.size();
  for (std::size_t a = 0; a < ns; ++a)
    for (const std::uint32_t *it = neighbours.begin(a), *end = neighbours.end(a); it != end; ++it)
      if (*it < ns && *it != a)
        if (const double d2 = (soil.x[a] - soil.x[*it]).squaredNorm(); d2 < r2) {
          r2 = d2;
          p.a = a;
          p.b = *it;
        }
  p.distance = std::sqrt(r2);
  return p;
}

std::size_t KernelPairs::size() const {
  std::size_t n = 0;
  for (std::size_t a = 0; a < first.size(); ++a) n += last[a] - first[a];
  return n;
}

}  // namespace sph
