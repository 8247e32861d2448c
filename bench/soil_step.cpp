// Throughput of the soil step (Google Benchmark): Drucker-Prager + artificial viscosity +
// artificial stress + walls + gravity on a square lattice of N particles, 1 and 2 threads, and the
// cost of each effect switched on alone. Counters: bench/bench_common.hpp.
#include "bench_common.hpp"

#include <string>

namespace {

const std::string kAll = "\"gravity\", \"soil.drucker_prager\", \"boundary.walls\", "
                         "\"stabilisation.artificial_viscosity\", \"stabilisation.artificial_stress\"";

void BM_SoilStep(benchmark::State& st) { bench::run_steps(st, bench::soil_lattice_scene(st.range(0), kAll)); }
BENCHMARK(BM_SoilStep)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// Each effect alone on top of the SPH soil it needs (soil.elastic is the bare continuum).
void BM_EffectAlone(benchmark::State& st, const std::string& effects) {
  bench::run_steps(st, bench::soil_lattice_scene(st.range(0), effects));
}
BENCHMARK_CAPTURE(BM_EffectAlone, soil_elastic, std::string("\"soil.elastic\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, soil_drucker_prager, std::string("\"soil.drucker_prager\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, elastic_plus_gravity, std::string("\"soil.elastic\", \"gravity\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, elastic_plus_walls, std::string("\"soil.elastic\", \"boundary.walls\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, elastic_plus_viscosity, std::string("\"soil.elastic\", \"stabilisation.artificial_viscosity\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EffectAlone, elastic_plus_artificial_stress, std::string("\"soil.elastic\", \"stabilisation.artificial_stress\""))->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
