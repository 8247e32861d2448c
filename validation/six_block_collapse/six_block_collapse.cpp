// Case W1: collapse of the six-block segmental retaining wall (paper sect. 3-4,
// README.md here). One resolution per run: --level coarse (0.5 cm soil spacing) or fine (0.25 cm,
// the paper's). Geostatic phase with the blocks held, release, collapse until at rest; the run-out
// of Block No. 1 (the farthest-travelling block, README) against the experiment and the paper's SPH.
#include "wall_model.hpp"

#include "io/results.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kRunoutExperiment = 0.68;  // m, "~68cm" from the left-most boundary (paper sect. 4)
constexpr double kRunoutPaperSph = 0.675;   // m, the paper's SPH (sect. 4)

void write_blocks(const std::string& path, const std::vector<wall::Block>& blocks) {
  std::ofstream o(path);
  for (const auto& b : blocks) {
    for (int v = 0; v <= 4; ++v) o << b.corners[static_cast<std::size_t>(v % 4)][0] << ',' << b.corners[static_cast<std::size_t>(v % 4)][1] << '\n';
    o << '\n';
  }
}

void write_soil(const std::string& path, const std::vector<std::array<double, 3>>& soil) {
  std::ofstream o(path);
  o << "x_m,y_m,plastic_strain\n";
  for (const auto& p : soil) o << p[0] << ',' << p[1] << ',' << p[2] << '\n';
}

// Renders one configuration with reports/gnuplot/six_block.gp; returns the PNG path or "" on failure.
std::string picture(CaseResults& res, const std::string& stem, const std::string& title) {
  const std::string cmd = std::string("\"") + VV_GNUPLOT_EXECUTABLE + "\" -e \"soil='" + res.file(stem + "_soil.csv") +
                          "'; blocks='" + res.file(stem + "_blocks.csv") + "'; out='" + res.file(stem) +
                          "'; plot_title='" + title + "'; runout=" + std::to_string(kRunoutExperiment) +
                          "; runout_label='experiment ~68 cm'\" \"" + VV_GNUPLOT_DIR + "/six_block.gp\"";
  if (std::system(cmd.c_str()) != 0) {
    res.note("gnuplot failed for " + stem + ".png: " + cmd);
    return "";
  }
  return res.file(stem + ".png");
}

}  // namespace

