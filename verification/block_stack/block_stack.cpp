// Case: block stack at rest (README.md here). Six blocks of the six-block wall (3.2 x 2.5 cm,
// aluminium 69 GPa) stacked straight on a fixed base without soil: once settled, no block may move.
// Both contact models, on a base whose spacing equals the blocks' and on an incommensurate one.
#include "block_scene.hpp"

#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kW = 0.032, kH = 0.025, kS = 0.0025;

struct Rest {
  double drift = 0, rocking = 0, wall_s = 0;
  std::size_t steps = 0;
};

// Largest displacement of any block in [t0, t1] from its pose at t0: com plus the farthest
// corner's share of the rotation (half-diagonal x angle); rocking = largest rotation change.
Rest run(const std::string& model, double base_spacing, double t0, double t1) {
  vv::BlockScene sc;
  sc.model = model;
  sc.base_spacing = base_spacing;
  sc.base_min_x = -0.05;
  sc.base_max_x = 0.1;
  sc.end = t1;
  for (int k = 0; k < 6; ++k) sc.blocks.push_back({0.0, k * kH, kW, kH, kS, 0.0});
  Simulation sim(parse_scene(sc.toml(), "block_stack"));
  const auto& bodies = sim.state().rigid.bodies;
  const double half_diag = 0.5 * std::hypot(kW, kH);
  std::vector<Vec2> com;
  std::vector<double> ang;
  Rest r;
  RunOptions opt;
  opt.probe = [&](const Simulation& s) {
    if (s.state().t < t0) return;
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
  const auto sum = sim.run(opt);
  r.wall_s = sum["wall_time_s"];
  r.steps = sim.state().step;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const bool full = has_flag(argc, argv, "--full");
  // Full: the window 0.5-2 s on both base spacings; quick: 0.1-0.3 s on the incommensurate base
  // (the six-block scene's), with the same bound.
  const double t0 = full ? 0.5 : 0.1, t1 = full ? 2.0 : 0.3;
  CaseResults res(argc, argv, "verification",
                  "Six blocks of the six-block wall stacked straight on a fixed base without soil shall stay at rest: "
                  "after settling, no block shall move by more than 1e-6 m (com plus half-diagonal x rotation) at any "
                  "time of the window judged, on a base spacing equal to the blocks' and on an incommensurate one.");
  std::vector<std::pair<std::string, double>> bases = {{"s/1.618", kS / 1.618}};
  if (full) bases.insert(bases.begin(), {"s", kS});
  nlohmann::json rows = nlohmann::json::array();
  std::ofstream csv(res.file("block_stack.csv"));
  csv << "model,base_spacing_m,drift_m,rocking_rad,steps,wall_s\n";
  for (const std::string model : {"particles", "surface"}) {
    std::vector<std::string> cells = {model};
    bool ok = true;
    for (const auto& [label, sb] : bases) {
      const Rest r = run(model, sb, t0, t1);
      csv << model << ',' << sb << ',' << r.drift << ',' << r.rocking << ',' << r.steps << ',' << r.wall_s << '\n';
      std::printf("  %-9s base %s: drift %.3e m, rocking %.3e rad over %.1f-%.1f s (%zu steps, %.1f s)\n", model.c_str(),
                  label.c_str(), r.drift, r.rocking, t0, t1, r.steps, r.wall_s);
      // 1e-6 m: the requirement; the Hertz overlaps under the stack's weight are ~1e-7 m and
      // constant at rest, so any larger motion is rocking or chatter the contacts sustain.
      res.add({"max block displacement at rest, base " + label + " [" + model + "]", r.drift, 0.0, 1e-6, "m",
               "requirement (at rest nothing moves)", Check::at_most});
      res.add({"max rocking at rest, base " + label + " [" + model + "]", r.rocking, NAN, 0, "rad", "", Check::info});
      cells.push_back(format_number(r.drift, "%.2e m") + " / " + format_number(r.rocking, "%.1e rad"));
      ok = ok && r.drift <= 1e-6;
    }
    rows.push_back({{"cells", cells}, {"passed", ok}});
  }
  csv.close();
  res.series("block_stack", res.file("block_stack.csv"));
  std::vector<std::string> columns = {"model"};
  for (const auto& [label, sb] : bases) columns.push_back("base " + label + ": max displacement (< 1e-6 m) / rocking");
  char title[160];
  std::snprintf(title, sizeof title, "Six blocks stacked on the base, no soil (window %.1f-%.1f s)", t0, t1);
  res.extra()["review"] = nlohmann::json::array({{{"title", title}, {"columns", columns}, {"rows", rows}}});
  res.extra()["parameters"] = {{"block_m", {kW, kH}}, {"block_spacing_m", kS}, {"window_s", {t0, t1}}, {"contact_damping_ratio", 0.5}};
  return res.write();
}
