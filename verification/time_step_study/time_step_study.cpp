// Work-precision study of the time step (README.md here): each case's judged metric against
// time.cfl and wall time. Every point is the case program itself, run with --cfl X into this
// case's own folder (so the points are not cases of the report), its results read back.
//   m(cfl) = m0 + b cfl^p by least squares over the grid, p the order observed over 0.1, 0.2, 0.4
//                      (1 when those three are not monotone or p < 1: the larger, safer estimate);
//                      cfl is the step actually taken (steps at 0.1 / steps), where the case counts them
//   time error(cfl)  = |b| cfl^p
//   spatial error    = the case's own estimate at the default resolution (README.md here)
//   scatter          = the fit's residual, or |m(c) - m(1.001 c)| at the scene's cfl c if larger: a 0.1 % change of
//                      the step moves a smooth metric by 0.1 % of its time error; what moves beyond
//                      that is the run's sensitivity to round-off (a granular flow), which no step removes
// Requirement: at the cfl of the case's scene the time error stays within kFraction of the spatial
// error, or within twice the scatter where the scatter is larger (the time error is then not resolved).
// --reuse: read points already in the folder instead of running them (re-rendering by hand only:
// CTest's results folder persists, so a stale point would survive a code change).
#include "io/results.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

using namespace sph;

