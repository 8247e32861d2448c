#pragma once
// A decaying oscillation's frequency and decay rate from a sampled signal v(t) oscillating about
// zero (a ring-down): the frequency from the mean spacing of the zero crossings, the decay rate
// sigma from a least-squares line through log |v| at the half-period peaks (gsl_fit_linear), so
// that v ~ exp(-sigma t) cos(omega_d t). The damping ratio is sigma / sqrt(sigma^2 + omega_d^2),
// exact for a linear oscillator.
#include <cmath>
#include <cstddef>
#include <vector>

namespace sph::analysis {

struct Ringdown {
  double frequency_hz = NAN;   // damped frequency omega_d / (2 pi)
  double decay_rate = NAN;     // sigma, 1/s
  double damping_ratio = NAN;
  std::size_t peaks = 0;       // half-period peaks fitted (at least 3 for a result)
  double first_peak = 0, last_peak = 0;  // |v| at the first and last of them
};

// Only half periods whose peak lies in [floor, ceiling] are fitted (ceiling: skip a nonlinear
// start; floor: stop at round-off). NaN fields when fewer than 3 peaks qualify.
Ringdown fit_ringdown(const std::vector<double>& t, const std::vector<double>& v, double floor = 0,
                      double ceiling = INFINITY);

}  // namespace sph::analysis
