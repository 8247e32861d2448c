#include "run/thread_governor.hpp"

#include <omp.h>

#include <algorithm>

namespace sph {

ThreadGovernor::ThreadGovernor(int max_threads) : max_(std::max(1, max_threads)), current_(max_) {}

void ThreadGovernor::before_step() {
  if (max_ > 1) omp_set_num_threads(threads());
}

void ThreadGovernor::release() const {
  if (max_ > 1) omp_set_num_threads(max_);
}

void ThreadGovernor::after_step(double seconds) {
  auto& t = tally_[threads()];
  ++t.steps;
  t.seconds += seconds;
  if (max_ == 1) return;
  window_s_ += seconds;
  if (++in_window_ < kWindow) return;
  const double mean = window_s_ / kWindow;
  in_window_ = 0;
  window_s_ = 0;
  if (probing_) {
    probing_ = false;
    since_probe_ = 0;
    // 5 %: below it the two are a tie and a switch would only chase the noise of shared cores.
    if (mean < 0.95 * last_current_mean_) {
      current_ = other();
      ++switches_;
      spacing_ = 1;
    } else {
      spacing_ = std::min(2 * spacing_, kMaxSpacing);
    }
    return;
  }
  last_current_mean_ = mean;
  if (++since_probe_ >= spacing_) probing_ = true;
}

nlohmann::json ThreadGovernor::summary() const {
  nlohmann::json per = nlohmann::json::object();
  for (const auto& [n, t] : tally_)
    per[std::to_string(n)] = {{"steps", t.steps}, {"mean_step_s", t.steps > 0 ? t.seconds / t.steps : 0.0}};
  return {{"max_threads", max_}, {"final_threads", current_}, {"switches", switches_}, {"per_thread_count", per}};
}

}  // namespace sph
