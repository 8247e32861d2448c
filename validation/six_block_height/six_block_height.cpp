// Case: critical wall height (README.md here). The paper's scene with n = 4..8 courses (the soil
// filled to the top course): stands or collapses, from the blocks' motion, against the experiment
// (5 stood, 6 collapsed) and against the limit-equilibrium factor of safety FS(n) of each
// idealisation of the stepped back (solver/analysis/limit_equilibrium.hpp).
#include "wall_model.hpp"

#include "analysis/limit_equilibrium.hpp"
#include "io/results.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace sph;

int main(int argc, char** argv) {
  std::string level = "coarse";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--level") level = argv[i + 1];
  if (level != "coarse" && level != "fine") {
    std::fprintf(stderr, "six_block_height: --level must be coarse (0.5 cm) or fine (0.25 cm), got '%s'\n", level.c_str());
    return 2;
  }
  CaseResults res(argc, argv, "validation",
                  "The model wall of n courses (the paper's scene, soil to the top course) shall stand for n = 5 and "
                  "collapse for n = 6, as in the experiment (paper sect. 3): its critical number of courses shall be 6.");
  const std::string scene = std::string(SPH_DATA_DIR) + (level == "coarse" ? "/scenes/six_block_collapse_coarse.toml"
                                                                           : "/scenes/six_block_collapse.toml");
  const std::vector<int> courses = level == "coarse" ? std::vector<int>{4, 5, 6, 7, 8} : std::vector<int>{5, 6, 7};
  std::ofstream csv(res.file("height.csv"));
  csv << "courses,falls,largest_move_m,largest_turn_deg,runout_m,at_rest,wall_s,fs_battered_back,fs_vertical_back_phi,"
         "fs_stepped_face,fs_rankine_back\n";
  int critical = 0;
  nlohmann::json rows = nlohmann::json::array();
  for (const int n : courses) {
    wall::Options opt;
    opt.courses = n;
    const wall::Result r = wall::run(scene, wall::Inputs{}, opt);
    const double runout = r.final[static_cast<std::size_t>(r.farthest)].front;
    const bool falls = !r.stood();
    if (falls && critical == 0) critical = n;
    csv << n << ',' << falls << ',' << r.largest_move << ',' << r.largest_turn_deg << ',' << runout << ','
        << r.at_rest << ',' << r.wall_s;
    nlohmann::json row = {{"courses", n}, {"falls", falls}, {"at_rest", r.at_rest}, {"largest_move_m", r.largest_move},
                          {"largest_turn_deg", r.largest_turn_deg}, {"runout_m", runout}, {"completed", r.completed}};
    for (const auto id : analysis::kIdealisations) {
      const double fs = analysis::analyse_wall(wall::reference_wall(wall::Inputs{}, n), id).fs_sliding;
      csv << ',' << fs;
      row[std::string("fs_") + analysis::to_string(id)] = fs;
    }
    csv << std::endl;
    rows.push_back(row);
    std::printf("  %d courses: %s (largest move %.4f m, turn %.1f deg, run-out %.4f m, %.0f s)%s\n", n,
                r.verdict(), r.largest_move, r.largest_turn_deg, runout, r.wall_s,
                r.completed ? "" : (" guard: " + r.diagnosis).c_str());
    res.add({std::to_string(n) + " courses: falls (collapsed or still moving)", falls ? 1.0 : 0.0, NAN, 0, "-", "blocks' motion", Check::info});
  }
  csv.close();
  res.series("height", res.file("height.csv"));
  res.extra()["heights"] = rows;
  // An integer: tolerance 0. 0 when no height of the study collapsed (the critical n lies above).
  res.add({"critical number of courses (smallest that collapses, 0 if none up to the largest run)",
           static_cast<double>(critical), 6.0, 0.0, "-", "experiment, paper sect. 3", Check::absolute});
  for (const auto id : analysis::kIdealisations)  // NaN (null): none up to 60 courses
    res.add({std::string("limit-equilibrium critical courses, ") + analysis::to_string(id),
             analysis::critical_courses(wall::reference_wall(wall::Inputs{}), id), NAN, 0, "-",
             "solver/analysis/limit_equilibrium.hpp", Check::info});
  res.extra()["parameters"] = {{"level", level}, {"scene", scene}};
  return res.write();
}
