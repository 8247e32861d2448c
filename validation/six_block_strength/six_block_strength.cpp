// Case: the model's own factor of safety of the six-block wall (README.md here). Every friction
// of the scene divided by F (tan phi of the soil, and so its friction on the fixed walls, and the
// three block coefficients): the smallest F at which the model wall no longer stands
// (wall_model.hpp, Result::stood), by bisection to 0.02, beside the strength-reduction factor of
// the limit-equilibrium reference for the same reduction (solver/analysis/limit_equilibrium.hpp),
// for each idealisation of the stepped back.
#include "wall_model.hpp"

#include "analysis/limit_equilibrium.hpp"
#include "io/results.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

using namespace sph;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

wall::Inputs reduced(double F) {
  wall::Inputs in;  // the paper's values
  in.mu_block_block /= F;
  in.mu_block_base /= F;
  in.mu_block_soil /= F;
  in.friction_angle_deg = std::atan(std::tan(in.friction_angle_deg * kDeg) / F) / kDeg;
  return in;
}

// The limit-equilibrium F: the reduction at which FS_sliding (the wall's minimum over its
// interfaces) falls to 1, by GSL Brent root finding on [1, 5].
double reference_factor(analysis::Idealisation id) {
  struct P {
    analysis::Idealisation id;
  } p{id};
  gsl_function f;
  f.params = &p;
  f.function = [](double F, void* q) {
    const analysis::SegmentalWall w = wall::reference_wall(reduced(F));
    return analysis::analyse_wall(w, static_cast<P*>(q)->id).fs_sliding - 1.0;
  };
  if (f.function(1.0, &p) <= 0) return 1.0;  // fails already without reduction
  if (f.function(5.0, &p) > 0) return NAN;   // stands beyond any reduction searched
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &f, 1.0, 5.0);
  double root = NAN;
  for (int k = 0; k < 100; ++k) {
    gsl_root_fsolver_iterate(s);
    root = gsl_root_fsolver_root(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-10) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  return root;
}

}  // namespace

