// Time to solution (numbers only, never pass/fail): a whole run, as a user waits for it, with the
// steps it took and its answer. One configuration per process (time_to_solution.sh runs them):
//   bench_time_to_solution column     the granular column (scenes/granular_column.toml) to 0.8 s at 2 mm;
//                                     answer: the toe (1 % of the mass beyond it)
//   bench_time_to_solution wall_0.5   the six-block wall at 0.5 cm (data/scenes/six_block_collapse_coarse.toml)
//   bench_time_to_solution wall_0.25  the six-block wall at 0.25 cm (data/scenes/six_block_collapse.toml)
// [--threads N] (default: OpenMP's), [--cfl X] (default: the scene's). Prints one JSON line.
//   bench_time_to_solution --table FILE.jsonl   those lines as a Markdown table
#include "run/openmp_defaults.hpp"
#include "run/simulation.hpp"
#include "scene/cfl_override.hpp"
#include "scene/scene.hpp"
#include "wall_model.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

int table(const char* path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "bench_time_to_solution: cannot read %s\n", path);
    return 1;
  }
  std::printf("| run | threads | cfl | steps | wall (s) | answer: front (m) | steps on 1 / 2 threads (governor) |\n"
              "|---|---|---|---|---|---|---|\n");
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto r = nlohmann::json::parse(line);
    std::string split = "-";
    if (r.contains("thread_governor")) {
      const auto& g = r["thread_governor"]["per_thread_count"];
      auto steps = [&](const char* k) { return g.contains(k) ? g[k]["steps"].get<long>() : 0L; };
      split = std::to_string(steps("1")) + " / " + std::to_string(steps("2"));
    }
    std::printf("| %s | %d | %.2f | %ld | %.1f | %.4f | %s |\n", r["what"].get<std::string>().c_str(),
                r["threads"].get<int>(), r["cfl"].get<double>(), r["steps"].get<long>(), r["wall_s"].get<double>(),
                r["front_m"].get<double>(), split.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  sph::apply_openmp_defaults(argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_time_to_solution column|wall_0.5|wall_0.25 [--threads N] [--cfl X]\n");
    return 2;
  }
  const std::string what = argv[1];
  if (what == "--table" && argc > 2) return table(argv[2]);
  for (int i = 2; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads") omp_set_num_threads(std::atoi(argv[++i]));
    else if (a == "--cfl") sph::cfl_override() = std::atof(argv[++i]);
  }
  nlohmann::json j{{"what", what}, {"threads", omp_get_max_threads()}};
  try {
    if (what == "column") {
      sph::Simulation sim(sph::load_scene(BENCH_SCENE_DIR "/granular_column.toml"));
      sph::RunOptions opt;
      opt.progress = false;
      const auto s = sim.run(opt);
      // The toe as validation/bar_collapse defines it: the x beyond which 1 % of the mass lies (the
      // particles have one mass); the farthest single grain scatters by centimetres from run to run.
      std::vector<double> x;
      for (const auto& p : sim.state().soil.x) x.push_back(p.x());
      const std::size_t k = x.size() - 1 - x.size() / 100;
      std::nth_element(x.begin(), x.begin() + static_cast<long>(k), x.end());
      j.update({{"cfl", sim.scene().cfl}, {"steps", s["steps"]}, {"wall_s", s["wall_time_s"]},
                {"front_m", x[k] + 0.5 * sim.scene().soil_spacing}, {"particles", sim.state().soil.size()}});
      if (s.contains("thread_governor")) j["thread_governor"] = s["thread_governor"];
    } else if (what == "wall_0.5" || what == "wall_0.25") {
      const std::string scene = std::string(SPH_DATA_DIR) + "/scenes/" +
                                (what == "wall_0.5" ? "six_block_collapse_coarse.toml" : "six_block_collapse.toml");
      const wall::Result r = wall::run(scene, wall::Inputs{}, wall::Options{});
      j.update({{"steps", r.steps}, {"wall_s", r.wall_s}, {"front_m", r.final.at(r.farthest).front},
                {"particles", r.soil_particles + r.boundary_particles}, {"collapsed", r.collapsed},
                {"completed", r.completed}});
      j["cfl"] = sph::cfl_override() > 0 ? sph::cfl_override() : sph::load_scene(scene).cfl;
    } else {
      std::fprintf(stderr, "bench_time_to_solution: unknown configuration '%s'\n", what.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_time_to_solution %s: %s\n", what.c_str(), e.what());
    return 1;
  }
  std::printf("%s\n", j.dump().c_str());
  return 0;
}
