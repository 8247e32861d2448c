#pragma once
// Uniform access to the SPH neighbours of a soil particle at this step: soil particles and wall
// images within the kernel support, from the step's kernel pairs (boundary particles of rigid
// bodies are not SPH neighbours: soil feels them only by contact).
#include "state/state.hpp"

#include <stdexcept>

namespace sph {

struct SphNeighbour {
  const Vec2* x;
  const Vec2* v;
  double m, rho;
  const Stress* s;
};

// The kernel pairs, checked to belong to the positions of this step.
inline const KernelPairs& current_pairs(const State& st) {
  if (st.pairs.step != st.step || st.pairs.first.size() != st.soil.size())
    throw std::logic_error("SPH kernel pairs are stale: State::refresh_kernel_pairs was not called after the positions changed");
  return st.pairs;
}

// Calls f(neighbour, x_ab, dW/dr / r, b) for every SPH pair (a, b) of soil particle a.
template <class F>
inline void for_each_sph_pair(const State& st, const KernelPairs& P, std::size_t a, F&& f) {
  const std::size_t ns = st.soil.size(), g0 = st.ghost_offset();
  const Vec2 xa = st.soil.x[a];
  const std::uint32_t* pj = P.j.data();
  const double* pw = P.dw_over_r.data();
  // Raw pointers: a store in f would otherwise make the compiler reload each vector's data pointer.
  const Vec2 *sx = st.soil.x.data(), *sv = st.soil.v.data(), *gx = st.ghosts.x.data(), *gv = st.ghosts.v.data();
  const double *sm = st.soil.m.data(), *srho = st.soil.rho.data(), *gm = st.ghosts.m.data(), *grho = st.ghosts.rho.data();
  const Stress *ss = st.soil.s.data(), *gs = st.ghosts.s.data();
  for (std::uint32_t k = P.first[a], end = P.last[a]; k < end; ++k) {
    const std::uint32_t b = pj[k];
    const std::size_t g = b - g0;  // used only when b is an image (b >= g0)
    const SphNeighbour nb = b < ns ? SphNeighbour{sx + b, sv + b, sm[b], srho[b], ss + b}
                                   : SphNeighbour{gx + g, gv + g, gm[g], grho[g], gs + g};
    f(nb, Vec2(xa - *nb.x), pw[k], b);
  }
}

}  // namespace sph