int main(int argc, char** argv) {
  std::string level = "coarse";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--level") level = argv[i + 1];
  CaseResults res(argc, argv, "validation",
                  "The model's factor of safety of the six-block wall (every friction divided by F until the wall "
                  "no longer stands, i.e. is not at rest within 6 s of the release or collapses; bisection to 0.02) "
                  "shall equal the limit-equilibrium reference's strength-reduction factor within the spread of its "
                  "idealisations of the stepped back; the experiment (6 courses collapse) means F <= 1.");
  gsl_set_error_handler_off();
  const std::string scene = std::string(SPH_DATA_DIR) + "/scenes/six_block_collapse_coarse.toml";
  std::ofstream csv(res.file("bisection.csv"));
  csv << "F,falls,largest_move_m,largest_turn_deg,runout_m,at_rest,t_after_release_s,wall_s\n";
  std::vector<std::pair<double, double>> runouts;  // (F, Block No. 1's front), for the plot
  int runs_at_rest = 0;  // a verdict counts only on a wall that stopped before the cap
  auto falls_at = [&](double F) {
    wall::Options opt;
    opt.end_time = wall::kStudyEndTime;
    const wall::Result r = wall::run(scene, reduced(F), opt);
    const bool falls = !r.stood();  // else the verdict would depend on where the run is stopped
    const double runout = r.final[static_cast<std::size_t>(r.farthest)].front;
    runouts.emplace_back(F, runout);
    runs_at_rest += r.at_rest ? 1 : 0;
    csv << F << ',' << falls << ',' << r.largest_move << ',' << r.largest_turn_deg << ',' << runout << ',' << r.at_rest
        << ',' << r.t_end - r.t_release << ',' << r.wall_s << std::endl;
    std::printf("  F = %.4f: %s (largest move %.4f m, turn %.1f deg, run-out %.4f m, %s at %.2f s after the release, %.0f s)%s\n",
                F, r.verdict(), r.largest_move, r.largest_turn_deg, runout,
                r.at_rest ? "at rest" : "NOT at rest", r.t_end - r.t_release, r.wall_s,
                r.completed ? "" : (" guard: " + r.diagnosis).c_str());
    return falls;
  };
  // Bracket: F = 1 (the scene), then up in steps of 0.25 until the wall falls.
  double lo = 1.0, hi = NAN;
  if (falls_at(lo)) {
    hi = lo;
    lo = NAN;
  } else {
    for (double F = 1.25; F <= 3.001; F += 0.25) {
      if (falls_at(F)) {
        hi = F;
        break;
      }
      lo = F;
    }
  }
  if (std::isfinite(lo) && std::isfinite(hi))
    while (hi - lo > 0.02) {  // 0.02: the resolution asked of F; each halving costs one run
      const double mid = 0.5 * (lo + hi);
      (falls_at(mid) ? hi : lo) = mid;
    }
  csv.close();
  res.series("bisection", res.file("bisection.csv"));
  // Run-out against F, in the order of F, with the experiment's 68 cm: the curve is continuous,
  // the onset (the bracket below) lies where it leaves the standing wall's 53-54 cm.
  std::sort(runouts.begin(), runouts.end());
  {
    std::ofstream o(res.file("runout_vs_F.csv"));
    o << "F,model_runout_m,experiment_m\n";
    for (const auto& [F, x] : runouts) o << F << ',' << x << ',' << 0.68 << '\n';
  }
  res.series("runout_vs_F", res.file("runout_vs_F.csv"));
  res.extra()["plots"] = nlohmann::json::array(
      {{{"title", "Run-out of Block No. 1 against the strength factor F (every friction divided by F), with the experiment's 68 cm"},
        {"series", "runout_vs_F"}, {"x", "F"}, {"y", {"model_runout_m", "experiment_m"}}, {"xlabel", "F [-]"},
        {"ylabel", "Block No. 1 front [m]"}, {"logx", false}, {"logy", false}}});
  // Every verdict on a wall at rest: a wall still moving at the cap is judged by where it was
  // stopped, not by whether it stands.
  res.add({"bisection runs that reached rest before the cap (fraction)", double(runs_at_rest) / double(runouts.size()), 1.0,
           1.0, "-", "kinetic energy below 1e-4 of its peak (wall_model.cpp)", Check::at_least});
  const double F_model = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : NAN;
  res.add({"model factor of safety F (bisection midpoint)", F_model, NAN, 0, "-", "this case", Check::info});
  res.add({"F bracket: stands at", lo, NAN, 0, "-", "", Check::info});
  res.add({"F bracket: collapses at", hi, NAN, 0, "-", "", Check::info});
  // The experiment: 6 courses collapsed with the measured inputs, i.e. F <= 1.
  res.add({"model F vs experiment (collapse at F <= 1)", F_model, 1.0, 1.0, "-", "experiment, paper sect. 3",
           Check::at_most});
  double le_min = INFINITY, le_max = -INFINITY;
  for (const auto id : analysis::kIdealisations) {
    const double F = reference_factor(id);
    std::printf("  limit equilibrium, %s: F = %.4f\n", analysis::to_string(id), F);
    res.add({std::string("limit-equilibrium F, ") + analysis::to_string(id), F, NAN, 0, "-",
             "solver/analysis/limit_equilibrium.hpp, FS_sliding = 1", Check::info});
    if (std::isfinite(F)) le_min = std::min(le_min, F), le_max = std::max(le_max, F);
  }
  // Within the idealisations' spread: the reference is no sharper than the choice of the back.
  res.add({"model F within the limit-equilibrium range: below its largest", F_model, le_max, le_max, "-",
           "limit-equilibrium idealisations", Check::at_most});
  res.add({"model F within the limit-equilibrium range: above its smallest", F_model, le_min, le_min, "-",
           "limit-equilibrium idealisations", Check::at_least});
  res.extra()["parameters"] = {{"level", level}, {"scene", scene}, {"bisection_resolution", 0.02}};
  return res.write();
}