namespace {

// A tenth: a time error of a tenth of the spatial one adds 0.5 % to the total in quadrature and at
// most 10 % if the two add up with one sign; below the scatter of any reference of the suite.
constexpr double kFraction = 0.1;
const std::vector<double> kCfl{0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0};  // up to the documented stable limit

struct Subject {
  std::string name, program, args, metric, unit;
  double scene_cfl;  // the cfl the case's scene runs with (a point of kCfl)
  // Spatial error at the default resolution: the metric itself when it is an error against an exact
  // solution (NaN here), else the case's grid study (spatial_documented, with its source).
  double spatial_documented = NAN;
  std::string spatial_source;
};

bool g_reuse = false;

// Observed order in cfl from the values at cfl, 2 cfl, 4 cfl; 1 when they do not converge monotonically.
double observed_order(double m1, double m2, double m4) {
  const double d1 = m2 - m1, d2 = m4 - m2;
  if (!(d1 * d2 > 0)) return 1.0;
  return std::max(1.0, std::log(d2 / d1) / std::log(2.0));
}

std::optional<nlohmann::json> run_point(const Subject& s, double cfl, const std::string& dir) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "%.4g", cfl);
  const std::string name = s.name + "_cfl" + tag;
  const std::string log = dir + "/" + name + ".log";
  const std::string cmd = s.program + " " + s.args + " --case " + name + " --results " + dir +
                          " --tier quick --cfl " + tag + " > " + log + " 2>&1";
  const std::string json = dir + "/" + name + ".json";
  if (!(g_reuse && std::filesystem::exists(json))) {
    std::printf("  %s at cfl %s ...\n", s.name.c_str(), tag);
    std::fflush(stdout);
    std::filesystem::remove(json);
    if (std::system(cmd.c_str()) != 0) return std::nullopt;
  }
  std::ifstream in(json);
  if (!in) return std::nullopt;
  return nlohmann::json::parse(in);
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  for (int i = 1; i < argc; ++i) g_reuse = g_reuse || std::string(argv[i]) == "--reuse";
  const std::string dir = res.file("points");
  std::filesystem::create_directories(dir);
  const std::vector<Subject> subjects{
      {"elastic_column", VV_CASE_ELASTIC_COLUMN, "", "L2 rel. error sigma_yy, 40/H", "-", 0.2, NAN, ""},
      {"elastic_column_period", VV_CASE_ELASTIC_COLUMN, "", "period rel. error, 40/H", "-", 0.2, NAN, ""},
      {"bar_collapse", VV_CASE_BAR_COLLAPSE, "", "toe (1 % mass front) (2 mm)", "m", 0.2, 0.0123,
       "|toe(2 mm) - grid-converged toe|, 0.3988 and 0.4111 m (three-grid GCI, validation/bar_collapse/README.md)"},
      {"six_block_collapse_coarse", VV_CASE_SIX_BLOCK, "--level coarse",
       "run-out of Block No. 1 (farthest block front) vs experiment", "m", 0.2, 0.0042,
       "|S(0.5 cm) - S(0.25 cm)| of the surface-contact wall, 53.52 and 53.94 cm "
       "(validation/six_block_collapse/README.md)"}};
  nlohmann::json studies = nlohmann::json::array(), table = nlohmann::json::array();
  // The elastic column's two metrics come from one run per cfl.
  std::map<std::pair<std::string, double>, std::optional<nlohmann::json>> cache;
  for (const auto& s : subjects) {
    std::vector<double> m(kCfl.size(), NAN), w(kCfl.size(), NAN), steps(kCfl.size(), NAN);
    for (std::size_t k = 0; k < kCfl.size(); ++k) {
      const auto key = std::make_pair(s.program + s.args, kCfl[k]);
      if (!cache.count(key)) cache[key] = run_point(s, kCfl[k], dir);
      if (const auto& j = cache[key]) {
        m[k] = metric_value(*j, s.metric);
        w[k] = j->value("wall_time_s", NAN);
        steps[k] = metric_value(*j, "steps");
      }
    }
    auto k_of = [](double cfl) { return static_cast<std::size_t>(std::find(kCfl.begin(), kCfl.end(), cfl) - kCfl.begin()); };
    auto at = [&](double cfl) { return m[k_of(cfl)]; };
    // The step actually taken, as a cfl: above some cfl another limit (a contact's, the damping's)
    // may set the step, and the steps stop falling (the six-block wall above 0.35).
    std::vector<double> x_eff(kCfl.size());
    for (std::size_t k = 0; k < kCfl.size(); ++k)
      x_eff[k] = std::isfinite(steps[k]) && std::isfinite(steps[0]) ? kCfl[0] * steps[0] / steps[k] : kCfl[k];
    const double p = observed_order(at(0.1), at(0.2), at(0.4));
    // m = m0 + b x^p by least squares over the grid: m0 the metric at cfl -> 0, the residual its scatter.
    std::vector<double> xp, mk;
    for (std::size_t k = 0; k < kCfl.size(); ++k)
      if (std::isfinite(m[k])) {
        xp.push_back(std::pow(x_eff[k], p));
        mk.push_back(m[k]);
      }
    double m0 = NAN, slope = NAN, c00, c01, c11, sumsq = NAN;
    if (xp.size() >= 3) gsl_fit_linear(xp.data(), 1, mk.data(), 1, xp.size(), &m0, &slope, &c00, &c01, &c11, &sumsq);
    const double residual = std::sqrt(sumsq / (static_cast<double>(xp.size()) - 2));
    const double spatial = std::isnan(s.spatial_documented) ? std::abs(m0) : s.spatial_documented;
    const double perturbed_cfl = 1.001 * s.scene_cfl;
    const auto pkey = std::make_pair(s.program + s.args, perturbed_cfl);
    if (!cache.count(pkey)) cache[pkey] = run_point(s, perturbed_cfl, dir);
    const double perturbed = cache[pkey] ? metric_value(*cache[pkey], s.metric) : NAN;
    const double scatter = std::max(residual, std::abs(at(s.scene_cfl) - perturbed));
    const double bound = std::max(kFraction * spatial, 2 * scatter);

    const std::string csv_path = res.file(s.name + ".csv");
    std::ofstream csv(csv_path);
    csv << "cfl,effective_cfl,value,time_error,wall_time_s,steps\n";
    std::vector<double> x, err, wall, value, time_error(kCfl.size());
    double chosen = NAN;
    bool ok_so_far = true;
    for (std::size_t k = 0; k < kCfl.size(); ++k) {
      const double e = time_error[k] = std::abs(slope) * std::pow(x_eff[k], p);  // the fitted time error
      csv << kCfl[k] << ',' << x_eff[k] << ',' << m[k] << ',' << e << ',' << w[k] << ',' << steps[k] << '\n';
      ok_so_far = ok_so_far && std::isfinite(e) && e <= bound;
      if (ok_so_far) chosen = kCfl[k];
      if (std::isfinite(e) && e > 0) {
        x.push_back(kCfl[k]);
        err.push_back(e);
        wall.push_back(w[k]);
        value.push_back(m[k]);
      }
      table.push_back({{"case", s.name}, {"cfl", kCfl[k]}, {"effective_cfl", x_eff[k]}, {"value", m[k]}, {"time_error", e}, {"wall_time_s", w[k]},
                       {"steps", steps[k]}});
    }
    const double err_default = time_error[k_of(s.scene_cfl)];
    res.series(s.name, csv_path);
    res.add({s.name + ": spatial error (" + s.metric + ")", spatial, NAN, 0, s.unit,
             s.spatial_source.empty() ? "the metric itself (cfl -> 0): an error against the exact solution"
                                      : s.spatial_source,
             Check::info});
    res.add({s.name + ": observed order in cfl (0.1, 0.2, 0.4)", p, NAN, 0, "-", "1 when not monotone or below 1",
             Check::info});
    res.add({s.name + ": extrapolated to cfl -> 0 (m0)", m0, NAN, 0, s.unit, "least squares m0 + b cfl^p", Check::info});
    res.add({s.name + ": scatter (fit residual, or |m(scene cfl) - m(1.001 scene cfl)| if larger)", scatter, NAN, 0, s.unit,
             "measured", Check::info});
    res.add({s.name + ": the scene's cfl", s.scene_cfl, NAN, 0, "-", "the case's scene", Check::info});
    res.add({s.name + ": time error at the scene's cfl / spatial error", err_default / spatial, NAN, 0, "-",
             "|b| cfl^p / spatial error", Check::info});
    res.add({s.name + ": time error at the scene's cfl / max(0.1 spatial error, 2 scatter)", err_default / bound, NAN,
             1.0, "-", "requirement (README.md here)", Check::at_most});
    res.add({s.name + ": largest cfl within the bound (and every smaller one)", chosen, NAN, 0, "-",
             "measured on the grid 0.1-1.0", Check::info});
    studies.push_back({{"name", s.name + " time step"}, {"x_label", "cfl"}, {"error_label", "|m(cfl) - m0|"},
                       {"x", x}, {"error", err}, {"wall_time_s", wall}, {"value", value},
                       {"value_label", s.metric}});
  }
  res.extra()["studies"] = studies;
  res.extra()["time_step_table"] = table;
  return res.write();
}