int main(int argc, char** argv) {
  std::string level = "coarse";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--level") level = argv[i + 1];
  const std::string contact = option_text(argc, argv, "--contact", {"particles", "surface"}, "");  // "": the scene's
  if (level != "coarse" && level != "fine" && level != "finest") {
    std::fprintf(stderr, "six_block_collapse: --level must be coarse (0.5 cm), fine (0.25 cm) or finest (0.125 cm), got '%s'\n",
                 level.c_str());
    return 2;
  }
  CaseResults res(argc, argv, "validation",
                  "With the paper's inputs (sect. 3-4) the final run-out of Block No. 1 (the farthest-travelling "
                  "block) shall lie within 5 % of the experiment's ~68 cm from the left-most boundary at the paper's "
                  "soil spacing of 0.25 cm; the run shall reach rest without a guard stop.");
  const std::string scene =
      std::string(SPH_DATA_DIR) + (level == "coarse" ? "/scenes/six_block_collapse_coarse.toml" : "/scenes/six_block_collapse.toml");

  wall::Options opt;
  opt.contact_model = contact;
  if (level == "finest") opt.spacing_scale = 0.5;  // the paper's scene with every spacing halved: 0.125 cm
  opt.vtk_dir = res.file("vtk_" + level);
  opt.series_csv = res.file("blocks_time_" + level + ".csv");
  opt.snapshot_after = {0.0, 0.1, 0.2, 0.4};
  const wall::Result r = wall::run(scene, wall::Inputs{}, opt);

  const std::string src_exp = "experiment, paper sect. 4 (~68 cm), data/six_block/reference.csv";
  const std::string src = "case requirement (README)";
  if (!r.completed) res.note("run stopped by a guard: " + r.diagnosis);
  res.add({"run completed without a guard stop", r.completed ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
  res.add({"reached rest (KE < 1e-4 of peak) before the end time", r.at_rest ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
  // Geostatic criterion (README): at the release the kinetic energy is below 1e-6 of M g H, an rms
  // speed of sqrt(2e-6 g H) = 1.7 mm/s, against ~1 m/s once the wall falls.
  res.add({"geostatic KE at release / (M_soil g H)", r.ke_release_ratio, 0.0, 1e-6, "-", "README (stated criterion)", Check::at_most});

  // The experiment's sharper datum (paper sect. 3): the wall of 6 courses collapsed (5 stood).
  res.add({"wall collapses (a block moves > 1.25 cm or turns > 15 deg)", r.collapsed ? 1.0 : 0.0, 1.0, 1.0, "-",
           "experiment, paper sect. 3 (6 courses collapse)", Check::at_least});
  res.add({"largest block displacement", r.largest_move, NAN, 0, "m", "", Check::info});
  res.add({"largest block rotation", r.largest_turn_deg, NAN, 0, "deg", "", Check::info});
  const wall::Block& no1 = r.final[static_cast<std::size_t>(r.farthest)];
  // 5 % of 68 cm = 3.4 cm: the requirement, judged at every level (a miss is red wherever it is
  // measured); the coarse level's numerical uncertainty is estimated in six_block_uncertainty.
  res.add({"run-out of Block No. 1 (farthest block front) vs experiment", no1.front, kRunoutExperiment, 0.05, "m", src_exp,
           Check::relative});
  res.add({"run-out of Block No. 1 vs the paper's SPH", no1.front, kRunoutPaperSph, 0.05, "m", "paper sect. 4 (67.5 cm)", Check::info});
  res.add({"run-out error vs experiment", no1.front - kRunoutExperiment, NAN, 0, "m", src_exp, Check::info});
  res.add({"run-out error vs the paper's SPH", no1.front - kRunoutPaperSph, NAN, 0, "m", "paper sect. 4", Check::info});
  res.add({"Block No. 1 = course from the bottom", static_cast<double>(r.farthest + 1), NAN, 0, "-", "README", Check::info});
  res.add({"top block (course 6) front", r.final[5].front, NAN, 0, "m", src, Check::info});
  res.add({"soil toe", r.toe, NAN, 0, "m", src, Check::info});
  res.add({"failure zone area (plastic strain > 5 %)", r.failure_area, NAN, 0, "m^2/m", src, Check::info});
  res.add({"failure zone: farthest initial x behind the wall (min x0)", r.failure_x0_min, NAN, 0, "m", src, Check::info});
  res.add({"soil particles", static_cast<double>(r.soil_particles), 11304, 0, "-", "paper sect. 4 (11,304 at 0.25 cm)", Check::info});
  res.add({"steps", static_cast<double>(r.steps), NAN, 0, "-", src, Check::info});
  res.add({"simulated time (geostatic + collapse)", r.t_end, NAN, 0, "s", src, Check::info});
  res.add({"wall time", r.wall_s, NAN, 0, "s", src, Check::info});

  nlohmann::json table = nlohmann::json::array();
  std::ofstream bt(res.file("blocks_final_" + level + ".csv"));
  bt << "course,front_initial_m,front_final_m,x_com_m,y_com_m,rotation_deg\n";
  for (int i = 0; i < static_cast<int>(r.final.size()); ++i) {
    const auto& b = r.final[static_cast<std::size_t>(i)];
    const auto& b0 = r.initial[static_cast<std::size_t>(i)];
    bt << i + 1 << ',' << b0.front << ',' << b.front << ',' << b.com_x << ',' << b.com_y << ',' << b.angle_deg << '\n';
    table.push_back({{"course", i + 1}, {"front_initial_m", b0.front}, {"front_m", b.front}, {"x_com_m", b.com_x},
                     {"y_com_m", b.com_y}, {"rotation_deg", b.angle_deg}});
    std::printf("  block %d: front %.4f m (from %.4f), com (%.4f, %.4f) m, rotation %.1f deg\n", i + 1, b.front, b0.front,
                b.com_x, b.com_y, b.angle_deg);
  }
  bt.close();
  std::ofstream sf(res.file("surface_" + level + ".csv"));
  sf << "x_m,height_m\n";
  for (const auto& p : r.surface) sf << p[0] << ',' << p[1] << '\n';
  sf.close();

  // Pictures: the snapshots and the final configuration.
  nlohmann::json pictures = nlohmann::json::array();
  for (const auto& sn : r.snapshots) {
    char stem[64];
    std::snprintf(stem, sizeof stem, "snapshot_%s_t%03d", level.c_str(), static_cast<int>(std::lround(sn.t * 1000)));
    write_soil(res.file(std::string(stem) + "_soil.csv"), sn.soil);
    write_blocks(res.file(std::string(stem) + "_blocks.csv"), sn.blocks);
    char title[128];
    std::snprintf(title, sizeof title, "six-block wall, %s, t = %.3f s after release", level.c_str(), sn.t);
    if (auto p = picture(res, stem, title); !p.empty()) pictures.push_back(p);
  }
  {
    const std::string stem = "final_" + level;
    write_blocks(res.file(stem + "_blocks.csv"), r.final);
    write_soil(res.file(stem + "_soil.csv"), r.final_soil);
    char title[160];
    std::snprintf(title, sizeof title, "six-block wall, %s, final (t = %.2f s after release): Block No. 1 front %.1f cm",
                  level.c_str(), r.t_end - r.t_release, 100 * no1.front);
    if (auto p = picture(res, stem, title); !p.empty()) pictures.push_back(p);
  }
  res.series("blocks_time", opt.series_csv);
  res.series("blocks_final", res.file("blocks_final_" + level + ".csv"));
  res.series("surface", res.file("surface_" + level + ".csv"));
  res.effects(r.effects, r.effect_seconds);
  res.note("VTK frames (soil.pvd, bodies.pvd) for ParaView in vtk_" + level + "/ next to this file.");
  res.note("Why the wall stands (validation/six_block_collapse/README.md, 'the limit state, part by part'): the block "
           "friction (sliding_block, flat_stop, wall_push) and the soil's thrust (active_earth_pressure) meet their "
           "references; the whole wall sits 4 % above its limit state with the paper's inputs (six_block_strength: "
           "the model's factor of safety; six_block_height: 6 courses stand, 7 fall), as the battered-back "
           "limit-equilibrium wedge predicts (six_block_limit_equilibrium). The experiment fell one course earlier.");
  res.extra()["blocks"] = table;
  res.extra()["pictures"] = pictures;
  res.extra()["parameters"] = {{"level", level}, {"soil_spacing_m", r.dx}, {"block_boundary_spacing_m", 0.5 * r.dx},
                               {"soil_particles", r.soil_particles}, {"boundary_particles", r.boundary_particles},
                               {"release_time_s", r.t_release}, {"failure_strain", wall::kFailureStrain},
                               {"failure_zone", {{"area_m2", r.failure_area}, {"x0_min_m", r.failure_x0_min},
                                                 {"x0_max_m", r.failure_x0_max}, {"y0_max_m", r.failure_y0_max}}},
                               {"scene", scene}, {"contact_model", contact.empty() ? "scene's (surface)" : contact}};
  return res.write();
}
