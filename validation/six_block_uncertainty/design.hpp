#pragma once
// The input-uncertainty design of the six-block wall: Latin-hypercube sample of
// the paper's measured inputs over the ranges of data/six_block/README.md ("Input ranges").
#include "wall_model.hpp"

#include "io/results.hpp"

#include <array>
#include <string>
#include <vector>

namespace wall {

struct Range {
  std::string name, unit;
  double low = 0, high = 0;  // uniform distribution on [low, high]
};

constexpr std::size_t kInputs = 6;
constexpr unsigned long kSeed = 20240605;  // fixed: the design is part of the case definition
// The default sample size (CMakeLists.txt: 10 > kInputs + 1, so the regression keeps 3 dof); the
// sample and gather programs take another with --points N, the same N for every point and the gather.
constexpr int kSamples = SIX_BLOCK_SAMPLES;
constexpr int kMaxSamples = 10000;  // a bound for --points, far above any affordable study
// Each point's simulated end time (sample.cpp; --end shortens it).
constexpr double kEndTime = kStudyEndTime;

// --points N of the sample and the gather (default kSamples): given more than once, or not an
// integer in [1, kMaxSamples], it ends the program with status 2 and a message naming `program`.
int sample_points(const sph::CaseResults& res, int argc, char** argv, const char* program);

// In the order of as_vector / with_values: mu block-block, mu block-base, mu block-soil,
// friction angle (deg), unit weight (N/m^3), Young's modulus (Pa).
const std::array<Range, kInputs>& ranges();
std::array<double, kInputs> as_vector(const Inputs& in);
Inputs with_values(const std::array<double, kInputs>& v);

// n points of a Latin hypercube on the ranges: each input's n strata in an independent random
// order (Fisher-Yates with gsl_rng mt19937, seed), one uniform point inside each stratum.
std::vector<std::array<double, kInputs>> latin_hypercube(int n, unsigned long seed);

}  // namespace wall
