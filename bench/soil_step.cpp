// Throughput of the soil step (Google Benchmark): Drucker-Prager + artificial viscosity +
// artificial stress + walls + gravity on a square lattice of N particles, 1 and 2 threads, and the
// cost of each effect switched on alone. Counters: bench/bench_common.hpp.
#include "bench_common.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace {

std::string scene_text(long n, const std::string& effects) {
  const double side = 1.0, dx = side / std::sqrt(static_cast<double>(n));
  std::ostringstream o;
  o << "name = \"bench\"\neffects = [" << effects << "]\n"
    << "[domain]\nmin = [-0.1, -0.1]\nmax = [" << 10 * side << ", " << 3 * side << "]\n"  // room for the slump of the free face
    << "[time]\nend = 1.0\n[kernel]\nh_over_dx = 1.3\n"
    << "[[materials]]\nname = \"soil\"\ndensity = 2344.6\nyoung_modulus = 1.5e6\npoisson_ratio = 0.3\n"
    << "friction_angle = 19.8\ndilatancy_angle = 0.0\ncohesion = 0.0\n"
    << "[[soil]]\nmaterial = \"soil\"\nspacing = " << dx << "\ninitial_stress = \"k0\"\n"
    << "rectangle = { min = [0.0, 0.0], max = [" << side << ", " << side << "] }\n";
  // A section is only allowed with its effect.
  if (effects.find("boundary.walls") != std::string::npos)
    o << "[[walls]]\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\ntype = \"fixed\"\n"
      << "[[walls]]\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\ntype = \"free_slip\"\n";
  if (effects.find("artificial_viscosity") != std::string::npos) o << "[artificial_viscosity]\nalpha = 0.1\nbeta = 0.1\n";
  if (effects.find("artificial_stress") != std::string::npos) o << "[artificial_stress]\nepsilon = 0.5\nn = 2.55\n";
  return o.str();
}

const std::string kAll = "\"gravity\", \"soil.drucker_prager\", \"boundary.walls\", "
                         "\"stabilisation.artificial_viscosity\", \"stabilisation.artificial_stress\"";

void BM_SoilStep(benchmark::State& st) { bench::run_steps(st, scene_text(st.range(0), kAll)); }
BENCHMARK(BM_SoilStep)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// Each effect alone on top of the SPH soil it needs (soil.elastic is the bare continuum).
void BM_EffectAlone(benchmark::State& st, const std::string& effects) {
  bench::run_steps(st, scene_text(st.range(0), effects));
}
BENCHMARK_CAPTURE(BM_EffectAlone, soil_elastic, std::string("\"soil.elastic\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, soil_drucker_prager, std::string("\"soil.drucker_prager\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, elastic_plus_gravity, std::string("\"soil.elastic\", \"gravity\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, elastic_plus_walls, std::string("\"soil.elastic\", \"boundary.walls\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, elastic_plus_viscosity, std::string("\"soil.elastic\", \"stabilisation.artificial_viscosity\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, elastic_plus_artificial_stress, std::string("\"soil.elastic\", \"stabilisation.artificial_stress\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
