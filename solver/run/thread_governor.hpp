#pragma once
// Thread governor: while a run goes on, keeps the OpenMP thread count whose steps are fastest now.
//
// Why: on a machine whose cores are shared with other jobs, a two-thread step waits at every
// barrier for the thread whose core is taken, and can take twice as long as a one-thread step
// (measured: bench/README.md, "Threads"). Which count wins depends on the load, which changes
// during a run, so it is measured, not guessed: every so often the governor runs a short probe
// window of steps on the other candidate and compares its mean step time with the window just
// before on the current one. A probe that loses doubles the interval to the next (up to 64
// windows), so on a steady machine the probing costs under 2 % of the steps.
//
// The results do not depend on the thread count (every particle's sums are taken in the same
// neighbour order whatever the thread: stability_reproducibility), so the choice moves only time.
#include <nlohmann/json.hpp>

#include <map>

namespace sph {

class ThreadGovernor {
 public:
  // max_threads: the most threads a step may use; 1 switches the governor off.
  explicit ThreadGovernor(int max_threads);
  // Sets the thread count the next step runs on.
  void before_step();
  // Records the wall time of the step just taken.
  void after_step(double seconds);
  int threads() const { return probing_ ? other() : current_; }
  int max_threads() const { return max_; }
  // Gives the next parallel regions all max_threads again (a later run starts from the full count).
  void release() const;
  // Steps and mean step time per thread count, and the switches made.
  nlohmann::json summary() const;

  static constexpr int kWindow = 32;     // steps per window: spans about one neighbour-list rebuild
  static constexpr int kMaxSpacing = 64; // most windows between two probes

 private:
  int other() const { return current_ == max_ ? 1 : max_; }
  int max_, current_;
  bool probing_ = false;
  int in_window_ = 0, spacing_ = 1, since_probe_ = 0;
  double window_s_ = 0, last_current_mean_ = 0;
  int switches_ = 0;
  struct Tally { long steps = 0; double seconds = 0; };
  std::map<int, Tally> tally_;
};

}  // namespace sph
