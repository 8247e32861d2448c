// Demonstration (README.md here; no experiment, so nothing here is a validation): the paper's
// six-block wall, coarse level, under base shaking (effect forces.base_motion), after the
// geostatic phase and the release as in the validation case.
//  1. Pseudo-static: the base accelerates toward the soil ever faster, a_g = -r tau (x), tau from
//     kSettle after the release, r = kRate; every particle and block feels +m |a_g| outward. The
//     coefficient at which the wall starts to slide (Block No. 1's front has moved kOnset beyond
//     where its creep before the ramp would have taken it) beside Mononobe-Okabe's critical coefficient from the limit-equilibrium module
//     (analysis/limit_equilibrium.hpp, critical_kh) under each idealisation of the stepped back.
//  2. A synthetic motion, "sine burst": 3 cycles at 4 Hz, 0.3 g peak toward the soil first, 1-cycle
//     ramp; the blocks' final positions and turns.
#include "wall_model.hpp"

#include "analysis/limit_equilibrium.hpp"
#include "io/results.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kGn = 9.80665;  // m/s^2, the "g" of the base_motion records
constexpr double kSettle = 1.0;  // s after the release: the standing wall creeps at < 0.5 mm/s by then (README)
constexpr double kRate = 0.05;   // g per s: the ramp reaches 0.1 g in 2 s, 1000 times the wall's own period
constexpr double kRampEnd = 4.0; // s of ramp (0.2 g)
constexpr double kOnset = 0.001; // m beyond the creep extrapolated from before the ramp
constexpr double kCreepWindow = 0.2;  // s before the ramp over which the creep rate is measured

