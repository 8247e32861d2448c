#include "analysis/ringdown.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <numbers>

namespace sph::analysis {

Ringdown fit_ringdown(const std::vector<double>& t, const std::vector<double>& v, double floor, double ceiling) {
  Ringdown r;
  const std::size_t n = std::min(t.size(), v.size());
  std::vector<std::size_t> crossings;  // sample index after each sign change
  for (std::size_t i = 1; i < n; ++i)
    if ((v[i - 1] < 0) != (v[i] < 0)) crossings.push_back(i);
  std::vector<double> pt, pl;  // time and log |v| of each qualifying half-period peak
  std::vector<double> tc;      // the crossings that bound qualifying half periods
  for (std::size_t k = 1; k < crossings.size(); ++k) {
    std::size_t best = crossings[k - 1];
    for (std::size_t i = crossings[k - 1]; i < crossings[k]; ++i)
      if (std::abs(v[i]) > std::abs(v[best])) best = i;
    const double peak = std::abs(v[best]);
    if (peak < floor || peak > ceiling || peak == 0) continue;
    if (pt.empty()) r.first_peak = peak;
    r.last_peak = peak;
    pt.push_back(t[best]);
    pl.push_back(std::log(peak));
    if (tc.empty()) tc.push_back(t[crossings[k - 1]]);
    tc.push_back(t[crossings[k]]);
  }
  r.peaks = pt.size();
  if (r.peaks < 3) return r;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(pt.data(), 1, pl.data(), 1, pt.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  r.decay_rate = -c1;
  // Half periods between the first and last crossing of the fitted peaks (gaps, if any, are few).
  r.frequency_hz = 0.5 * static_cast<double>(r.peaks) / (tc.back() - tc.front());
  const double wd = 2 * std::numbers::pi * r.frequency_hz;
  r.damping_ratio = r.decay_rate / std::hypot(r.decay_rate, wd);
  return r;
}

}  // namespace sph::analysis
