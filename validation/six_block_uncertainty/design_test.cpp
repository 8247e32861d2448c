// What makes the input sample a Latin hypercube (McKay, Beckman & Conover 1979): for every input,
// each of the N equal-probability strata of its range holds exactly one of the N points. Checked
// for several N and seeds, so that a design putting points in the same stratum (a lost shuffle, a
// shared permutation, a stratum width off by one) fails here and not in a full-tier study.
#include "design.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace {

// The stratum of value x among n equal strata of [low, high]. A point drawn at a stratum's lower
// edge may land a round-off below it: within 1e-9 of a stratum width, the upper stratum is meant.
int stratum(double x, const wall::Range& r, int n) {
  const double q = (x - r.low) / (r.high - r.low) * n;
  const double f = std::floor(q);
  return static_cast<int>(q - f > 1.0 - 1e-9 ? f + 1.0 : f);
}

TEST(LatinHypercube, EveryStratumOfEveryInputHoldsExactlyOnePoint) {
  for (unsigned long seed : {wall::kSeed, 1ul, 987654321ul})
    for (int n : {1, 2, 7, 10, 20, 100}) {
      const auto design = wall::latin_hypercube(n, seed);
      ASSERT_EQ(design.size(), static_cast<std::size_t>(n));
      for (std::size_t k = 0; k < wall::kInputs; ++k) {
        const wall::Range& r = wall::ranges()[k];
        std::vector<int> count(static_cast<std::size_t>(n), 0);
        for (const auto& point : design) {
          ASSERT_GE(point[k], r.low) << r.name;
          ASSERT_LT(point[k], r.high) << r.name;
          const int s = stratum(point[k], r, n);
          ASSERT_GE(s, 0);
          ASSERT_LT(s, n);
          ++count[static_cast<std::size_t>(s)];
        }
        for (int s = 0; s < n; ++s)
          EXPECT_EQ(count[static_cast<std::size_t>(s)], 1)
              << r.name << ", N = " << n << ", seed " << seed << ": stratum " << s;
      }
    }
}

// The inputs are stratified independently: the same point's strata differ between inputs
// (identical permutations would put the sample on the diagonal, correlating every input).
TEST(LatinHypercube, InputsAreShuffledIndependently) {
  const int n = 100;
  const auto design = wall::latin_hypercube(n, wall::kSeed);
  for (std::size_t k = 1; k < wall::kInputs; ++k) {
    int same = 0;
    for (const auto& point : design)
      same += stratum(point[k], wall::ranges()[k], n) == stratum(point[0], wall::ranges()[0], n);
    // Two independent random permutations share on average one fixed point (Poisson(1)); 10 of
    // 100 has a probability below 1e-7.
    EXPECT_LT(same, 10) << wall::ranges()[k].name;
  }
}

}  // namespace

// The default design (N = wall::kSamples = 10, the fixed seed) is the one the accepted baseline was
// run with; making N a run-time option (--points) must not move it. Its first and last points, as
// computed when --points was added.
TEST(LatinHypercube, DefaultDesignIsUnchanged) {
  ASSERT_EQ(wall::kSamples, 10);
  const auto design = wall::latin_hypercube(wall::kSamples, wall::kSeed);
  const std::array<double, wall::kInputs> first{0.60932627564063291, 0.628326524803415,   0.5268723294977099,
                                                20.494881792878733,  23329.783614096232,  1959467.9232919589};
  const std::array<double, wall::kInputs> last{0.66906352758640431, 0.60300520607037478, 0.5495619101845659,
                                               20.189424754469655,  22784.894310845993,  1251965.1042995974};
  for (std::size_t k = 0; k < wall::kInputs; ++k) {
    EXPECT_NEAR(design.front()[k], first[k], 1e-12 * std::abs(first[k])) << wall::ranges()[k].name;
    EXPECT_NEAR(design.back()[k], last[k], 1e-12 * std::abs(last[k])) << wall::ranges()[k].name;
  }
  // Another N is another design, not a prefix of this one: the strata differ.
  EXPECT_NE(wall::latin_hypercube(20, wall::kSeed).front()[0], design.front()[0]);
}
