// Gathers the six-block input-uncertainty sample (README.md here) and makes the ASME V&V 20-2009
// comparison of the run-out of Block No. 1 with the experiment:
//   E = S - D,  u_val = sqrt(u_num^2 + u_input^2 + u_D^2)
// S the model's run-out at the finest level that ran, D = 68 cm, u_num from the three-grid GCI
// (Celik et al. 2008) over 0.5 / 0.25 / 0.125 cm when all ran and converge monotonically, else the
// two-grid GCI (Roache, p = 1 assumed) of the two finest levels that ran, with the time-step error
// in quadrature; u_input the sample's standard deviation, u_D the reading uncertainty of "~68 cm"
// (data/six_block/README.md).
#include "design.hpp"

#include "analysis/gci.hpp"
#include "io/results.hpp"

#include <gsl/gsl_multifit.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kD = 0.68;  // m, experiment (paper sect. 4)
// "~68 cm" read off a photograph whose only scale is the 2.5 cm grid drawn on the specimen: a
// half-width of half a grid cell, 1.25 cm, uniform -> standard uncertainty a / sqrt(3).
const double kUD = 0.0125 / std::sqrt(3.0);
constexpr double kOrder = 1.0;   // assumed order of the run-out in the spacing (two levels cannot give one)
constexpr double kRatio = 2.0;   // 0.5 cm / 0.25 cm
constexpr double kFs2 = 3.0;     // Roache's safety factor for a two-grid GCI

std::optional<nlohmann::json> load(const std::string& dir, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(dir) / (name + ".json");
  if (!std::filesystem::exists(p)) return std::nullopt;
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The metric's value in a case's results; NaN when the case or the metric is absent.
double metric(const std::optional<nlohmann::json>& j, const std::string& name) {
  return j ? metric_value(*j, name) : NAN;
}

}  // namespace

