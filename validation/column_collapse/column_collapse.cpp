// The granular column-collapse family (README.md here): the bar-collapse material and settings
// (validation/bar_collapse/bar_collapse.toml) with columns of aspect ratio a = h0/d0 in
// {0.5, 1, 2, 4, 8} against the left wall on the fixed base, each run to rest at every level. What
// is judged is what a hard case must show: no guard stop, rest, no particle thrown above the column
// (ejection), and, for a = 0.5, the top of the column left at h0 (the bar-collapse experiment). The
// deposit's height and run-outs are reported with the quasi-2D scaling laws as information, and the
// three-grid GCI over 4, 2 and 1 mm in the full tier.
#include "analysis/deposit.hpp"
#include "analysis/gci.hpp"
#include "core/error.hpp"
#include "io/results.hpp"
#include "run/recorded_run.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kWallWindow = 0.01;   // m: height at the wall = the highest particle top within it
constexpr double kFrontFraction = 0.01;  // the 1 %-mass front (bar_collapse's toe definition)
constexpr double kG = 9.81;

struct Column { double a, d0; };
// d0 = 0.1 m, except a = 0.5: the bar collapse itself (0.2 x 0.1 m).
const std::vector<Column> kColumns = {{0.5, 0.2}, {1, 0.1}, {2, 0.1}, {4, 0.1}, {8, 0.1}};

struct Run {
  double a = 0, d0 = 0, h0 = 0, dx = 0;
  std::size_t particles = 0;
  RecordedRun run;
  double height = NAN, front_contiguous = NAN, front_mass = NAN, farthest = NAN, max_height = 0;
  std::vector<double> profile_x, profile_h;  // final surface: highest particle top per 2 dx bin
};

std::string tag(const Run& r) {
  char b[48];
  std::snprintf(b, sizeof b, "a = %g, %g mm", r.a, r.dx * 1e3);
  return b;
}

Run run(const std::string& path, const Column& c, double dx) {
  Run r;
  r.a = c.a;
  r.d0 = c.d0;
  r.h0 = c.a * c.d0;
  r.dx = dx;
  auto t = std::make_shared<toml::table>(toml::parse_file(path));
  auto* soil = (*t)["soil"].as_array()->get(0)->as_table();
  soil->insert_or_assign("spacing", dx);
  soil->insert_or_assign("rectangle", toml::table{{"min", toml::array{0.0, 0.0}}, {"max", toml::array{c.d0, r.h0}}});
  // Room for the run-out (3.5 a d0 beyond the column bounds every run here by a third) and twice
  // the column's height above it, so that a thrown particle is measured, not stopped by the domain.
  (*t)["domain"].as_table()->insert_or_assign("max", toml::array{c.d0 * (1.0 + 3.5 * c.a) + 0.5, 2.0 * r.h0 + 0.05});
  (*t)["time"].as_table()->insert_or_assign("end", 6.0);  // a cap; every run is stopped at rest
  (*t)["output"].as_table()->insert_or_assign("vtk", false);
  // At rest: after two free-fall times of the column (0.2 s at least, the bar collapse's), the
  // kinetic energy below 1e-4 of its peak (1 % of the peak's velocities).
  set_stop_at_rest(*t, std::max(0.2, 2.0 * std::sqrt(2.0 * r.h0 / kG)));
  const Scene scene = parse_scene(t, path);
  Simulation sim(scene);
  r.particles = sim.state().soil.size();
  RunOptions opt;
  opt.progress = false;
  opt.probe = [&](const Simulation& s) {
    for (const Vec2& x : s.state().soil.x) r.max_height = std::max(r.max_height, x.y() + 0.5 * dx);
  };
  r.run = run_recorded(sim, opt);
  const State& st = sim.state();
  const auto& p = st.soil;
  const std::size_t n = p.size();
  // Height at the wall: the top of the highest particle whose cell reaches into [0, 10 mm].
  r.height = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (p.x[k].x() - 0.5 * dx < kWallWindow) r.height = std::max(r.height, p.x[k].y() + 0.5 * dx);
  // Front of the contiguous deposit: from the wall outwards, particles whose x lie less than one
  // kernel support (2h) apart are in touch; the first wider gap ends the deposit.
  std::vector<double> xs(p.x.size());
  for (std::size_t k = 0; k < n; ++k) xs[k] = p.x[k].x();
  std::sort(xs.begin(), xs.end());
  const double gap = st.kernel->support();
  r.front_contiguous = xs.front();
  for (std::size_t k = 1; k < n && xs[k] - xs[k - 1] < gap; ++k) r.front_contiguous = xs[k];
  r.front_contiguous += 0.5 * dx;
  r.farthest = xs.back() + 0.5 * dx;
  r.front_mass = analysis::mass_front(p, dx, kFrontFraction);
  // Final surface for the picture: the highest particle top in bins of 2 dx.
  const double bin = 2.0 * dx;
  const auto bins = static_cast<std::size_t>(std::ceil(r.farthest / bin));
  r.profile_h = analysis::surface_tops(p, dx, bin, bins);
  for (std::size_t i = 0; i < bins; ++i) r.profile_x.push_back((static_cast<double>(i) + 0.5) * bin);
  return r;
}

