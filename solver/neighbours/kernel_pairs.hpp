#pragma once
// The SPH pairs of a step: for each soil particle, the neighbours of the (skin-padded) list that are
// SPH particles (soil or wall images, not rigid-body particles) inside the kernel support, each with
// its kernel-gradient factor dW/dr / r (grad_a W_ab = x_ab dW/dr / r). Refreshed once per step from
// the positions (State::refresh_kernel_pairs), so the SPH loops of every effect neither re-test
// distances nor re-evaluate the kernel. Slots are those of the neighbour list: particle a owns
// [first[a], last[a]).
#include <cstdint>
#include <vector>

namespace sph {

struct KernelPairs {
  std::vector<std::uint32_t> first, last;  // per soil particle
  std::vector<std::uint32_t> j;            // neighbour index, numbered as State::points
  std::vector<double> dw_over_r;
  std::uint64_t step = ~std::uint64_t(0);  // State::step they were computed at (positions of that step)
  std::uint64_t generation = 0;            // counts refreshes: a key for what was computed from them
  std::size_t size() const;                // pairs held
};

}  // namespace sph
