// sph: the solver's command line.  sph run SCENE.toml [--out DIR] [--end T] [--resume DIR]
//                                    sph effects   (lists the effects a scene may name)
#include "core/error.hpp"
#include "scene/effect_catalogue.hpp"
#include "run/openmp_defaults.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: sph run SCENE.toml [--out DIR] [--end SECONDS] [--resume DIR]\n"
               "       sph effects\n"
               "Runs one scene; writes DIR/soil.pvd, DIR/bodies.pvd (VTK frames) and DIR/summary.json.\n"
               "DIR defaults to out/<scene name>. Ctrl-C (SIGINT) or SIGTERM stops after the current step\n"
               "with DIR/checkpoint.bin; --resume DIR continues from it to the same state as an\n"
               "uninterrupted run. Exit: 0 done, 2 bad input, 3 unstable run stopped, 130 interrupted.\n");
  return 2;
}

int run(int argc, char** argv) {
  std::string scene_path, out, resume;
  double end = -1;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--end" && i + 1 < argc) end = std::stod(argv[++i]);
    else if (a == "--resume" && i + 1 < argc) resume = argv[++i];
    else if (!a.empty() && a[0] != '-' && scene_path.empty()) scene_path = a;
    else {
      std::fprintf(stderr, "sph run: unknown argument '%s'\n", a.c_str());
      return usage();
    }
  }
  if (scene_path.empty()) return usage();
  const sph::Scene scene = sph::load_scene(scene_path);
  if (!resume.empty()) {
    if (!out.empty() && out != resume) {
      std::fprintf(stderr, "sph run: --resume DIR writes into DIR; drop --out\n");
      return 2;
    }
    out = resume;
  }
  if (out.empty()) out = (std::filesystem::path("out") / scene.name).string();
  sph::Simulation sim(scene);
  if (!resume.empty()) {
    sim.restore_checkpoint((std::filesystem::path(resume) / "checkpoint.bin").string());
    std::printf("resumed from %s/checkpoint.bin at t = %.6g s, step %zu\n", resume.c_str(), sim.state().t,
                sim.state().step);
  }
  std::printf("scene %s: %zu soil particles, %zu boundary particles, %zu bodies; dt = %.3g s; end %.4g s\n",
              scene.file.c_str(), sim.state().soil.size(), sim.state().rigid.particles.size(),
              sim.state().rigid.bodies.size(), sim.state().dt, end >= 0 ? end : scene.end_time);
  std::printf("active effects:");
  for (const auto& n : sim.effect_names()) std::printf(" %s", n.c_str());
  std::printf("\n");
  sph::RunOptions opt;
  opt.out_dir = out;
  opt.end_time = end;
  opt.handle_signals = true;
  const auto summary = sim.run(opt);
  if (summary["status"] == "interrupted") {
    std::printf("interrupted at t = %.6g s (step %zu); checkpoint: %s/checkpoint.bin\n",
                summary["final_time_s"].get<double>(), summary["steps"].get<std::size_t>(), out.c_str());
    return 130;
  }
  std::printf("completed: t = %.6g s in %zu steps, %.2f s wall%s\n", summary["final_time_s"].get<double>(),
              summary["steps"].get<std::size_t>(), summary["wall_time_s"].get<double>(),
              summary.contains("stop_at_rest") && summary["stop_at_rest"]["reached"].get<bool>() ? " (at rest)" : "");
  if (summary.contains("removed_particles"))
    std::printf("soil particles removed after leaving the domain: %zu\n",
                summary["removed_particles"]["count"].get<std::size_t>());
  std::printf("time per effect (s):\n");
  for (const auto& [k, v] : summary["effect_seconds"].items()) std::printf("  %-40s %10.3f\n", k.c_str(), v.get<double>());
  std::printf("output: %s/summary.json\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  sph::apply_openmp_defaults(argv);
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  try {
    if (cmd == "run") return run(argc, argv);
    if (cmd == "effects") {
      for (const auto& [name, e] : sph::effect_catalogue()) std::printf("%-40s %s\n", name.c_str(), e.description.c_str());
      return 0;
    }
    if (cmd == "--help" || cmd == "-h") {
      usage();
      return 0;
    }
  } catch (const sph::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const sph::RunAborted& e) {
    std::fprintf(stderr, "run stopped: %s\n(the last good frame and summary.json are kept)\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return usage();
}
