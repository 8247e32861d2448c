// Throughput of the contact step (Google Benchmark): the soil of soil_step.cpp (Drucker-Prager,
// viscosity, walls, gravity) with a row of rigid blocks resting on its surface, so the step carries
// soil-block contact, block-block contact, friction and the rigid bodies' sub-cycles. Counters:
// bench/bench_common.hpp, plus the milliseconds per step of each contact effect and of the bodies.
// Two benchmarks, one per contact model: ContactStep (the paper's particle model) and
// ContactStepSurface (particles against outlines, the default).
#include "bench_common.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace {

// Blocks 8 dx wide and 4 dx tall, a quarter spacing apart, boundary particles at dx / 2.
std::string scene_text(long n, const char* model) {
  const double side = 1.0, dx = side / std::sqrt(static_cast<double>(n));
  const double w = 8 * dx, hgt = 4 * dx, gap = 0.25 * dx;
  std::ostringstream o;
  o.precision(17);
  o << bench::soil_lattice_scene(n, "\"gravity\", \"soil.drucker_prager\", \"boundary.walls\", "
                                    "\"stabilisation.artificial_viscosity\", \"rigid_bodies\", \"contact.soil_block\", "
                                    "\"contact.block_block\", \"friction\"")
    << "[[materials]]\nname = \"block\"\ndensity = 2701.3\nyoung_modulus = 69e9\npoisson_ratio = 0.33\n"
    << "[contact]\ndamping_ratio = 0.5\nmodel = \"" << model << "\"\n"
    << "[friction]\npairs = [{a = \"block\", b = \"soil\", mu = 0.56}, {a = \"block\", b = \"block\", mu = 0.62}]\n";
  int k = 0;
  for (double x = gap; x + w <= side; x += w + gap, ++k)
    o << "[[bodies]]\nname = \"b" << k << "\"\nmaterial = \"block\"\nboundary_spacing = " << 0.5 * dx
      << "\nrectangle = {min = [" << x << ", " << side << "], max = [" << x + w << ", " << side + hgt << "]}\n";
  return o.str();
}

void BM_ContactStep(benchmark::State& st) {
  bench::run_steps(st, scene_text(st.range(0), "particles"), {"contact.", "rigid_bodies"});
}
void BM_ContactStepSurface(benchmark::State& st) {
  bench::run_steps(st, scene_text(st.range(0), "surface"), {"contact.", "rigid_bodies"});
}
BENCHMARK(BM_ContactStep)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);
BENCHMARK(BM_ContactStepSurface)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
