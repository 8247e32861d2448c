#include "design.hpp"

#include <gsl/gsl_rng.h>

#include <cstdio>
#include <cstdlib>

#include <memory>
#include <numeric>

namespace wall {

const std::array<Range, kInputs>& ranges() {
  // Bases in data/six_block/README.md, "Input ranges for the uncertainty study".
  static const std::array<Range, kInputs> r{{{"mu_block_block", "-", 0.57, 0.67},
                                             {"mu_block_base", "-", 0.55, 0.65},
                                             {"mu_block_soil", "-", 0.51, 0.61},
                                             {"friction_angle", "deg", 18.3, 21.3},
                                             {"unit_weight", "N/m^3", 22.5e3, 23.5e3},
                                             {"young_modulus", "Pa", 1.0e6, 2.0e6}}};
  return r;
}

std::array<double, kInputs> as_vector(const Inputs& in) {
  return {in.mu_block_block, in.mu_block_base, in.mu_block_soil, in.friction_angle_deg, in.unit_weight, in.young_modulus};
}

Inputs with_values(const std::array<double, kInputs>& v) {
  Inputs in;
  in.mu_block_block = v[0];
  in.mu_block_base = v[1];
  in.mu_block_soil = v[2];
  in.friction_angle_deg = v[3];
  in.unit_weight = v[4];
  in.young_modulus = v[5];
  return in;
}

std::vector<std::array<double, kInputs>> latin_hypercube(int n, unsigned long seed) {
  const std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  const auto N = static_cast<std::size_t>(n);
  std::vector<std::array<double, kInputs>> x(N);
  std::vector<std::size_t> perm(N);
  for (std::size_t k = 0; k < kInputs; ++k) {
    std::iota(perm.begin(), perm.end(), 0);
    for (std::size_t i = N - 1; i > 0; --i)  // Fisher-Yates
      std::swap(perm[i], perm[gsl_rng_uniform_int(rng.get(), i + 1)]);
    const Range& r = ranges()[k];
    for (std::size_t i = 0; i < N; ++i) {
      const double u = (static_cast<double>(perm[i]) + gsl_rng_uniform(rng.get())) / static_cast<double>(N);
      x[i][k] = r.low + u * (r.high - r.low);
    }
  }
  return x;
}

int sample_points(const sph::CaseResults& res, int argc, char** argv, const char* program) {
  const std::vector<double> v =
      res.option_values(argc, argv, "--points", {1.0, static_cast<double>(kMaxSamples), false, false}, true);
  if (v.size() > 1) {
    std::fprintf(stderr, "%s: give --points at most once, an integer in [1, %d]\n", program, kMaxSamples);
    std::exit(2);
  }
  return v.empty() ? kSamples : static_cast<int>(v.front());
}

}  // namespace wall
