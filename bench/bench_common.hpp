#pragma once
// Shared by the benchmarks: build a scene from text, step it, and report per-second counters.
// Numbers only: nothing here passes or fails. Run one configuration per process (bench/run.sh
// does) so the resident-memory growth is this configuration's own.
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace bench {

// A 1 m square of Drucker-Prager soil on a lattice of about n particles, geostatic (K0), with a
// fixed base and a free-slip left wall when the effects name boundary.walls; its right face is
// free, so the soil slumps slowly and the neighbour list sees real motion. `effects` is the TOML
// list body; a section is written only with its effect.
inline std::string soil_lattice_scene(long n, const std::string& effects) {
  const double side = 1.0, dx = side / std::sqrt(static_cast<double>(n));
  std::ostringstream o;
  o << "name = \"bench\"\neffects = [" << effects << "]\n"
    << "[domain]\nmin = [-0.1, -0.1]\nmax = [" << 10 * side << ", " << 3 * side << "]\n"  // room for the slump of the free face
    << "[time]\nend = 1.0\n[kernel]\nh_over_dx = 1.3\n"
    << "[[materials]]\nname = \"soil\"\ndensity = 2344.6\nyoung_modulus = 1.5e6\npoisson_ratio = 0.3\n"
    << "friction_angle = 19.8\ndilatancy_angle = 0.0\ncohesion = 0.0\n"
    << "[[soil]]\nmaterial = \"soil\"\nspacing = " << dx << "\ninitial_stress = \"k0\"\n"
    << "rectangle = { min = [0.0, 0.0], max = [" << side << ", " << side << "] }\n";
  if (effects.find("boundary.walls") != std::string::npos)
    o << "[[walls]]\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\ntype = \"fixed\"\n"
      << "[[walls]]\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\ntype = \"free_slip\"\n";
  if (effects.find("artificial_viscosity") != std::string::npos) o << "[artificial_viscosity]\nalpha = 0.1\nbeta = 0.1\n";
  if (effects.find("artificial_stress") != std::string::npos) o << "[artificial_stress]\nepsilon = 0.5\nn = 2.55\n";
  return o.str();
}

inline double resident_bytes() {
  std::ifstream f("/proc/self/statm");
  double pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

// Steps the scene `threads` = st.range(1) threads and sets the counters:
//   particles            soil + rigid-body boundary particles
//   particle_steps/s     particles x steps per second
//   pair_interactions/s  SPH pairs inside the kernel support (each ordered pair once) per second
//   bytes_per_particle   resident-memory growth when the scene was built and first stepped / particles
//   builds_per_step      neighbour-list rebuilds per step (Verlet skin)
//   <effect>_ms/step     wall time per step of each effect whose name starts with one of `report`
inline void run_steps(benchmark::State& st, const std::string& scene_text, const std::vector<std::string>& report = {}) {
  omp_set_num_threads(static_cast<int>(st.range(1)));
  const double before = bench::resident_bytes();
  auto sim = std::make_unique<sph::Simulation>(sph::parse_scene(scene_text, "bench.toml"));
  sim->step();  // warm up caches and the first neighbour list
  const double particles = static_cast<double>(sim->state().soil.size() + sim->state().rigid.particles.size());
  const double per_particle = (bench::resident_bytes() - before) / particles;
  const std::size_t builds0 = sim->neighbour_builds();
  const auto seconds0 = sim->effect_seconds().get<std::map<std::string, double>>();
  double steps = 0, pairs = 0;
  for (auto _ : st) {
    sim->step();
    ++steps;
    pairs += static_cast<double>(sim->state().pairs.size());
  }
  using benchmark::Counter;
  st.counters["particles"] = particles;
  st.counters["particle_steps/s"] = Counter(particles * steps, Counter::kIsRate);
  st.counters["pair_interactions/s"] = Counter(pairs, Counter::kIsRate);
  st.counters["bytes_per_particle"] = per_particle;
  st.counters["threads"] = static_cast<double>(st.range(1));
  st.counters["builds_per_step"] = static_cast<double>(sim->neighbour_builds() - builds0) / steps;
  for (const auto& [name, s] : sim->effect_seconds().get<std::map<std::string, double>>())
    for (const auto& prefix : report)
      if (name.rfind(prefix, 0) == 0) {
        const auto before = seconds0.find(name);
        st.counters[name + "_ms/step"] = 1e3 * (s - (before == seconds0.end() ? 0.0 : before->second)) / steps;
      }
}

}  // namespace bench
