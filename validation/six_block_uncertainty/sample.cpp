// One point of the six-block input-uncertainty sample (README.md here): the coarse wall model at
// the inputs of Latin-hypercube point --sample i (design.hpp), with the scene's contact model or --contact. Each point is its own CTest test so
// `ctest -j` spreads them; six_block_uncertainty gathers them.
#include "design.hpp"

#include "io/results.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace sph;

int main(int argc, char** argv) {
  // First: it answers --help and a missing --case / --results with the usage.
  CaseResults res(argc, argv, "validation",
                  "One Latin-hypercube point of the six-block input-uncertainty study: the coarse model shall run to "
                  "rest without a guard stop; its run-out is gathered by six_block_uncertainty.");
  // --points N: the design's size (default wall::kSamples); the gather must be given the same N.
  const int points = wall::sample_points(res, argc, argv, "six_block_sample");
  const std::vector<double> sample =
      res.option_values(argc, argv, "--sample", {0.0, static_cast<double>(points), false, true}, true);
  if (sample.size() != 1) {
    std::fprintf(stderr, "six_block_sample: give one --sample, an integer in [0, %d)\n", points);
    return 2;
  }
  // --end T: simulated end time in s (default 6.1: 6 s after the release). A shorter window is a
  // cheap rehearsal of the study's plumbing (its run-outs are not final), never its result.
  const std::vector<double> end_opt = res.option_values(argc, argv, "--end", {0.0, wall::kEndTime, true, false});
  const auto index = static_cast<std::size_t>(sample.front());
  const std::string contact = option_text(argc, argv, "--contact", {"particles", "surface"}, "");  // "": the scene's
  const auto point = wall::latin_hypercube(points, wall::kSeed)[index];
  // A point with weaker inputs can move the wall for longer than the nominal 2 s window (point 6 of
  // this design was still moving at 2.1 s with its wall 2.7 cm further out): 6 s after the release.
  wall::Options options;
  options.end_time = end_opt.empty() ? wall::kEndTime : end_opt.back();
  if (!end_opt.empty()) res.note("--end " + std::to_string(options.end_time) + " s: a shortened window, not the study's result");
  options.contact_model = contact;
  const wall::Result r = wall::run(std::string(SPH_DATA_DIR) + "/scenes/six_block_collapse_coarse.toml",
                                   wall::with_values(point), options);
  const std::string src = "input-uncertainty design (README)";
  if (!r.completed) res.note("run stopped by a guard: " + r.diagnosis);
  res.add({"run completed without a guard stop", r.completed ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
  res.add({"reached rest before the end time", r.at_rest ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
  res.add({"run-out of Block No. 1", r.final[static_cast<std::size_t>(r.farthest)].front, NAN, 0, "m", src, Check::info});
  res.add({"wall time", r.wall_s, NAN, 0, "s", src, Check::info});
  nlohmann::json inputs;
  for (std::size_t k = 0; k < wall::kInputs; ++k) inputs[wall::ranges()[k].name] = point[k];
  res.extra()["sample"] = {{"index", index}, {"of", points}, {"seed", wall::kSeed}, {"inputs", inputs},
                           {"runout_m", r.final[static_cast<std::size_t>(r.farthest)].front}, {"completed", r.completed},
                           {"at_rest", r.at_rest}, {"wall_s", r.wall_s}, {"end_time_s", options.end_time},
                           {"contact_model", contact.empty() ? "scene's (surface)" : contact}};
  res.effects(r.effects, r.effect_seconds);
  return res.write();
}
