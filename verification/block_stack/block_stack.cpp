// Case: blocks that come to rest (README.md here). Six blocks of the six-block wall (3.2 x 2.5 cm,
// aluminium) stacked on a fixed base without soil, straight and with every course set back toward
// -x up to near the static tipping limit; both contact models; the paper's 69 GPa and ten times
// softer. Judged: the bounce of one block has the damping ratio set; the slowest mode of a stack
// decays at least as fast as the contact dashpots imply; once settled, no block moves.
#include "block_scene.hpp"

#include "analysis/ringdown.hpp"
#include "contact/particle_contact.hpp"
#include "contact/surface_contact.hpp"
#include "core/error.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kW = 0.032, kH = 0.025, kS = 0.0025;
constexpr int kCourses = 6;
constexpr double kTipping = kW / kCourses;  // largest set-back a stack stands at (README)
constexpr double kZeta = 0.5;               // the scenes' contact damping ratio

// The highest frequency sqrt(K / M*) of any contact between bodies in the last step.
double contact_frequency(const Simulation& sim) {
  double w = 0;
  for (const auto& e : sim.effects()) {
    if (const auto* p = dynamic_cast<const ParticleContact*>(e.get())) w = std::max(w, p->contact_frequency());
    if (const auto* p = dynamic_cast<const SurfaceContact*>(e.get())) w = std::max(w, p->contact_frequency());
  }
  return w;
}

vv::BlockScene stack(const std::string& model, double young, double setback, double end) {
  vv::BlockScene sc;
  sc.model = model;
  sc.damping_ratio = kZeta;
  sc.block.young = sc.base.young = young;
  sc.base_spacing = kS / 1.618;  // incommensurate with the blocks', as in the six-block scenes
  sc.base_min_x = -0.06;
  sc.base_max_x = 0.1;
  sc.end = end;
  for (int k = 0; k < kCourses; ++k) sc.blocks.push_back({-k * setback, k * kH, kW, kH, kS, 0.0});
  return sc;
}

struct StackRun {
  analysis::Ringdown mode;  // the top block's horizontal velocity over the fit window
  double omega_c = 0;       // contact_frequency at the end, rad/s
  double drift = 0, rocking = 0, wall_s = 0;
  double turn = 0;          // largest rotation of any block from its start over the whole run, rad
  std::size_t steps = 0;
  std::string diagnosis;    // a guard's, when a block left the domain
};

// Fit window [fit_from, end]; rest window [rest_from, end]: the largest displacement of any block
// from its pose at rest_from (com plus half-diagonal x rotation change) and rotation change.
StackRun run_stack(const vv::BlockScene& sc, double fit_from, double rest_from) {
  Simulation sim(parse_scene(sc.toml(), "block_stack"));
  const auto& bodies = sim.state().rigid.bodies;
  const double half_diag = 0.5 * std::hypot(kW, kH);
  std::vector<double> t, v;
  std::vector<Vec2> com;
  std::vector<double> ang;
  StackRun r;
  RunOptions opt;
  opt.probe = [&](const Simulation& s) {
    const double now = s.state().t;
    for (const auto& b : bodies) r.turn = std::max(r.turn, std::abs(b.angle));
    if (now >= fit_from) {
      t.push_back(now);
      v.push_back(bodies.back().vel.x());
    }
    if (now < rest_from) return;
    if (com.empty())
      for (const auto& b : bodies) {
        com.push_back(b.com);
        ang.push_back(b.angle);
      }
    for (std::size_t k = 1; k < bodies.size(); ++k) {
      const double da = std::abs(bodies[k].angle - ang[k]);
      r.drift = std::max(r.drift, (bodies[k].com - com[k]).norm() + half_diag * da);
      r.rocking = std::max(r.rocking, da);
    }
  };
  try {
    r.wall_s = sim.run(opt)["wall_time_s"];
  } catch (const RunAborted& e) {
    r.diagnosis = e.what();
  }
  // Peaks below 1e-9 m/s are round-off of a mode that was never excited (a straight stack).
  r.mode = analysis::fit_ringdown(t, v, 1e-9);
  r.omega_c = contact_frequency(sim);
  r.steps = sim.state().step;
  return r;
}

