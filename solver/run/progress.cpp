#include "run/progress.hpp"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace sph {

Progress::Progress(bool enabled, double t_start, double t_end)
    : on_(enabled && ::isatty(STDERR_FILENO)), t0_(t_start), t1_(t_end),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(double t, std::size_t steps) {
  if (!on_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < 1.0) return;
  if (!printed_) steps0_ = steps;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  if (!std::isfinite(t1_)) {  // run.stop_at_rest without an end time: no fraction to show
    std::fprintf(stderr, "\r  t = %.4g s (until at rest)  %zu steps  %.0f steps/s   ", t, steps,
                 static_cast<double>(steps) / wall);
    printed_ = true;
    return;
  }
  const double done = (t - t0_) / (t1_ - t0_);
  const double left = done > 0 ? wall * (1 - done) / done : 0;
  std::fprintf(stderr, "\r  t = %.4g / %.4g s (%4.1f %%)  %zu steps  %.0f steps/s  %.0f s left   ", t, t1_,
               100 * done, steps, static_cast<double>(steps) / wall, left);
  printed_ = true;
}

void Progress::finish() {
  if (printed_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace sph
