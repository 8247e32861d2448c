// Throughput of the contact step (Google Benchmark): the soil of soil_step.cpp (Drucker-Prager,
// viscosity, walls, gravity) with a row of rigid blocks resting on its surface, so the step carries
// soil-block contact, block-block contact, friction and the rigid bodies' sub-cycles. Counters:
// bench/bench_common.hpp, plus the milliseconds per step of each contact effect and of the bodies.
#include "bench_common.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace {

// Blocks 8 dx wide and 4 dx tall, a quarter spacing apart, boundary particles at dx / 2.
std::string scene_text(long n) {
  const double side = 1.0, dx = side / std::sqrt(static_cast<double>(n));
  const double w = 8 * dx, hgt = 4 * dx, gap = 0.25 * dx;
  std::ostringstream o;
  o.precision(17);
  o << "name = \"bench_contact\"\n"
    << "effects = [\"gravity\", \"soil.drucker_prager\", \"boundary.walls\", \"stabilisation.artificial_viscosity\", "
       "\"rigid_bodies\", \"contact.soil_block\", \"contact.block_block\", \"friction\"]\n"
    << "[domain]\nmin = [-0.1, -0.1]\nmax = [" << 10 * side << ", " << 3 * side << "]\n"  // room for the slump of the free face
    << "[time]\nend = 1.0\n[kernel]\nh_over_dx = 1.3\n"
    << "[[materials]]\nname = \"soil\"\ndensity = 2344.6\nyoung_modulus = 1.5e6\npoisson_ratio = 0.3\n"
    << "friction_angle = 19.8\ndilatancy_angle = 0.0\ncohesion = 0.0\n"
    << "[[materials]]\nname = \"block\"\ndensity = 2701.3\nyoung_modulus = 69e9\npoisson_ratio = 0.33\n"
    << "[[soil]]\nmaterial = \"soil\"\nspacing = " << dx << "\ninitial_stress = \"k0\"\n"
    << "rectangle = { min = [0.0, 0.0], max = [" << side << ", " << side << "] }\n"
    << "[[walls]]\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\ntype = \"fixed\"\n"
    << "[[walls]]\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\ntype = \"free_slip\"\n"
    << "[artificial_viscosity]\nalpha = 0.1\nbeta = 0.1\n"
    << "[contact]\ndamping_ratio = 0.5\n"
    << "[friction]\npairs = [{a = \"block\", b = \"soil\", mu = 0.56}, {a = \"block\", b = \"block\", mu = 0.62}]\n";
  int k = 0;
  for (double x = gap; x + w <= side; x += w + gap, ++k)
    o << "[[bodies]]\nname = \"b" << k << "\"\nmaterial = \"block\"\nboundary_spacing = " << 0.5 * dx
      << "\nrectangle = {min = [" << x << ", " << side << "], max = [" << x + w << ", " << side + hgt << "]}\n";
  return o.str();
}

void BM_ContactStep(benchmark::State& st) { bench::run_steps(st, scene_text(st.range(0)), {"contact.", "rigid_bodies"}); }
BENCHMARK(BM_ContactStep)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