// The series CSV of wall::run: t_after_release_s, kinetic, then front/y/angle per course.
std::vector<std::vector<double>> read_series(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "validation",
                  "Demonstration: the six-block wall under base shaking; the base acceleration at which it starts "
                  "to slide beside the Mononobe-Okabe limit-equilibrium estimate, and the final positions after a "
                  "synthetic motion. No experiment: nothing here is judged against one.");
  const std::string scene = std::string(SPH_DATA_DIR) + "/scenes/six_block_collapse_coarse.toml";
  const wall::Inputs inputs;

  // 1. The ramp: a record of two rows (g units), zero after its end.
  const std::string ramp_csv = res.file("ramp_record.csv");
  {
    std::ofstream r(ramp_csv);
    r << "time_s,ax,ay\n0,0,0\n" << kRampEnd << ',' << -kRate * kRampEnd << ",0\n";
  }
  // The release time, from the scene (wall::run reads it too).
  double t_release = 0;
  {
    wall::Options probe;
    probe.end_time = 1e-9;
    t_release = wall::run(scene, inputs, probe).t_release;
  }
  const double t0 = t_release + kSettle;
  wall::Options ramp;
  ramp.series_csv = res.file("ramp_series.csv");
  ramp.end_time = t0 + kRampEnd;
  ramp.stop_at_rest = false;
  ramp.base_motion = "motion = \"record\"\nfile = \"" + ramp_csv + "\"\nunits = \"g\"\nstart = " + std::to_string(t0) + "\n";
  const wall::Result rr = wall::run(scene, inputs, ramp);
  const auto series = read_series(ramp.series_csv);
  // The creep before the ramp: a straight line through the front over kCreepWindow; the onset is the
  // first sample kOnset beyond its extrapolation.
  double ta = NAN, fa = NAN, tb = NAN, fb = NAN, onset_kh = NAN;
  for (const auto& row : series) {
    const double t = row[0] + t_release;
    if (std::isnan(ta) && t >= t0 - kCreepWindow) ta = t, fa = row[2];
    if (std::isnan(tb) && t >= t0) tb = t, fb = row[2];
    if (std::isnan(tb)) continue;
    const double creep = fb + (fb - fa) / (tb - ta) * (t - tb);
    if (row[2] - creep > kOnset) {
      onset_kh = kRate * (t - t0);
      break;
    }
  }
  const double creep_rate = (fb - fa) / (tb - ta);
  std::printf("ramp: creep %.3g m/s, onset at kh = %.4f (run %s, %.0f s)\n", creep_rate, onset_kh,
              rr.completed ? "completed" : rr.diagnosis.c_str(), rr.wall_s);
  std::fflush(stdout);
  res.series("ramp_series", ramp.series_csv);
  res.add({"ramp run completed", rr.completed ? 1.0 : 0.0, 1, 1, "-", "guards", Check::at_least});
  res.add({"SPH: creep rate of Block No. 1 before the ramp", creep_rate, NAN, 0, "m/s", "measured", Check::info});
  res.add({"SPH: base acceleration at the onset of sliding (Block No. 1 1 mm beyond its creep)", onset_kh, NAN, 0, "g",
           "measured (demonstration)", Check::info});
  res.add({"SPH: Block No. 1 displacement at the end of the ramp (0.2 g)", rr.final.at(0).front - rr.initial.at(0).front,
           NAN, 0, "m", "measured", Check::info});
  analysis::SegmentalWall w = wall::reference_wall(inputs);
  for (analysis::Idealisation i : analysis::kIdealisations) {
    const double kc = analysis::critical_kh(w, i);
    std::printf("  Mononobe-Okabe critical kh (%s): %.4f\n", analysis::to_string(i), kc);
    std::fflush(stdout);
    res.add({std::string("Mononobe-Okabe critical kh, ") + analysis::to_string(i), kc, NAN, 0, "g",
             "analysis/limit_equilibrium.hpp (critical_kh)", Check::info});
  }

  // 2. The synthetic sine burst.
  wall::Options burst;
  burst.series_csv = res.file("burst_series.csv");
  burst.end_time = t0 + 0.75 + 1.0;  // 3 cycles at 4 Hz, then 1 s to come to rest
  burst.stop_at_rest = false;
  burst.base_motion = "motion = \"harmonic\"\namplitude = [" + std::to_string(-0.3 * kGn) +
                      ", 0.0]\nfrequency = 4.0\ncycles = 3\nramp_cycles = 1\nstart = " + std::to_string(t0) + "\n";
  const wall::Result br = wall::run(scene, inputs, burst);
  res.series("burst_series", burst.series_csv);
  res.add({"burst run completed", br.completed ? 1.0 : 0.0, 1, 1, "-", "guards", Check::at_least});
  nlohmann::json blocks = nlohmann::json::array();
  for (std::size_t k = 0; k < br.final.size(); ++k) {
    const auto& a = br.initial[k];
    const auto& b = br.final[k];
    blocks.push_back({{"course", k + 1}, {"front_m", b.front}, {"moved_m", b.front - a.front},
                      {"turn_deg", b.angle_deg - a.angle_deg}});
    std::printf("  burst: course %zu front %.4f m (moved %.4f m), turn %.2f deg\n", k + 1, b.front, b.front - a.front,
                b.angle_deg - a.angle_deg);
  }
  res.add({"sine burst: Block No. 1 front after", br.final.at(br.farthest).front, NAN, 0, "m", "measured", Check::info});
  res.add({"sine burst: largest block displacement", br.largest_move, NAN, 0, "m", "measured", Check::info});
  res.add({"sine burst: wall collapses (a block moves > 1.25 cm or turns > 15 deg)", br.collapsed ? 1.0 : 0.0, NAN, 0,
           "-", "wall_model.hpp", Check::info});
  res.extra()["burst_blocks"] = blocks;
  res.extra()["parameters"] = {{"ramp_rate_g_per_s", kRate}, {"settle_s", kSettle}, {"onset_m", kOnset},
                               {"burst", "3 cycles, 4 Hz, 0.3 g peak, 1-cycle ramp, toward the soil first"}};
  res.effects(rr.effects, rr.effect_seconds);
  return res.write();
}
