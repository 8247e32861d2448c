// Collapse of a column of aluminium rods (Bui, Fukagawa, Sako & Ohno 2008, sect. 4; README.md here):
// 0.2 m long, 0.1 m high against a wall, released on a horizontal base. Each level runs the scene to
// rest and compares the final deposit with the digitised experiment (data/bar_collapse/): toe,
// height at the wall, free surface, failure line. --tier full runs 4, 2 and 1 mm and the three-grid GCI.
#include "analysis/deposit.hpp"
#include "analysis/gci.hpp"
#include "analysis/order_fit.hpp"
#include "core/error.hpp"
#include "io/results.hpp"
#include "run/recorded_run.hpp"
#include "scene/scene.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kH0 = 0.1;  // m, initial column height (scene rectangle)
// Toe: the x beyond which 1 % of the mass lies. The deposit thins to one particle at its front and a
// few grains roll ahead of it; 1 % of the mass is ~12 particles at 4 mm, so the front is set by the
// deposit, not by the last grain, and the same definition applies to the experiment's profile.
constexpr double kToeFraction = 0.01;
// Free surface as a local thickness: the soil volume (m/rho) per unit length of base in a window of
// width kWindow centred on each digitised point, each particle's volume spread over its dx.
// kWindow = 20 mm is the spacing of the digitised points, so each point stands for its own stretch
// and the window is 5 particles wide at the coarsest level: no dependence on the lattice binning.
constexpr double kWindow = 0.02;
// Height at the wall: the same thickness over [0, 10 mm] (a plateau in the experiment).
constexpr double kWallWindow = 0.01;
// Failure line from the displacement field: a particle "moved" when |u| > 0.02 H0 = 2 mm, seven
// times the largest elastic settlement of the column under its weight (rho g H0 / E H0 = 0.3 mm)
// and a hundredth of the run-out. The unmoved width of each band of initial height (10 mm) gives
// one point of the line; the line is fitted through the bands between 10 % and 90 % of H0 (the
// crest and the base row excluded), and the same height range of the experiment's failure points.
constexpr double kMovedFraction = 0.02;
constexpr double kBand = 0.01;

// A polyline y(x): its first value from the wall (x = 0) to its first point (the digitised surface
// starts 0.12 mm from the wall), zero beyond its last point (the toe).
struct Profile {
  std::vector<double> x, y;
  double at(double q) const {
    if (q > x.back() || q < std::min(0.0, x.front())) return 0.0;
    if (q <= x.front()) return y.front();
    const auto i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin());
    if (i >= x.size()) return y.back();
    if (i == 0) return y.front();
    const double t = (q - x[i - 1]) / (x[i] - x[i - 1]);
    return y[i - 1] + t * (y[i] - y[i - 1]);
  }
  // Mean over [a, b], by the trapezoidal rule on a fine subdivision (the polyline is piecewise linear).
  double mean(double a, double b) const {
    const int n = 200;
    double s = 0;
    for (int k = 0; k <= n; ++k) s += (k == 0 || k == n ? 0.5 : 1.0) * at(a + (b - a) * k / n);
    return s / n;
  }
};

Profile read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": reference data not found");
  Profile p;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    std::istringstream ls(line);
    double x = 0, y = 0;
    char comma = 0;
    if (!(ls >> x >> comma >> y) || comma != ',')
      throw InputError(path + ":" + std::to_string(n) + ": expected 'x,y' in metres, got '" + line + "'");
    p.x.push_back(x);
    p.y.push_back(y);
  }
  if (p.x.size() < 2 || !std::is_sorted(p.x.begin(), p.x.end()))
    throw InputError(path + ": needs at least 2 points with increasing x");
  return p;
}

