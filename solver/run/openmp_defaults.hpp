#pragma once
// The OpenMP spin count the programs use unless the user sets one (OMP_WAIT_POLICY or
// GOMP_SPINCOUNT in the environment): 1000 spins at a barrier before a waiting thread sleeps.
//
// Why: libgomp's default spins 300,000 times, so beside a busy process a thread waiting for its
// partner (whose core is taken) keeps its own core instead of yielding it; 1000 is libgomp's own
// choice for an oversubscribed machine. Measured with bench_soil_step, 2 threads (bench/README.md,
// "Threads"): on a quiet machine 1.92 ms per step at 10^4 particles against 1.88 ms with the
// default, 17.2 ms against 18.4 ms at 10^5; beside a busy process 3.85 ms against 7.10 ms and
// 36.5 ms against 45.5 ms. OMP_WAIT_POLICY = passive (sleep at once) is as good loaded but costs
// 37 % at 10^4 on a quiet machine (2.58 ms).
//
// libgomp reads its environment once, in a shared-library constructor that runs before main (and
// before an executable's .preinit_array: measured), so the setting is made by re-executing the
// program once with it; a failed exec leaves the runtime's default and the run goes on.
namespace sph {
void apply_openmp_defaults(char** argv);
}
