// Soil-only Drucker-Prager collapse: a stability demonstration without a reference.
// Runs the scene twice, with and without stabilisation.artificial_stress, each until the soil is at
// rest; after every step a probe checks every particle's yield function and, every few steps, the
// smallest soil pair distance.
#include "analysis/deposit.hpp"
#include "core/error.hpp"
#include "io/results.hpp"
#include "run/recorded_run.hpp"
#include "scene/scene.hpp"
#include "soil/drucker_prager_law.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kFaceX = 0.2;  // m, the initial free face (scene rectangle max x)

struct Outcome {
  RecordedRun run;
  std::size_t particles = 0, escaped = 0;
  double max_f_over_scale = -std::numeric_limits<double>::infinity();
  double min_pair_over_dx = std::numeric_limits<double>::infinity();
  double ke_end = 0, toe = 0, height = 0, slope_deg = NAN, max_plastic = 0;
};

std::shared_ptr<toml::table> scene_table(const std::string& path, double dx, bool artificial_stress) {
  auto t = std::make_shared<toml::table>(toml::parse_file(path));
  (*t)["soil"].as_array()->get(0)->as_table()->insert_or_assign("spacing", dx);
  if (!artificial_stress) {
    toml::array effects;
    for (auto& e : *(*t)["effects"].as_array())
      if (e.value<std::string>() != "stabilisation.artificial_stress") effects.push_back(*e.value<std::string>());
    t->insert_or_assign("effects", effects);
    t->erase("artificial_stress");
  }
  // At rest: after the collapse has started (t >= 0.2 s, two free-fall times of the 0.1 m block),
  // kinetic energy below 1e-4 of its peak.
  set_stop_at_rest(*t, 0.2);
  return t;
}