// Fit y = c0 + c1 x through the points with y in [0.1, 0.9] H0: angle from the horizontal (deg) and
// the x where the line meets the base.
struct Line { double angle_deg = NAN, base_x = NAN; std::size_t points = 0; };
Line fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (y[i] >= 0.1 * kH0 && y[i] <= 0.9 * kH0 && std::isfinite(x[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    }
  Line l;
  l.points = xs.size();
  if (xs.size() < 3) return l;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(xs.data(), 1, ys.data(), 1, xs.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  l.angle_deg = std::atan(-c1) * 180.0 / std::numbers::pi;
  l.base_x = -c0 / c1;
  return l;
}

// Length of [a0, a1] inside [b0, b1].
double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

struct Level {
  double dx = 0;
  std::size_t particles = 0;
  RecordedRun run;
  double toe = NAN, toe_last = NAN, wall_height = NAN, rms = NAN, max_plastic = 0;
  Line failure, failure_1mm, failure_5mm;
  std::vector<double> surface;  // thickness at each digitised point
};

std::shared_ptr<toml::table> scene_table(const std::string& path, double dx) {
  auto t = std::make_shared<toml::table>(toml::parse_file(path));
  (*t)["soil"].as_array()->get(0)->as_table()->insert_or_assign("spacing", dx);
  // At rest: after the collapse has started (t >= 0.2 s, two free-fall times of the column) the
  // kinetic energy has fallen below 1e-4 of its peak (the soil_collapse_demo criterion).
  set_stop_at_rest(*t, 0.2);
  return t;
}

Level run(const std::string& path, double dx, const Profile& exp_surface, const std::string& vtk_dir) {
  const Scene scene = parse_scene(scene_table(path, dx), path);
  Simulation sim(scene);
  Level L;
  L.dx = dx;
  L.particles = sim.state().soil.size();
  RunOptions opt;
  opt.out_dir = vtk_dir;
  opt.progress = false;
  L.run = run_recorded(sim, opt);
  const State& st = sim.state();
  const auto& soil = st.soil;
  const std::size_t n = soil.size();

  L.toe_last = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < n; ++a) {
    L.max_plastic = std::max(L.max_plastic, soil.plastic_strain[a]);
    L.toe_last = std::max(L.toe_last, soil.x[a].x() + 0.5 * dx);
  }
  L.toe = analysis::mass_front(soil, dx, kToeFraction);  // the toe
  // Thickness (volume per unit length of base) over [a, b] clipped to the soil side of the wall.
  auto thickness = [&](double a, double b) {
    a = std::max(a, 0.0);
    double v = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double x = soil.x[k].x();
      v += soil.m[k] / soil.rho[k] * overlap(x - 0.5 * dx, x + 0.5 * dx, a, b) / dx;
    }
    return v / (b - a);
  };
  L.wall_height = thickness(0.0, kWallWindow);
  double s2 = 0;
  for (std::size_t i = 0; i < exp_surface.x.size(); ++i) {
    const double xi = exp_surface.x[i];
    const double sim_h = thickness(xi - 0.5 * kWindow, xi + 0.5 * kWindow);
    const double exp_h = exp_surface.mean(std::max(0.0, xi - 0.5 * kWindow), xi + 0.5 * kWindow);
    L.surface.push_back(sim_h);
    s2 += (sim_h - exp_h) * (sim_h - exp_h);
  }
  L.rms = std::sqrt(s2 / static_cast<double>(exp_surface.x.size()));

  // Failure line: unmoved width per band of initial height.
  auto failure_line = [&](double moved) {
    const auto bands = static_cast<std::size_t>(std::lround(kH0 / kBand));
    std::vector<double> unmoved(bands, 0.0), yc(bands);
    for (std::size_t k = 0; k < n; ++k) {
      if ((soil.x[k] - soil.x0[k]).norm() > moved) continue;
      const double y0 = soil.x0[k].y();
      for (std::size_t b = 0; b < bands; ++b)
        unmoved[b] += dx * overlap(y0 - 0.5 * dx, y0 + 0.5 * dx, b * kBand, (b + 1) * kBand) / kBand;
    }
    for (std::size_t b = 0; b < bands; ++b) yc[b] = (static_cast<double>(b) + 0.5) * kBand;
    return fit_line(unmoved, yc);
  };
  L.failure = failure_line(kMovedFraction * kH0);
  // The definition's sensitivity to its threshold (reported): half and 2.5 times it.
  L.failure_1mm = failure_line(0.5 * kMovedFraction * kH0);
  L.failure_5mm = failure_line(2.5 * kMovedFraction * kH0);

  std::printf("  dx %.4f m: %zu particles, %zu steps to t = %.3f s (%s), wall %.1f s; toe %.4f m (last grain %.4f), "
              "wall height %.4f m, surface RMS %.4f m, failure %.1f deg meeting the base at %.4f m\n",
              dx, L.particles, L.run.steps, L.run.t_end, L.run.completed ? (L.run.at_rest ? "at rest" : "end time") : "aborted", L.run.wall,
              L.toe, L.toe_last, L.wall_height, L.rms, L.failure.angle_deg, L.failure.base_x);
  std::fflush(stdout);
  return L;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "validation", case_requirement(SPH_CASE_DIR "/README.md"));
  const bool full = res.full();
  const std::string path = std::string(SPH_CASE_DIR) + "/bar_collapse.toml";
  const std::string data = std::string(SPH_DATA_DIR) + "/bar_collapse/";
  const Profile surface = read_csv(data + "surface.csv");
  const Profile failure = read_csv(data + "failure.csv");

  // Reference values: the same definitions applied to the experiment's digitised profiles.
  double exp_toe = 0;
  {
    double total = 0;
    const int m = 20000;
    std::vector<double> cum(m + 1, 0.0), xs(m + 1);
    const double x0 = surface.x.front(), x1 = surface.x.back();
    for (int k = 0; k <= m; ++k) xs[k] = x0 + (x1 - x0) * k / m;
    for (int k = 1; k <= m; ++k) {
      total += 0.5 * (surface.at(xs[k]) + surface.at(xs[k - 1])) * (xs[k] - xs[k - 1]);
      cum[k] = total;
    }
    const double target = (1.0 - kToeFraction) * total;
    const auto i = static_cast<std::size_t>(std::lower_bound(cum.begin(), cum.end(), target) - cum.begin());
    exp_toe = xs[i - 1] + (target - cum[i - 1]) / (cum[i] - cum[i - 1]) * (xs[i] - xs[i - 1]);
  }
  const double exp_wall = surface.mean(0.0, kWallWindow);
  const Line exp_fail = fit_line(failure.x, failure.y);

  // Levels: 4 and 2 mm (25 and 50 particles over the height; ~6 s and ~50 s on one core) in the quick
  // tier, 4, 2 and 1 mm in the full tier. The finest level run is the judged one.
  const std::vector<double> dxs =
      full ? std::vector<double>{0.004, 0.002, 0.001} : std::vector<double>{0.004, 0.002};
  std::vector<Level> levels;
  for (double dx : dxs) {
    char tag[32];
    std::snprintf(tag, sizeof tag, "%gmm", dx * 1e3);
    levels.push_back(run(path, dx, surface, res.file(std::string("vtk_") + tag)));
  }
  const Level& J = levels.back();  // the finest level run is the judged one
  const std::string src = "experiment, Bui et al. (2008) sect. 4, digitised (data/bar_collapse/)";
  const std::string lv = [&] { char b[32]; std::snprintf(b, sizeof b, " (%g mm)", J.dx * 1e3); return std::string(b); }();
  if (!J.run.completed) res.note("run stopped by a guard: " + J.run.diagnosis);
  res.add({"run completed without a guard stop" + lv, J.run.completed ? 1.0 : 0.0, 1.0, 1.0, "-", "README", Check::at_least});
  res.add({"reached rest (KE < 1e-4 of peak)" + lv, J.run.at_rest ? 1.0 : 0.0, 1.0, 1.0, "-", "README", Check::at_least});
  // 5 %, 3 %, 5 % H0, 3 deg: the requirement (README "Tolerances": the scatter of the experiment's
  // digitised deposit and the rods' own size, 1-1.5 mm = 1-1.5 % of H0).
  res.add({"toe (1 % mass front)" + lv, J.toe, exp_toe, 0.05, "m", src, Check::relative});
  res.add({"height at the wall (thickness over 0-10 mm)" + lv, J.wall_height, exp_wall, 0.03, "m", src, Check::relative});
  res.add({"free-surface RMS vs experiment / H0" + lv, J.rms / kH0, 0.0, 0.05, "-", src, Check::at_most});
  res.add({"failure-line angle (displacement > 2 mm)" + lv, J.failure.angle_deg, exp_fail.angle_deg, 3.0, "deg", src,
           Check::absolute});
  res.add({"failure line meets the base at" + lv, J.failure.base_x, exp_fail.base_x, 0, "m", src, Check::info});
  for (const Level& L : levels) {
    char b[32];
    std::snprintf(b, sizeof b, "level %g mm: ", L.dx * 1e3);
    const std::string p = b;
    res.add({p + "toe (1 % mass front)", L.toe, exp_toe, 0, "m", src, Check::info});
    res.add({p + "farthest grain", L.toe_last, NAN, 0, "m", "", Check::info});
    res.add({p + "height at the wall", L.wall_height, exp_wall, 0, "m", src, Check::info});
    res.add({p + "free-surface RMS / H0", L.rms / kH0, NAN, 0, "-", src, Check::info});
    res.add({p + "failure-line angle", L.failure.angle_deg, exp_fail.angle_deg, 0, "deg", src, Check::info});
    res.add({p + "failure line at the base", L.failure.base_x, exp_fail.base_x, 0, "m", src, Check::info});
    res.add({p + "failure-line angle, threshold 1 mm", L.failure_1mm.angle_deg, exp_fail.angle_deg, 0, "deg", src, Check::info});
    res.add({p + "failure-line angle, threshold 5 mm", L.failure_5mm.angle_deg, exp_fail.angle_deg, 0, "deg", src, Check::info});
    res.add({p + "max accumulated plastic strain", L.max_plastic, NAN, 0, "-", "", Check::info});
    res.add({p + "particles", static_cast<double>(L.particles), NAN, 0, "-", "", Check::info});
    res.add({p + "time to rest", L.run.t_end, NAN, 0, "s", "", Check::info});
    res.add({p + "wall time", L.run.wall, NAN, 0, "s", "", Check::info});
  }

  // The final surfaces against the experiment.
  {
    std::ofstream o(res.file("surface.csv"));
    o << "x,experiment";
    for (const Level& L : levels) o << ",dx_" << L.dx * 1e3 << "mm";
    o << '\n';
    for (std::size_t i = 0; i < surface.x.size(); ++i) {
      o << surface.x[i] << ',' << surface.mean(std::max(0.0, surface.x[i] - 0.5 * kWindow), surface.x[i] + 0.5 * kWindow);
      for (const Level& L : levels) o << ',' << L.surface[i];
      o << '\n';
    }
  }
  res.series("surface", res.file("surface.csv"));
  nlohmann::json ycols = nlohmann::json::array({"experiment"});
  for (const Level& L : levels) ycols.push_back("dx_" + std::to_string(static_cast<int>(std::lround(L.dx * 1e3))) + "mm");
  res.extra()["plots"] = nlohmann::json::array(
      {{{"title", "Final free surface (thickness over 20 mm windows) against the experiment"}, {"series", "surface"},
        {"x", "x"}, {"y", ycols}, {"xlabel", "x [m]"}, {"ylabel", "height [m]"}, {"logx", false}, {"logy", false}}});

  // Resolution study: the three-grid GCI of each deposit measure (Celik et al. 2008).
  if (levels.size() == 3) {
    nlohmann::json gci = nlohmann::json::object(), studies = nlohmann::json::array();
    const std::vector<std::pair<std::string, std::vector<double>>> qs = {
        {"toe", {levels[0].toe, levels[1].toe, levels[2].toe}},
        {"wall height", {levels[0].wall_height, levels[1].wall_height, levels[2].wall_height}},
        {"surface RMS / H0", {levels[0].rms / kH0, levels[1].rms / kH0, levels[2].rms / kH0}},
        {"failure angle", {levels[0].failure.angle_deg, levels[1].failure.angle_deg, levels[2].failure.angle_deg}}};
    for (const auto& [name, phi] : qs) {
      try {
        const auto g = analysis::grid_convergence_index(levels[2].dx, levels[1].dx, levels[0].dx, phi[2], phi[1], phi[0]);
        gci[name] = analysis::gci_json(g);
        // Numbers only for a monotone sequence: an oscillatory or divergent one has no order (the
        // note says which, with the step-3 numbers as a rough band at best).
        const bool monotone = g.convergence == analysis::Convergence::monotone;
        res.add({"GCI " + name + ": apparent order p", monotone ? g.p : NAN, NAN, 0, "-", "Celik et al. (2008)", Check::info});
        res.add({"GCI " + name + ": GCI_fine21 (fraction)", monotone ? g.gci_fine21 : NAN, NAN, 0, "-",
                 "Celik et al. (2008)", Check::info});
        res.add({"GCI " + name + ": extrapolated value", monotone ? g.phi_ext21 : NAN, NAN, 0, "-", "Celik et al. (2008)",
                 Check::info});
        res.add({"GCI " + name + ": asymptotic ratio GCI32/(r^p GCI21)", monotone ? g.asymptotic_ratio : NAN, NAN, 0, "-",
                 "Celik et al. (2008)", Check::info});
        res.note("GCI " + name + ": " + g.sentence);
      } catch (const InputError& e) {
        res.note("GCI " + name + ": not computed: " + e.what());
      }
    }
    res.extra()["gci"] = gci;
    std::vector<double> dx, err, wall, val;
    for (const Level& L : levels) {
      dx.push_back(L.dx);
      err.push_back(std::abs(L.toe - exp_toe) / exp_toe);
      wall.push_back(L.run.wall);
      val.push_back(L.toe);
    }
    if (std::all_of(err.begin(), err.end(), [](double e) { return e > 0 && std::isfinite(e); })) {
      auto j = analysis::study_json({"bar collapse: toe", "dx [m]", dx, err, wall, "|toe - experiment| / experiment", 0.0},
                                    analysis::fit_order(dx, err));
      j["value"] = val;
      j["value_label"] = "toe [m]";
      j["reference_value"] = exp_toe;
      studies.push_back(j);
    }
    res.extra()["studies"] = studies;
  }
  res.effects(J.run.effects, J.run.seconds);
  res.extra()["parameters"] = {{"levels_dx_m", dxs}, {"column_m", {0.2, 0.1}}, {"density", 2650.0}, {"E_Pa", 0.84e6},
                               {"nu", 0.3}, {"phi_deg", 19.8}, {"psi_deg", 0.0}, {"c_Pa", 0.0},
                               {"toe_mass_fraction", kToeFraction}, {"surface_window_m", kWindow},
                               {"moved_threshold_m", kMovedFraction * kH0}};
  res.extra()["reference"] = {{"toe_m", exp_toe}, {"wall_height_m", exp_wall}, {"failure_angle_deg", exp_fail.angle_deg},
                              {"failure_base_x_m", exp_fail.base_x}};
  return res.write();
}