// Quasi-2D run-out laws (Lube et al. 2005; Lajeunesse et al. 2005): (d - d0)/d0 = 1.2 a for small
// a, 1.9 a^(2/3) for large a (the smaller of the two: they meet near a = 4). Grains of 22-35 deg
// friction, not the rods: a scale, not a target.
double scaling_runout(double a, double d0) { return d0 * (1.0 + std::min(1.2 * a, 1.9 * std::pow(a, 2.0 / 3.0))); }

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "stability", case_requirement(SPH_CASE_DIR "/README.md"));
  const bool full = res.full();
  const std::string path = std::string(SPH_SOURCE_DIR) + "/validation/bar_collapse/bar_collapse.toml";
  // --aspect A (repeatable): only those columns of the family, e.g. one a's three levels by hand.
  std::vector<Column> columns;
  const std::vector<double> only = res.option_values(argc, argv, "--aspect", {0.5, 8.0});
  for (const Column& c : kColumns)
    if (only.empty() || std::find(only.begin(), only.end(), c.a) != only.end()) columns.push_back(c);
  if (columns.size() < std::set<double>(only.begin(), only.end()).size()) {
    std::fprintf(stderr, "column_collapse: --aspect must be one of the family's 0.5, 1, 2, 4, 8\n");
    return 2;
  }
  // Quick: every a at 4 mm, a <= 2 at 2 mm too (the cost: README). Full: 4, 2 and 1 mm for every a.
  std::vector<Run> runs;
  for (const Column& c : columns)
    for (double dx : {0.004, 0.002, 0.001}) {
      if (!full && (dx < 0.002 || (dx < 0.004 && c.a > 2))) continue;
      runs.push_back(run(path, c, dx));
      const Run& r = runs.back();
      std::printf("%s: %s at t = %.3f s, %zu steps, %.1f s wall\n", tag(r).c_str(),
                  r.run.completed ? (r.run.at_rest ? "at rest" : "not at rest") : "STOPPED", r.run.t_end, r.run.steps, r.run.wall);
      std::fflush(stdout);
    }
  const std::string src = "README (requirement)";
  const std::string lube = "Lube et al. (2005), Lajeunesse et al. (2005): quasi-2D scaling, other grains (info)";
  for (const Run& r : runs) {
    const std::string p = tag(r) + ": ";
    if (!r.run.completed) res.note(p + "run stopped by a guard: " + r.run.diagnosis);
    res.add({p + "run completed without a guard stop", r.run.completed ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
    res.add({p + "reached rest (KE < 1e-4 of peak)", r.run.at_rest ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
    // Ejection: a particle's top above h0 + dx. The column's own top is at h0; a collapse only
    // lowers it, so one spacing above it is a particle thrown up by a numerical force.
    res.add({p + "largest particle height during the run / (h0 + dx)", r.max_height / (r.h0 + r.dx), NAN, 1.0, "-", src,
             Check::at_most});
    if (r.a <= 0.5)  // the top stays: 2 %, a particle's size (4 mm) is 4 % of h0, half of one is the resolution
      res.add({p + "height at the wall", r.height, r.h0, 0.02, "m", "Bui et al. (2008) sect. 4: the top stays", Check::relative});
    else
      res.add({p + "height at the wall", r.height, NAN, 0, "m", "", Check::info});
    res.add({p + "height at the wall / h0", r.height / r.h0, NAN, 0, "-", "", Check::info});
    res.add({p + "run-out, contiguous deposit front", r.front_contiguous, scaling_runout(r.a, r.d0), 0, "m", lube, Check::info});
    res.add({p + "run-out, 1 %-mass front", r.front_mass, scaling_runout(r.a, r.d0), 0, "m", lube, Check::info});
    res.add({p + "farthest particle", r.farthest, NAN, 0, "m", "", Check::info});
    res.add({p + "normalised run-out (d - d0)/d0 (contiguous)", (r.front_contiguous - r.d0) / r.d0,
             (scaling_runout(r.a, r.d0) - r.d0) / r.d0, 0, "-", lube, Check::info});
    res.add({p + "steps", static_cast<double>(r.run.steps), NAN, 0, "-", "", Check::info});
    res.add({p + "time to rest", r.run.t_end, NAN, 0, "s", "", Check::info});
    res.add({p + "wall time", r.run.wall, NAN, 0, "s", "", Check::info});
  }
  // Per a, over 4, 2, 1 mm: the three-grid GCI of the height and both run-outs (Celik et al. 2008).
  for (const Column& c : kColumns) {
    std::vector<const Run*> lv;
    for (const Run& r : runs)
      if (r.a == c.a && r.run.completed) lv.push_back(&r);
    if (lv.size() != 3) continue;  // coarse to fine
    const std::vector<std::pair<std::string, double Run::*>> qs = {
        {"height at the wall", &Run::height}, {"run-out (contiguous)", &Run::front_contiguous}, {"run-out (1 % mass)", &Run::front_mass}};
    for (const auto& [name, q] : qs) {
      char b[64];
      std::snprintf(b, sizeof b, "a = %g: GCI %s", c.a, name.c_str());
      try {
        const auto g = analysis::grid_convergence_index(lv[2]->dx, lv[1]->dx, lv[0]->dx, lv[2]->*q, lv[1]->*q, lv[0]->*q);
        const bool monotone = g.convergence == analysis::Convergence::monotone;
        res.add({std::string(b) + ": apparent order p", monotone ? g.p : NAN, NAN, 0, "-", "Celik et al. (2008)", Check::info});
        res.add({std::string(b) + ": GCI_fine21 (fraction)", monotone ? g.gci_fine21 : NAN, NAN, 0, "-", "Celik et al. (2008)", Check::info});
        res.add({std::string(b) + ": asymptotic ratio", monotone ? g.asymptotic_ratio : NAN, NAN, 0, "-", "Celik et al. (2008)", Check::info});
        res.note(std::string(b) + ": " + g.sentence);
      } catch (const InputError& e) {
        res.note(std::string(b) + ": not computed: " + e.what());
      }
    }
  }
  // The final deposits side by side: the finest level of each a, height against x.
  {
    std::map<double, const Run*> finest;
    for (const Run& r : runs)
      if (!finest.count(r.a) || r.dx < finest[r.a]->dx) finest[r.a] = &r;
    std::size_t rows = 0;
    for (const auto& [a, r] : finest) rows = std::max(rows, r->profile_x.size());
    const double bin = 2.0 * std::max_element(finest.begin(), finest.end(), [](auto& x, auto& y) { return x.second->dx < y.second->dx; })->second->dx;
    std::ofstream o(res.file("deposits.csv"));
    o << "x";
    nlohmann::json ycols = nlohmann::json::array();
    for (const auto& [a, r] : finest) {
      char b[32];
      std::snprintf(b, sizeof b, "a_%g", a);
      o << ',' << b;
      ycols.push_back(b);
    }
    o << '\n';
    for (std::size_t i = 0; i < rows; ++i) {
      const double x = (static_cast<double>(i) + 0.5) * bin;
      o << x;
      for (const auto& [a, r] : finest) {
        const double rb = 2.0 * r->dx;
        const auto j = static_cast<std::size_t>(x / rb);
        o << ',' << (j < r->profile_h.size() ? r->profile_h[j] : 0.0);
      }
      o << '\n';
    }
    res.series("deposits", res.file("deposits.csv"));
    res.extra()["plots"] = nlohmann::json::array(
        {{{"title", "Final deposits of the column-collapse family (finest level of each aspect ratio)"}, {"series", "deposits"},
          {"x", "x"}, {"y", ycols}, {"xlabel", "x [m]"}, {"ylabel", "surface height [m]"}, {"logx", false}, {"logy", false}}});
  }
  res.extra()["hazard"] = "granular flow on a fixed base blows up, ejects particles or never comes to rest under refinement";
  res.extra()["bound"] = "every run: no guard stop, rest (KE < 1e-4 of peak), no particle top above h0 + dx; a = 0.5: top at h0 within 2 %";
  const Run& last = runs.back();
  res.effects(last.run.effects, last.run.seconds);
  res.extra()["parameters"] = {{"aspect_ratios", {0.5, 1, 2, 4, 8}}, {"d0_m", "0.2 for a = 0.5, else 0.1"},
                               {"levels_dx_m", full ? std::vector<double>{0.004, 0.002, 0.001} : std::vector<double>{0.004, 0.002}},
                               {"scene", "validation/bar_collapse/bar_collapse.toml"}, {"front_mass_fraction", kFrontFraction}};
  return res.write();
}