// Free surface as the highest particle (plus dx/2) in columns 2 dx wide; the slope angle is the
// least-squares line through the columns whose height lies between 10 % and 90 % of the largest
// (the flat crest and the thin toe layer excluded).
double slope_angle_deg(const SoilParticles& s, double dx, double toe, double& height) {
  const double w = 2 * dx;
  const auto nb = static_cast<std::size_t>(std::ceil(toe / w)) + 1;
  const std::vector<double> top = analysis::surface_tops(s, dx, w, nb);  // every particle lies within nb bins
  height = *std::max_element(top.begin(), top.end());
  std::vector<double> xs, ys;
  for (std::size_t b = 0; b < nb; ++b)
    if (top[b] > 0.1 * height && top[b] < 0.9 * height) {
      xs.push_back((static_cast<double>(b) + 0.5) * w);
      ys.push_back(top[b]);
    }
  if (xs.size() < 3) return NAN;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(xs.data(), 1, ys.data(), 1, xs.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return std::atan(-c1) * 180.0 / std::numbers::pi;
}

Outcome run(const std::string& path, double dx, bool artificial_stress, const std::string& vtk_dir) {
  const Scene scene = parse_scene(scene_table(path, dx, artificial_stress), path);
  Simulation sim(scene);
  const DruckerPrager dp(drucker_prager_params(scene.materials[0]));
  Outcome out;
  out.particles = sim.state().soil.size();
  auto pair_check = [&](const State& st) {
    out.min_pair_over_dx = std::min(out.min_pair_over_dx, st.closest_soil_pair().distance / dx);
  };
  RunOptions opt;
  opt.out_dir = vtk_dir;
  opt.progress = false;
  opt.probe = [&](const Simulation& s) {
    const State& st = s.state();
    for (const Stress& sig : st.soil.s) out.max_f_over_scale = std::max(out.max_f_over_scale, dp.yield(sig) / dp.stress_scale(sig));
    if (st.step % 10 == 0) pair_check(st);
  };
  out.run = run_recorded(sim, opt);
  const State& st = sim.state();
  pair_check(st);
  out.ke_end = sim.kinetic_energy();
  out.toe = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < st.soil.size(); ++a) {
    const Vec2& x = st.soil.x[a];
    if (!x.allFinite() || x.x() < 0 || x.y() < 0) ++out.escaped;  // behind a wall (guards stop NaN and the domain)
    out.toe = std::max(out.toe, x.x() + 0.5 * dx);
    out.max_plastic = std::max(out.max_plastic, st.soil.plastic_strain[a]);
  }
  out.slope_deg = slope_angle_deg(st.soil, dx, out.toe, out.height);
  std::printf("  artificial stress %s: %zu particles, %zu steps to t = %.3f s (%s), wall %.1f s, max f/scale %.2e, "
              "min pair %.3f dx, toe %.4f m, slope %.1f deg\n",
              artificial_stress ? "on " : "off", out.particles, out.run.steps, out.run.t_end,
              out.run.completed ? (out.run.at_rest ? "at rest" : "end time") : "aborted", out.run.wall, out.max_f_over_scale,
              out.min_pair_over_dx, out.toe, out.slope_deg);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "stability", case_requirement(SPH_CASE_DIR "/README.md"));
  const bool full = res.full();
  const std::string path = std::string(SPH_CASE_DIR) + "/collapse.toml";
  const double dx = full ? 0.0025 : 0.00625;  // quick: 16 particles over the height

  const Outcome on = run(path, dx, true, res.file("vtk_artificial_stress_on"));
  const Outcome off = run(path, dx, false, res.file("vtk_artificial_stress_off"));

  const std::string src = "demonstration, no reference (README)";
  for (const auto* o : {&on, &off}) {
    const std::string tag = o == &on ? ", AS on" : ", AS off";
    if (!o->run.completed) res.note("run" + tag + " aborted: " + o->run.diagnosis);
    res.add({"run completed (no NaN, no particle out of the domain)" + tag, o->run.completed ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
    res.add({"particles behind a wall at the end" + tag, static_cast<double>(o->escaped), 0.0, 0, "-", src, Check::at_most});
    // Round-off: the return leaves |f| at a few eps of the scale; DruckerPrager::kOnSurface = 1e-12
    // is the bound the model itself uses for "on the surface".
    res.add({"max f / stress scale over all particles and steps" + tag, o->max_f_over_scale, 0.0, 1e-12, "-",
             "Drucker-Prager return (Bui et al. 2008)", Check::at_most});
    res.add({"reached rest (KE < 1e-4 of peak) before end time" + tag, o->run.at_rest ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
    res.add({"min soil pair distance / dx over the run" + tag, o->min_pair_over_dx, NAN, 0, "-", src, Check::info});
    res.add({"final toe position" + tag, o->toe, NAN, 0, "m", src, Check::info});
    res.add({"run-out beyond the initial face" + tag, o->toe - kFaceX, NAN, 0, "m", src, Check::info});
    res.add({"final slope angle (surface fit)" + tag, o->slope_deg, NAN, 0, "deg", src, Check::info});
    res.add({"final height" + tag, o->height, NAN, 0, "m", src, Check::info});
    res.add({"max accumulated plastic strain" + tag, o->max_plastic, NAN, 0, "-", src, Check::info});
    res.add({"time to rest" + tag, o->run.t_end, NAN, 0, "s", src, Check::info});
    res.add({"steps" + tag, static_cast<double>(o->run.steps), NAN, 0, "-", src, Check::info});
    res.add({"wall time" + tag, o->run.wall, NAN, 0, "s", src, Check::info});
  }
  res.add({"particles", static_cast<double>(on.particles), NAN, 0, "-", src, Check::info});
  // With c = 0 the cone admits no tensile principal stress (alpha_phi < 1/(2 sqrt 3) for every
  // phi < 90 deg, see README), so after each return R = 0 exactly and the artificial-stress pairs are
  // skipped: the two runs must be identical to the last bit (one thread below kMinParallel particles).
  res.add({"|min pair distance AS on - AS off| / dx", std::abs(on.min_pair_over_dx - off.min_pair_over_dx), 0.0, 0.0,
           "-", "R = 0 in a cohesionless Drucker-Prager soil (derived)", Check::at_most});
  res.effects(on.run.effects, on.run.seconds);
  res.note("VTK frames (.pvd) for ParaView: vtk_artificial_stress_on/ and vtk_artificial_stress_off/ next to this file.");
  res.extra()["parameters"] = {{"dx_m", dx}, {"block_m", {0.2, 0.1}}, {"density", 2344.6}, {"E_Pa", 1.5e6},
                               {"nu", 0.3}, {"phi_deg", 19.8}, {"psi_deg", 0.0}, {"c_Pa", 0.0},
                               {"artificial_stress", {{"epsilon", 0.5}, {"n", 2.55}}}};
  return res.write();
}