int main(int argc, char** argv) {
  // --contact particles gathers the study run with the paper's particle contact (cases named
  // *_particles); without it, the scene's surface contact.
  const std::string suffix =
      option_text(argc, argv, "--contact", {"particles", "surface"}, "surface") == "particles" ? "_particles" : "";
  CaseResults res(argc, argv, "validation",
                  "Propagate the stated input ranges of the six-block wall through the coarse model by a Latin "
                  "hypercube and compare the run-out with the experiment by ASME V&V 20: |E| against u_val.");
  // --points N: the sample's size, the N each point was run with (default wall::kSamples).
  const int points = wall::sample_points(res, argc, argv, "six_block_uncertainty");
  const std::string src = "ASME V&V 20-2009 (README)";
  // The design itself: a Latin hypercube has exactly one point in each of the n strata of every input.
  {
    const auto design = wall::latin_hypercube(points, wall::kSeed);
    int bad = 0;
    for (std::size_t k = 0; k < wall::kInputs; ++k) {
      std::vector<int> hits(static_cast<std::size_t>(points), 0);
      const wall::Range& r = wall::ranges()[k];
      for (const auto& pt : design) {
        const double u = (pt[k] - r.low) / (r.high - r.low);
        if (u < 0 || u >= 1) { ++bad; continue; }
        ++hits[static_cast<std::size_t>(u * points)];
      }
      for (int h : hits) bad += h != 1;
    }
    res.add({"Latin-hypercube strata not hit exactly once", static_cast<double>(bad), 0, 0, "-", "McKay et al. (1979)", Check::at_most});
  }
  std::vector<std::array<double, wall::kInputs>> x;
  std::vector<double> y;
  double sample_wall = 0;
  int missing = 0, failed = 0, other_design = 0;
  std::vector<int> creeping;
  bool shortened = false;  // some point's window was cut by --end: a rehearsal
  std::ofstream tab(res.file("samples.csv"));
  tab << "sample";
  for (const auto& r : wall::ranges()) tab << ',' << r.name;
  tab << ",runout_m,wall_s\n";
  for (int i = 0; i < points; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "six_block_sample%s_%02d", suffix.c_str(), i);
    const auto j = load(res.dir(), name);
    if (!j) { ++missing; continue; }
    const auto& s = j->at("sample");
    // A point of another design (another N or seed: a stale file in a shared results folder) is
    // not a point of this sample.
    if (s.at("of").get<int>() != points || s.at("seed").get<unsigned long>() != wall::kSeed) { ++other_design; continue; }
    if (s.contains("end_time_s") && s.at("end_time_s").get<double>() < wall::kEndTime) shortened = true;
    if (!s.at("completed").get<bool>()) { ++failed; continue; }
    // A wall still creeping at the end time (the surface contact's standing wall, README) enters
    // with its position then: a lower bound of a run-out that grows by ~0.25 mm/s, far below u_input.
    if (!s.at("at_rest").get<bool>()) creeping.push_back(i);
    std::array<double, wall::kInputs> xi{};
    tab << i;
    for (std::size_t k = 0; k < wall::kInputs; ++k) {
      xi[k] = s.at("inputs").at(wall::ranges()[k].name).get<double>();
      tab << ',' << xi[k];
    }
    x.push_back(xi);
    y.push_back(s.at("runout_m").get<double>());
    sample_wall += s.at("wall_s").get<double>();
    tab << ',' << y.back() << ',' << s.at("wall_s").get<double>() << '\n';
  }
  tab.close();
  res.series("samples", res.file("samples.csv"));
  const std::size_t n = y.size();
  res.add({"sample points gathered (completed without a guard stop)", static_cast<double>(n), static_cast<double>(points),
           static_cast<double>(points), "-", src, Check::at_least});
  if (missing) res.note(std::to_string(missing) + " sample result file(s) missing (not run)");
  if (other_design)
    res.note(std::to_string(other_design) + " sample result file(s) from another design (not " + std::to_string(points) +
             " points, seed " + std::to_string(wall::kSeed) + "): left out");
  if (shortened) res.note("some points ran a window shortened by --end (a rehearsal): their run-outs are not final");
  if (failed) res.note(std::to_string(failed) + " sample(s) stopped by a guard: left out");
  if (!creeping.empty()) {
    std::string list;
    for (int i : creeping) list += (list.empty() ? "" : ", ") + std::to_string(i);
    res.note(std::to_string(creeping.size()) + " sample(s) still moving at the end time (" + list +
             "): their run-out at that time is used, a lower bound");
  }
  res.add({"sample points still moving at the end time", static_cast<double>(creeping.size()), NAN, 0, "-", src, Check::info});
  res.add({"wall time of the sample (sum over points)", sample_wall, NAN, 0, "s", src, Check::info});

  double u_input = NAN;
  if (n >= 2) {
    u_input = gsl_stats_sd(y.data(), 1, n);
    res.add({"run-out mean over the sample", gsl_stats_mean(y.data(), 1, n), NAN, 0, "m", src, Check::info});
    res.add({"run-out standard deviation (u_input)", u_input, NAN, 0, "m", src, Check::info});
  }
  // Standardised regression coefficients: least squares of the standardised run-out on the
  // standardised inputs with an intercept (needs n > inputs + 1 for a residual).
  nlohmann::json sens = nlohmann::json::array();
  if (n > wall::kInputs + 1 && u_input > 0) {
    const std::size_t p = wall::kInputs + 1;
    const std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)> X(gsl_matrix_alloc(n, p), &gsl_matrix_free), C(gsl_matrix_alloc(p, p), &gsl_matrix_free);
    const std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> Y(gsl_vector_alloc(n), &gsl_vector_free), B(gsl_vector_alloc(p), &gsl_vector_free);
    const double ym = gsl_stats_mean(y.data(), 1, n);
    std::array<double, wall::kInputs> xm{}, xs{};
    for (std::size_t k = 0; k < wall::kInputs; ++k) {
      std::vector<double> col(n);
      for (std::size_t i = 0; i < n; ++i) col[i] = x[i][k];
      xm[k] = gsl_stats_mean(col.data(), 1, n);
      xs[k] = gsl_stats_sd(col.data(), 1, n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      gsl_matrix_set(X.get(), i, 0, 1.0);
      for (std::size_t k = 0; k < wall::kInputs; ++k) gsl_matrix_set(X.get(), i, k + 1, (x[i][k] - xm[k]) / xs[k]);
      gsl_vector_set(Y.get(), i, (y[i] - ym) / u_input);
    }
    double chisq = 0;
    const std::unique_ptr<gsl_multifit_linear_workspace, decltype(&gsl_multifit_linear_free)> w(gsl_multifit_linear_alloc(n, p), &gsl_multifit_linear_free);
    gsl_multifit_linear(X.get(), Y.get(), B.get(), C.get(), &chisq, w.get());
    const double r2 = 1.0 - chisq / static_cast<double>(n - 1);  // sum of squares of a standardised y = n - 1
    for (std::size_t k = 0; k < wall::kInputs; ++k) {
      const double src_k = gsl_vector_get(B.get(), k + 1);
      sens.push_back({{"input", wall::ranges()[k].name}, {"low", wall::ranges()[k].low}, {"high", wall::ranges()[k].high},
                      {"unit", wall::ranges()[k].unit}, {"src", src_k}});
      res.add({"standardised regression coefficient: " + wall::ranges()[k].name, src_k, NAN, 0, "-", src, Check::info});
    }
    res.add({"regression R^2 (SRC meaningful when near 1)", r2, NAN, 0, "-", src, Check::info});
  } else {
    res.note("too few sample points for the regression (" + std::to_string(n) + " <= " +
             std::to_string(wall::kInputs + 1) + "): no sensitivities");
  }
  res.extra()["sensitivity"] = sens;

  // V&V 20 comparison. u_num: the three-grid GCI (Celik et al. 2008) of the run-out at 0.5 / 0.25 /
  // 0.125 cm when all three ran and converge monotonically, S then the finest level; otherwise the
  // two-grid GCI of the two finest levels that ran, with an assumed order p = 1 and Fs = 3.
  const auto coarse = load(res.dir(), "six_block_collapse_coarse" + suffix);
  const auto fine = load(res.dir(), "six_block_collapse" + suffix);
  const auto finest = load(res.dir(), "six_block_collapse_finest" + suffix);
  const std::string runout = "run-out of Block No. 1 (farthest block front) vs experiment";
  const double phi_c = metric(coarse, runout), phi_f = metric(fine, runout), phi_ff = metric(finest, runout);
  double u_num = NAN, S = NAN;
  std::string s_level = "none", u_num_basis;
  if (std::isfinite(phi_ff) && std::isfinite(phi_f) && std::isfinite(phi_c)) {
    const auto g = analysis::grid_convergence_index(0.00125, 0.0025, 0.005, phi_ff, phi_f, phi_c);
    res.extra()["gci_runout"] = analysis::gci_json(g);
    res.add({"three-level run-out: apparent order p", g.p, NAN, 0, "-", "Celik et al. (2008)", Check::info});
    res.add({"three-level run-out: extrapolated phi_ext21", g.phi_ext21, NAN, 0, "m", "Celik et al. (2008)", Check::info});
    res.note("run-out at 0.5 / 0.25 / 0.125 cm: " + g.sentence);
    if (g.convergence == analysis::Convergence::monotone && std::isfinite(g.gci_fine21)) {
      S = phi_ff, s_level = "0.125 cm";
      u_num = g.gci_fine21 * std::abs(phi_ff) / g.safety_factor;
      u_num_basis = "three-grid GCI_fine21 / Fs (Celik et al. 2008), p = " + std::to_string(g.p).substr(0, 5);
      res.add({"three-level GCI_fine21 of the run-out", g.gci_fine21 * std::abs(phi_ff), NAN, 0, "m", "Celik et al. (2008)", Check::info});
    }
  }
  if (!std::isfinite(u_num)) {
    const bool three = std::isfinite(phi_ff) && std::isfinite(phi_f);
    const double a = three ? phi_f : phi_c, b = three ? phi_ff : phi_f;
    if (std::isfinite(b)) S = b, s_level = three ? "0.125 cm" : "0.25 cm";
    else if (std::isfinite(a)) S = a, s_level = "0.5 cm (the 0.25 cm result is missing)";
    if (std::isfinite(a) && std::isfinite(b)) {
      // Two-grid GCI (Roache): GCI_fine = Fs |phi_coarse - phi_fine| / (r^p - 1) with the assumed p;
      // the standard uncertainty u_num = GCI / Fs, the Richardson estimate of the fine level's error.
      const double gci = kFs2 * std::abs(a - b) / (std::pow(kRatio, kOrder) - 1.0);
      u_num = gci / kFs2;
      u_num_basis = "two-grid GCI, r = 2, p = 1 assumed, u_num = GCI / Fs";
      res.add({"two-grid GCI of the run-out (p = 1 assumed, Fs = 3)", gci, NAN, 0, "m", "Roache (1998)", Check::info});
    } else {
      res.note("u_num needs the run-out at two levels at least (six_block_collapse_coarse and six_block_collapse); "
               "missing, so u_val leaves it out and understates the validation uncertainty");
    }
  }
  // The time-stepping error of the run-out (verification/time_step_study: first order in the step,
  // measured at 0.5 cm with the scene's contact) joins u_num in quadrature. It is taken at 0.5 cm for
  // every level and both contact models: at a fixed cfl the step halves with the spacing, so a
  // first-order time error at a finer level is smaller and the coarse value bounds it from above.
  const auto steps = load(res.dir(), "time_step_study");
  const std::string tss = "six_block_collapse_coarse: ";
  const double u_time = metric(steps, tss + "spatial error (" + runout + ")") *
                        metric(steps, tss + "time error at the scene's cfl / spatial error");
  if (std::isfinite(u_time)) {
    const double u_space = u_num;
    u_num = std::isfinite(u_space) ? std::hypot(u_space, u_time) : u_time;
    u_num_basis += (u_num_basis.empty() ? "" : "; ") + std::string("with the time-step error at 0.5 cm in quadrature");
    res.add({"u_num, spatial part", u_space, NAN, 0, "m", src, Check::info});
    res.add({"u_num, time-step part (time_step_study, 0.5 cm)", u_time, NAN, 0, "m", "verification/time_step_study", Check::info});
  } else {
    res.note("the time-step study's results are missing (time_step_study, full tier): u_num is the spatial part only "
             "and leaves out its time-step part");
  }
  const double E = S - kD;
  const double u_val = std::sqrt((std::isfinite(u_num) ? u_num * u_num : 0.0) + (std::isfinite(u_input) ? u_input * u_input : 0.0) + kUD * kUD);
  res.add({"S: model run-out (" + s_level + ")", S, NAN, 0, "m", src, Check::info});
  res.add({"D: experiment run-out", kD, NAN, 0, "m", "paper sect. 4 (~68 cm)", Check::info});
  res.add({"E = S - D", E, NAN, 0, "m", src, Check::info});
  res.add({"u_num", u_num, NAN, 0, "m", src, Check::info});
  res.add({"u_input", u_input, NAN, 0, "m", src, Check::info});
  res.add({"u_D (reading of ~68 cm)", kUD, NAN, 0, "m", "data/six_block/README.md", Check::info});
  res.add({"u_val", u_val, NAN, 0, "m", src, Check::info});
  res.add({"|E| / u_val", std::abs(E) / u_val, NAN, 0, "-", src, Check::info});
  std::string meaning;
  if (!std::isfinite(E)) meaning = "no model result: no comparison";
  else if (std::abs(E) <= u_val)
    meaning = "|E| <= u_val: the comparison error lies within the validation uncertainty; the model error cannot be "
              "distinguished from zero at this level of uncertainty (delta_model in E +- u_val)";
  else if (std::abs(E) <= 2 * u_val)
    meaning = "u_val < |E| <= 2 u_val: a model error of the sign of E is indicated but not established at ~95 %";
  else
    meaning = "|E| > 2 u_val: the model error is established: delta_model ~ E (+- 2 u_val)";
  res.note("V&V 20: " + meaning);
  res.extra()["vv20"] = {{"S_m", S}, {"S_level", s_level}, {"D_m", kD}, {"E_m", E}, {"u_num_m", u_num}, {"u_input_m", u_input},
                         {"u_D_m", kUD}, {"u_val_m", u_val}, {"meaning", meaning},
                         {"u_num_basis", u_num_basis},
                         {"sample", {{"points", n}, {"seed", wall::kSeed}, {"design", "Latin hypercube, uniform ranges"}}},
                         {"contact_model", suffix.empty() ? "surface" : "particles"}};
  return res.write();
}
