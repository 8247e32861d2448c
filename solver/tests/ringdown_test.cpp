// Frequency and decay rate of a sampled ring-down (analysis/ringdown.hpp).
#include "analysis/ringdown.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace sph::analysis {
namespace {

struct Signal {
  std::vector<double> t, v;
};

Signal damped(double f, double zeta, double dt, double end, double phase = 0.3) {
  const double wn = 2 * std::numbers::pi * f / std::sqrt(1 - zeta * zeta), sigma = zeta * wn;
  Signal s;
  for (double t = 0; t < end; t += dt) {
    s.t.push_back(t);
    s.v.push_back(std::exp(-sigma * t) * std::cos(2 * std::numbers::pi * f * t + phase));
  }
  return s;
}

// 1000 samples a period: a sampled peak is low by at most (pi / 1000)^2 / 2 = 5e-6 of itself and a
// crossing is placed within one sample (1e-4 of the 1 s span): 1e-3 covers both with a margin.
constexpr double kSampling = 1e-3;

TEST(Ringdown, RecoversFrequencyAndDampingRatioOfALinearOscillator) {
  for (const double zeta : {0.005, 0.05, 0.2}) {
    const Signal s = damped(10.0, zeta, 1e-4, 1.0);
    const Ringdown r = fit_ringdown(s.t, s.v);
    EXPECT_NEAR(r.frequency_hz, 10.0, kSampling * 10.0) << zeta;
    EXPECT_NEAR(r.damping_ratio, zeta, kSampling * zeta) << zeta;
    EXPECT_GE(r.peaks, 19u) << zeta;
  }
}

TEST(Ringdown, FitsOnlyThePeaksBetweenFloorAndCeiling) {
  const Signal s = damped(10.0, 0.05, 1e-4, 2.0);
  const Ringdown all = fit_ringdown(s.t, s.v), part = fit_ringdown(s.t, s.v, 1e-2, 0.5);
  EXPECT_LT(part.peaks, all.peaks);
  EXPECT_LE(part.first_peak, 0.5);
  EXPECT_GE(part.last_peak, 1e-2);
  EXPECT_NEAR(part.damping_ratio, 0.05, kSampling * 0.05);
}

TEST(Ringdown, ASignalThatDoesNotOscillateHasNoResult) {
  Signal s;
  for (int i = 0; i < 100; ++i) {
    s.t.push_back(i * 1e-3);
    s.v.push_back(std::exp(-i * 1e-2));
  }
  const Ringdown r = fit_ringdown(s.t, s.v);
  EXPECT_EQ(r.peaks, 0u);
  EXPECT_TRUE(std::isnan(r.decay_rate));
}

}  // namespace
}  // namespace sph::analysis