// One block on the base, started at rest with its outline touching (springs unloaded): it sinks
// and bounces on its contact. Fitted once the amplitude is small (linear about the static overlap).
analysis::Ringdown bounce(const std::string& model, double zeta) {
  vv::BlockScene sc = stack(model, 69e9, 0, 0.004);
  sc.damping_ratio = zeta;
  sc.blocks.resize(1);
  Simulation sim(parse_scene(sc.toml(), "block_bounce"));
  std::vector<double> t, v;
  RunOptions opt;
  opt.progress = false;
  opt.probe = [&](const Simulation& s) {
    t.push_back(s.state().t);
    v.push_back(s.state().rigid.bodies.back().vel.y());
  };
  sim.run(opt);
  const double first = *std::max_element(v.begin(), v.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  return analysis::fit_ringdown(t, v, 1e-6 * std::abs(first), 0.2 * std::abs(first));
}

std::string mm(double x) { return format_number(1e3 * x, "%.2f mm"); }

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each run's line as it finishes
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  const bool full = res.full();
  // Quick: set-backs 0, 1/2 and 9/10 of the tipping limit over 0.6 s; full: five over 2 s.
  const std::vector<double> fractions = full ? std::vector<double>{0, 0.25, 0.5, 0.75, 0.9} : std::vector<double>{0, 0.5, 0.9};
  // The rest window is the last 0.2 s of the run. The run is long enough for the stack's slowest
  // mode, decaying at the rate the bound gives at half the tipping limit (~5 1/s at 69 GPa, ~3 1/s
  // at 6.9 GPa: the rate goes as sqrt(E)), to fall below 1e-7 m by the window (README).
  auto end_of = [&](double young) { return (young > 1e10 ? 0.6 : 1.5) * (full ? 2 : 1); };
  constexpr double fit_from = 0.05, window = 0.2;
  const std::vector<std::string> models = {"particles", "surface"};

  // 1. The bounce: the contact's own mode. zeta 0.05 leaves ~15 cycles to fit.
  constexpr double kBounceZeta = 0.05;
  nlohmann::json bounce_rows = nlohmann::json::array();
  // The surface model's flat face on the flat base has one clean bounce mode; the particle model's
  // rows land on bumps and rock, so its contact dashpot is checked directly by a unit test
  // (BodyContact.ContactIsDampedAsOneWithTheBodiesReducedMass), as is the surface model's.
  for (const std::string model : {"surface"}) {
    const analysis::Ringdown b = bounce(model, kBounceZeta);
    std::printf("  bounce [%s]: %.0f Hz, damping ratio %.4f over %zu half periods\n", model.c_str(), b.frequency_hz,
                b.damping_ratio, b.peaks);
    // 5 %: the fit starts at 0.2 of the first amplitude, where the Hertz spring's stiffness still
    // varies by ~10 % over a cycle; the dashpot is sized at the current overlap, so the ratio
    // itself holds at every overlap, and the residual is the bounce's coupling to rocking.
    const Metric& m = res.add({"bounce damping ratio [" + model + "]", b.damping_ratio, kBounceZeta, 0.05, "",
                               "the damping ratio set (contact/body_dashpots.hpp)", Check::relative});
    bounce_rows.push_back({{"cells", {model, format_number(b.frequency_hz, "%.0f Hz"), format_number(b.damping_ratio, "%.4f"),
                                      format_number(kBounceZeta, "%.2f")}},
                           {"passed", m.passed()}});
  }

  // 2. The stacks.
  std::ofstream csv(res.file("block_stack.csv"));
  csv << "model,young_pa,setback_m,frequency_hz,decay_rate_per_s,damping_ratio,contact_frequency_rad_s,"
         "decay_bound_per_s,drift_m,rocking_rad,steps,wall_s\n";
  nlohmann::json rows = nlohmann::json::array();
  for (const double young : {69e9, 6.9e9})
    for (const auto& model : models)
      for (const double fr : fractions) {
        const double setback = fr * kTipping;
        const double end = end_of(young);
        const StackRun r = run_stack(stack(model, young, setback, end), fit_from, end - window);
        const bool excited = r.mode.peaks >= 3;
        const double w1 = 2 * std::numbers::pi * r.mode.frequency_hz;
        // Stiffness-proportional dashpots (c = 2 zeta k / omega_c per contact): the slowest mode
        // decays at sigma >= zeta omega_1^2 / omega_c,max (README, Rayleigh quotient).
        const double bound = kZeta * w1 * w1 / r.omega_c;
        char tag[96];
        std::snprintf(tag, sizeof tag, "set-back %.2f, E %.3g GPa [%s]", fr, young / 1e9, model.c_str());
        csv << model << ',' << young << ',' << setback << ',' << r.mode.frequency_hz << ',' << r.mode.decay_rate << ','
            << r.mode.damping_ratio << ',' << r.omega_c << ',' << bound << ',' << r.drift << ',' << r.rocking << ','
            << r.steps << ',' << r.wall_s << '\n';
        std::printf("  %s: %s mode %.1f Hz, decay %.3g 1/s (bound %.3g), zeta %.4f; drift %.2e m, rocking %.1e rad "
                    "(%zu steps, %.1f s)\n",
                    tag, excited ? "" : "no", r.mode.frequency_hz, r.mode.decay_rate, bound, r.mode.damping_ratio,
                    r.drift, r.rocking, r.steps, r.wall_s);
        // 0.1 rad: a hundred times the largest tilt a standing stack settles to (~1e-3 rad at 0.9 of
        // the limit); a block that falls turns by ~1 rad.
        const bool stands = r.diagnosis.empty() && r.turn < 0.1;
        // Every set-back judged is below the static tipping limit: the stack must stand.
        bool ok = res.add({std::string("stands, ") + tag, stands ? 1.0 : 0.0, 1.0, 0, "-", "statics (README)", Check::absolute})
                      .passed();
        if (!stands) std::printf("    fell: a block turned %.2f rad%s%s\n", r.turn, r.diagnosis.empty() ? "" : "; ", r.diagnosis.c_str());
        if (excited && stands) {
          // 0.9: the bound is exact for the linearised stuck stack; the fitted rate carries the
          // spread of a nonlinear decay (Hertz stiffening, a heel that lifts), ~10 % over the window.
          ok = res.add({std::string("slowest-mode decay rate / bound, ") + tag, r.mode.decay_rate / bound, NAN, 0.9, "",
                        "zeta omega_1^2 / omega_c (README)", Check::at_least})
                   .passed();
          res.add({std::string("slowest-mode damping ratio, ") + tag, r.mode.damping_ratio, NAN, 0, "", "", Check::info});
        }
        // 1e-6 m: ten times the contacts' Hertz overlaps under the stack (~1e-7 m), 4e-4 of a
        // boundary spacing: a block exceeds it only by rocking, chattering or creeping.
        if (stands)
          ok = res.add({std::string("max block displacement at rest, ") + tag, r.drift, 0.0, 1e-6, "m",
                        "requirement (at rest nothing moves)", Check::at_most})
                   .passed() && ok;
        rows.push_back({{"cells",
                         {model, format_number(young / 1e9, "%.3g GPa"), mm(setback),
                          excited ? format_number(r.mode.frequency_hz, "%.1f Hz") : "-",
                          excited ? format_number(r.mode.decay_rate, "%.3g") + " / " + format_number(bound, "%.3g") : "-",
                          excited ? format_number(r.mode.damping_ratio, "%.4f") : "-",
                          stands ? format_number(r.drift, "%.2e m") : "fell"}},
                        {"passed", ok}});
      }
  csv.close();
  res.series("block_stack", res.file("block_stack.csv"));
  char title[200];
  std::snprintf(title, sizeof title,
                "Six blocks on the base, no soil: slowest mode (fit from %.2f s) and rest (the last %.1f s: to %.1f s at "
                "69 GPa, %.1f s at 6.9 GPa)", fit_from, window, end_of(69e9), end_of(6.9e9));
  res.extra()["review"] = nlohmann::json::array(
      {{{"title", "One block's bounce on its contact (damping ratio set 0.05)"},
        {"columns", {"model", "frequency", "damping ratio", "set"}},
        {"rows", bounce_rows}},
       {{"title", title},
        {"columns", {"model", "E", "set-back", "slowest mode", "decay rate / bound (1/s)", "damping ratio", "max displacement at rest (< 1e-6 m)"}},
        {"rows", rows}}});
  res.extra()["parameters"] = {{"block_m", {kW, kH}}, {"block_spacing_m", kS}, {"tipping_setback_m", kTipping},
                               {"fit_from_s", fit_from}, {"rest_window_s", window}, {"end_s", {end_of(69e9), end_of(6.9e9)}},
                               {"contact_damping_ratio", kZeta}};
  return res.write();
}
