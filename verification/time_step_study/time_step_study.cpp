// Work-precision study of the time step (README.md here): each case's judged metric against
// time.cfl and wall time. Every point is the case program itself, run with --cfl X into this
// case's own folder (so the points are not cases of the report), its results read back.
//   time error(cfl)  = |m(cfl) - m(cfl_min)|   (cfl_min = 0.1: its own time error is (0.1/cfl)^p
//                                               of the others', p >= 1, so at most half at 0.2)
//   spatial error    = the case's own estimate at the default resolution (README.md here)
// Requirement: at the default time.cfl the time error stays within kFraction of the spatial error.
#include "io/results.hpp"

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
constexpr double kDefaultCfl = 0.2;  // scene/scene.cpp, time.cfl
const std::vector<double> kCfl{0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0};  // up to the documented stable limit

struct Subject {
  std::string name, program, args, metric, unit;
  // Spatial error at the default resolution: from the reference point's own metrics (spatial_from,
  // a metric name: |m - that metric| / (2^p - 1) with p = 1, or "" for the metric itself as an error
  // against an exact solution), or a documented number (spatial_documented, with its source).
  std::string spatial_from;
  double spatial_documented = NAN;
  std::string spatial_source;
};

std::optional<nlohmann::json> run_point(const Subject& s, double cfl, const std::string& dir) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "%.2f", cfl);
  const std::string name = s.name + "_cfl" + tag;
  const std::string log = dir + "/" + name + ".log";
  const std::string cmd = s.program + " " + s.args + " --case " + name + " --results " + dir +
                          " --tier quick --cfl " + tag + " > " + log + " 2>&1";
  std::printf("  %s at cfl %s ...\n", s.name.c_str(), tag);
  std::fflush(stdout);
  if (std::system(cmd.c_str()) != 0) return std::nullopt;
  std::ifstream in(dir + "/" + name + ".json");
  if (!in) return std::nullopt;
  return nlohmann::json::parse(in);
}

double metric(const nlohmann::json& j, const std::string& name) {
  for (const auto& m : j.at("metrics"))
    if (m.at("name") == name && m.at("value").is_number()) return m.at("value").get<double>();
  return NAN;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification",
                  "The solver's default time step (time.cfl) shall keep the time-discretisation error of each "
                  "studied case's judged metric within a tenth of its spatial error.");
  const std::string dir = res.file("points");
  std::filesystem::create_directories(dir);
  const std::vector<Subject> subjects{
      {"elastic_column", VV_CASE_ELASTIC_COLUMN, "", "L2 rel. error sigma_yy, 40/H", "-", "", NAN, ""},
      {"elastic_column_period", VV_CASE_ELASTIC_COLUMN, "", "period rel. error, 40/H", "-", "", NAN, ""},
      {"bar_collapse", VV_CASE_BAR_COLLAPSE, "", "toe (1 % mass front) (2 mm)", "m", "level 4 mm: toe (1 % mass front)",
       NAN, ""},
      {"six_block_collapse_coarse", VV_CASE_SIX_BLOCK, "--level coarse",
       "run-out of Block No. 1 (farthest block front) vs experiment", "m", "", 0.0042,
       "|S(0.5 cm) - S(0.25 cm)| of the surface-contact wall, 53.52 and 53.94 cm "
       "(validation/six_block_collapse/README.md)"}};
  nlohmann::json studies = nlohmann::json::array(), table = nlohmann::json::array();
  // The elastic column's two metrics come from one run per cfl.
  std::map<std::pair<std::string, double>, std::optional<nlohmann::json>> cache;
  for (const auto& s : subjects) {
    std::vector<double> x, err, wall, value;
    double ref = NAN, spatial = NAN;
    const std::string csv_path = res.file(s.name + ".csv");
    std::ofstream csv(csv_path);
    csv << "cfl,value,time_error,wall_time_s,steps,completed\n";
    double chosen = NAN, err_default = NAN;
    bool ok_so_far = true;
    for (double cfl : kCfl) {
      const auto key = std::make_pair(s.program + s.args, cfl);
      if (!cache.count(key)) cache[key] = run_point(s, cfl, dir);
      const auto& j = cache[key];
      const double m = j ? metric(*j, s.metric) : NAN;
      const double w = j ? j->value("wall_time_s", NAN) : NAN;
      if (cfl == kCfl.front()) {
        ref = m;
        spatial = !std::isnan(s.spatial_documented) ? s.spatial_documented
                  : s.spatial_from.empty()          ? std::abs(m)
                                                    : (j ? std::abs(m - metric(*j, s.spatial_from)) : NAN);
      }
      const double e = std::abs(m - ref);
      csv << cfl << ',' << m << ',' << e << ',' << w << ',' << (j ? metric(*j, "steps") : NAN) << ','
          << (std::isfinite(m) ? 1 : 0) << '\n';
      if (cfl == kDefaultCfl) err_default = e;
      ok_so_far = ok_so_far && std::isfinite(e) && e <= kFraction * spatial;
      if (ok_so_far) chosen = cfl;
      if (cfl > kCfl.front() && std::isfinite(e) && e > 0) {
        x.push_back(cfl);
        err.push_back(e);
        wall.push_back(w);
        value.push_back(m);
      }
      table.push_back({{"case", s.name}, {"cfl", cfl}, {"value", m}, {"time_error", e}, {"wall_time_s", w},
                       {"spatial_error", spatial}});
    }
    res.series(s.name, csv_path);
    res.add({s.name + ": spatial error (" + s.metric + ")", spatial, NAN, 0, s.unit,
             s.spatial_source.empty() ? (s.spatial_from.empty() ? "the metric itself: an error against the exact solution"
                                                                 : "|m - " + s.spatial_from + "| at cfl 0.1")
                                      : s.spatial_source,
             Check::info});
    res.add({s.name + ": time error at the default cfl / spatial error", err_default / spatial, NAN, kFraction, "-",
             "|m(0.2) - m(0.1)| / spatial error", Check::at_most});
    res.add({s.name + ": largest cfl with time error <= 0.1 spatial error (at every smaller cfl)", chosen, NAN, 0, "-",
             "measured on the grid 0.1-1.0", Check::info});
    studies.push_back({{"name", s.name + " time step"}, {"x_label", "cfl"}, {"error_label", "|m(cfl) - m(0.1)|"},
                       {"x", x}, {"error", err}, {"wall_time_s", wall}, {"value", value},
                       {"value_label", s.metric}});
  }
  res.extra()["studies"] = studies;
  res.extra()["time_step_table"] = table;
  return res.write();
}
