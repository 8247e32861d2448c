// The thread governor (run/thread_governor.hpp) fed synthetic step times: it must leave the full
// thread count when one thread is faster (a loaded machine), come back when the load goes, keep its
// choice on a tie, and probe rarely on a steady machine.
#include "run/thread_governor.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace sph {
namespace {

// Runs n steps whose time depends on the thread count the governor chose; returns the steps run on
// one thread.
long drive(ThreadGovernor& g, int n, const std::function<double(int)>& step_time) {
  long on_one = 0;
  for (int k = 0; k < n; ++k) {
    g.before_step();
    on_one += g.threads() == 1;
    g.after_step(step_time(g.threads()));
  }
  return on_one;
}

TEST(ThreadGovernor, LeavesTwoThreadsWhenOneIsFasterAndComesBack) {
  ThreadGovernor g(2);
  EXPECT_EQ(g.threads(), 2);
  drive(g, 20 * ThreadGovernor::kWindow, [](int t) { return t == 2 ? 2e-3 : 1e-3; });  // loaded
  EXPECT_EQ(g.summary()["final_threads"], 1);
  drive(g, 200 * ThreadGovernor::kWindow, [](int t) { return t == 2 ? 0.5e-3 : 1e-3; });  // quiet again
  EXPECT_EQ(g.summary()["final_threads"], 2);
  EXPECT_EQ(g.summary()["switches"], 2);
}

TEST(ThreadGovernor, KeepsItsChoiceOnATie) {
  ThreadGovernor g(2);
  drive(g, 100 * ThreadGovernor::kWindow, [](int t) { return t == 2 ? 1.0e-3 : 0.97e-3; });  // within 5 %
  EXPECT_EQ(g.summary()["switches"], 0);
}

// On a steady machine where two threads win, the probes on one thread back off to one window in
// kMaxSpacing + 1: after the first few, under 2 % of the steps.
TEST(ThreadGovernor, ProbesRarelyOnASteadyMachine) {
  ThreadGovernor g(2);
  const int windows = 2000;
  const long on_one = drive(g, windows * ThreadGovernor::kWindow, [](int t) { return t == 2 ? 0.5e-3 : 1e-3; });
  EXPECT_LT(static_cast<double>(on_one) / (windows * ThreadGovernor::kWindow), 0.02);
  EXPECT_EQ(g.summary()["switches"], 0);
}

TEST(ThreadGovernor, OneThreadIsOff) {
  ThreadGovernor g(1);
  EXPECT_EQ(drive(g, 1000, [](int) { return 1e-3; }), 1000);
  EXPECT_EQ(g.summary()["switches"], 0);
}

}  // namespace
}  // namespace sph
