// Study: static and kinetic friction in the six-block wall (README.md here). The paper's scene with
// n = 5, 6, 7 courses and the three block friction coefficients given a kinetic coefficient
// mu_k = r mu_s, r in {1.0, 0.9, 0.8, 0.7}: stand or collapse, and Block No. 1's run-out, against
// the experiment's two observations (5 courses stood, 6 collapsed; Block No. 1 at 68 cm).
#include "wall_model.hpp"

#include "contact/friction.hpp"
#include "io/results.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace sph;

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each run's line as it finishes
  const std::string level = option_text(argc, argv, "--level", {"coarse", "fine"}, "coarse");
  CaseResults res(argc, argv, "validation",
                  "Study (beyond the paper): with a kinetic block friction coefficient mu_k = r mu_s, r = 1.0, 0.9, 0.8, "
                  "0.7, report for 5, 6 and 7 courses whether the wall stands or collapses and Block No. 1's run-out, "
                  "and whether any r reproduces both of the experiment's observations (5 courses stand, 6 collapse; "
                  "Block No. 1 at 68 cm within 5 %).");
  const std::string scene = std::string(SPH_DATA_DIR) + (level == "coarse" ? "/scenes/six_block_collapse_coarse.toml"
                                                                           : "/scenes/six_block_collapse.toml");
  // --stick-speed W: Karnopp's window (m/s) for every run; the scenes' default when not given.
  const std::vector<double> window = res.option_values(argc, argv, "--stick-speed", Range::positive());
  const double stick_speed = window.empty() ? kDefaultStickSpeed : window.back();
  constexpr double kRunout = 0.68;  // m, the experiment's Block No. 1 (paper sect. 4)
  const std::vector<double> ratios = {1.0, 0.9, 0.8, 0.7};
  const std::vector<int> courses = {5, 6, 7};
  std::ofstream csv(res.file("friction_study.csv"));
  csv << "kinetic_ratio,courses,collapsed,runout_m,largest_move_m,largest_turn_deg,at_rest,t_end_s,wall_s\n";
  nlohmann::json rows = nlohmann::json::array();
  int reproducing = 0;
  for (const double r : ratios) {
    wall::Inputs in;
    in.kinetic_ratio = r;
    in.stick_speed = stick_speed;
    std::vector<std::string> cells = {format_number(r, "%.1f")};
    bool stands5 = false, falls6 = false;
    double runout6 = NAN;
    for (const int n : courses) {
      wall::Options opt;
      opt.courses = n;
      const wall::Result w = wall::run(scene, in, opt);
      const double runout = w.final[static_cast<std::size_t>(w.farthest)].front;
      csv << r << ',' << n << ',' << w.collapsed << ',' << runout << ',' << w.largest_move << ',' << w.largest_turn_deg
          << ',' << w.at_rest << ',' << w.t_end << ',' << w.wall_s << std::endl;
      std::printf("  r %.1f, %d courses: %s, Block No. 1 at %.4f m (move %.4f m, turn %.1f deg, %s at t = %.2f s, %.0f s)%s\n",
                  r, n, w.collapsed ? "collapses" : "stands", runout, w.largest_move, w.largest_turn_deg,
                  w.at_rest ? "at rest" : "not at rest", w.t_end, w.wall_s,
                  w.completed ? "" : (" guard: " + w.diagnosis).c_str());
      const std::string tag = "r " + format_number(r, "%.1f") + ", " + std::to_string(n) + " courses";
      res.add({tag + ": collapsed", w.collapsed ? 1.0 : 0.0, NAN, 0, "-", "blocks' motion (wall_model.hpp)", Check::info});
      res.add({tag + ": run-out of Block No. 1", runout, kRunout, 0, "m", "experiment, paper sect. 4", Check::info});
      res.add({tag + ": at rest before the cap", w.at_rest ? 1.0 : 0.0, NAN, 0, "-", "KE < 1e-4 of its peak", Check::info});
      if (n == 5) stands5 = !w.collapsed;
      if (n == 6) {
        falls6 = w.collapsed;
        runout6 = runout;
      }
      cells.push_back(std::string(w.collapsed ? "collapses" : "stands") + ", " + format_number(100 * runout, "%.1f cm") +
                      (w.at_rest ? "" : " (not at rest)"));
    }
    // Both observations: the experiment's threshold and its run-out (5 %: the scatter the paper's own
    // SPH result sits in, 66 cm against 68).
    const bool both = stands5 && falls6 && std::abs(runout6 - kRunout) <= 0.05 * kRunout;
    reproducing += both;
    rows.push_back({{"cells", cells}, {"passed", both}});
  }
  csv.close();
  res.series("friction_study", res.file("friction_study.csv"));
  res.add({"kinetic ratios reproducing both observations", static_cast<double>(reproducing), NAN, 0, "-",
           "experiment, paper sect. 3-4", Check::info});
  res.extra()["review"] = nlohmann::json::array(
      {{{"title", "Static and kinetic block friction (" + level + " level, stick speed " +
                  format_number(stick_speed, "%g m/s") + "): stand or collapse, Block No. 1 (68 cm in the "
                  "experiment; green: 5 stand, 6 collapse to 68 cm within 5 %)"},
        {"columns", {"mu_k / mu_s", "5 courses", "6 courses", "7 courses"}},
        {"rows", rows}}});
  res.extra()["parameters"] = {{"level", level}, {"scene", scene}, {"kinetic_ratios", ratios}, {"stick_speed_m_s", stick_speed}};
  return res.write();
}
