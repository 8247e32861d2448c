// The oscillating elastic plate of Gray, Monaghan & Swift (2001, CMAME 190, sect. 5.2): a plate
// L x H clamped at its root, set swinging in its first bending mode, with and without the
// artificial stress; its period against Euler-Bernoulli theory, its amplitude decay and its minimum
// pair distance (README.md here: requirement, reference, tolerances).
#include "../common/run_status.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <Eigen/Dense>

#include <algorithm>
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

// Gray et al. (2001): L = 0.2 m, H = 0.02 m, rho 1000 kg/m^3, E 2 MPa, nu 0.3975; the root,
// SL = 0.06 m (three thicknesses, beyond two kernel supports at H/5), is held.
constexpr double kL = 0.2, kH = 0.02, kSL = 0.06, kRho = 1000.0, kE = 2e6, kNu = 0.3975;
constexpr double kKL = 1.875;  // first root of cos(kL) cosh(kL) = -1 (clamped-free)
// V_f: tip speed over c0. 0.01 (judged) gives a tip amplitude of ~0.13 L, where linear theory holds,
// and a peak bending strain of ~3 % at the root: the plate's faces swing into tension. 0.05 (the
// SPHinXsys setting, reported) swings the tip by ~0.5 L, ~15 % strain: the plain run clumps there.
constexpr double kVfSmall = 0.01, kVfLarge = 0.05;
constexpr int kPeriods = 5;

// Euler-Bernoulli plate (plane strain), first mode: omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)).
double theory_period() {
  const double k = kKL / kL;
  const double omega = std::sqrt(kE * kH * kH * std::pow(k, 4) / (12.0 * kRho * (1.0 - kNu * kNu)));
  return 2.0 * std::numbers::pi / omega;
}

// The first mode shape f(x) = M (cos kx - cosh kx) - N (sin kx - sinh kx), scaled so f(L) = 1.
double mode_shape(double x) {
  const double s = kKL, M = std::sin(s) + std::sinh(s), N = std::cos(s) + std::cosh(s);
  const auto f = [&](double u) { return M * (std::cos(s * u) - std::cosh(s * u)) - N * (std::sin(s * u) - std::sinh(s * u)); };
  return f(x / kL) / f(1.0);
}

struct PlateRun {
  double period = NAN, decay = NAN, min_ratio = NAN, t_below_half = NAN;
  double tension_at_min = NAN;  // the larger principal stress of the closest pair then (> 0: tension)
  int half_periods = 0;
  std::string status;
};

// The plate's velocity gradient ([kernel] velocity_gradient): the plain SPH sum or the
// kernel-gradient-corrected one (data/scenes/README.md).
enum class Gradient { standard, corrected };
const char* to_string(Gradient g) { return g == Gradient::corrected ? "corrected" : "standard"; }
std::string kernel_section(Gradient g) { return std::string("[kernel]\nvelocity_gradient = \"") + to_string(g) + "\"\n"; }

std::string scene_text(double dx, bool artificial_stress, double end, Gradient g) {
  // domain.min lies a whole number of spacings below and left of the plate (at H/5 and H/10), so
  // the lattice fills the plate with exactly H/dx rows; +-0.25 m holds the large swing.
  std::ostringstream o;
  o << "name = \"oscillating_plate\"\n"
    << "effects = [\"soil.elastic\", \"stabilisation.artificial_viscosity\", \"boundary.clamp\""
    << (artificial_stress ? ", \"stabilisation.artificial_stress\"" : "") << "]\n"
    << "[domain]\nmin = [-0.08, -0.25]\nmax = [0.3, 0.25]\n"
    << "[time]\nend = " << end << "\n[output]\nvtk = false\n" << kernel_section(g)
    << "[[materials]]\nname = \"plate\"\ndensity = " << kRho << "\nyoung_modulus = " << kE
    << "\npoisson_ratio = " << kNu << "\n"
    // A light viscosity (as the tensile plate of verification/stability_contact): its damping of
    // the swing is what the decay reports.
    << "[artificial_viscosity]\nalpha = 0.1\nbeta = 0.0\n"
    // Gray, Monaghan & Swift (2001) for elastic solids: epsilon 0.3, n 4.
    << (artificial_stress ? "[artificial_stress]\nepsilon = 0.3\nn = 4.0\n" : "")
    << "[clamp]\nmin = [-0.08, -0.25]\nmax = [0.0, 0.25]\n"
    << "[[soil]]\nmaterial = \"plate\"\nspacing = " << dx << "\nrectangle = {min = [" << -kSL << ", " << -0.5 * kH
    << "], max = [" << kL << ", " << 0.5 * kH << "]}\n";
  return o.str();
}

// The SPH plate's bending stiffness over the continuum's, from one tiny step of the bending field
// v_x = x y (d v_x / dx = y): sigma_xx / (M y dt) per particle near mid-span (M the plane-strain
// constrained modulus), weighted by y^2 as EI weights its fibres. Below 1 where the kernel support
// is cut by the free faces (uncorrected SPH gradients): the Euler-Bernoulli period of a plate that
// stiff is T / sqrt(ratio).
double bending_stiffness_ratio(int per_h, Gradient g) {
  const double dx = kH / per_h, dt = 1e-9;  // dt: sigma changes by 1e-9 of itself, far inside round-off of the ratio
  std::ostringstream o;
  o << "effects = [\"soil.elastic\"]\n[domain]\nmin = [-0.08, -0.25]\nmax = [0.3, 0.25]\n[time]\nend = " << dt
    << "\ndt = " << dt << "\n[output]\nvtk = false\n" << kernel_section(g) << "[[materials]]\nname = \"plate\"\ndensity = " << kRho
    << "\nyoung_modulus = " << kE << "\npoisson_ratio = " << kNu << "\n[[soil]]\nmaterial = \"plate\"\nspacing = " << dx
    << "\nrectangle = {min = [" << -kSL << ", " << -0.5 * kH << "], max = [" << kL << ", " << 0.5 * kH << "]}\n";
  Simulation sim(parse_scene(o.str(), "bending_stiffness.toml"));
  auto& soil = sim.state().soil;
  for (std::size_t a = 0; a < soil.size(); ++a) soil.v[a] = Vec2(soil.x[a].x() * soil.x[a].y(), 0.0);
  sim.step();
  const double M = kE * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu));
  double num = 0, den = 0;
  for (std::size_t a = 0; a < soil.size(); ++a)
    if (std::abs(soil.x0[a].x() - 0.5 * kL) < 0.25 * kL) {  // mid-span, far from the root and the tip
      const double y = soil.x0[a].y();
      num += y * soil.s[a].xx / (M * dt);
      den += y * y;
    }
  return num / den;
}

// The name of one run's files and series, e.g. H10_corrected_on.
std::string run_tag(int per_h, double vf, bool artificial_stress, Gradient g) {
  std::string tag = "H";  // appended piece by piece: "H" + std::string trips GCC 12's false -Wrestrict
  tag += std::to_string(per_h);
  tag += g == Gradient::corrected ? "_corrected" : "";
  tag += vf == kVfLarge ? "_large" : "";
  tag += artificial_stress ? "_on" : "_off";
  return tag;
}

PlateRun plate_run(CaseResults& res, int per_h, double vf, bool artificial_stress, Gradient g) {
  const double dx = kH / per_h, T = theory_period();
  const std::string tag = run_tag(per_h, vf, artificial_stress, g);
  // 7 theory periods: the SPH plate swings up to ~1.3 times slower (README), and still completes 5.
  const std::string text = scene_text(dx, artificial_stress, (kPeriods + 2.0) * T, g);
  std::ofstream(res.file("scene_" + tag + ".toml")) << text;  // the initial velocity is set below
  Simulation sim(parse_scene(text, "oscillating_plate.toml"));
  auto& soil = sim.state().soil;
  // c0 = sqrt(K / rho), the bulk sound speed of Gray et al.; v_y = V_f c0 f(x) on the free part.
  const double c0 = std::sqrt(kE / (3.0 * (1.0 - 2.0 * kNu) * kRho));
  std::vector<std::size_t> tip;
  for (std::size_t a = 0; a < soil.size(); ++a) {
    if (soil.x[a].x() > 0.0) soil.v[a] = Vec2(0.0, vf * c0 * mode_shape(soil.x[a].x()));
    if (soil.x[a].x() > kL - dx) tip.push_back(a);  // the tip's column; its mean y is the deflection
  }
  PlateRun r;
  r.min_ratio = std::numeric_limits<double>::infinity();
  std::vector<double> crossings, peaks;
  double prev_y = 0, prev_t = 0, peak = 0;
  std::ofstream csv(res.file("plate_" + tag + ".csv"));
  csv << "t,tip_y_m,min_pair_over_dx\n";
  RunOptions opt;
  opt.probe = [&](const Simulation& s) {
    const auto& st = s.state();
    double y = 0;
    for (std::size_t a : tip) y += st.soil.x[a].y();
    y /= static_cast<double>(tip.size());
    const State::Pair p = st.closest_soil_pair();
    const double dmin = p.distance;
    if (dmin / dx < r.min_ratio) {
      r.min_ratio = dmin / dx;
      r.tension_at_min = std::max(st.soil.s[p.a].max_in_plane(), st.soil.s[p.b].max_in_plane());
    }
    if (dmin < 0.5 * dx && std::isnan(r.t_below_half)) r.t_below_half = st.t;
    peak = std::max(peak, std::abs(y));
    if (st.step > 1 && (prev_y > 0) != (y > 0)) {  // a zero crossing of the tip, interpolated
      crossings.push_back(prev_t + (st.t - prev_t) * prev_y / (prev_y - y));
      peaks.push_back(peak);
      peak = 0;
    }
    prev_y = y;
    prev_t = st.t;
    if (st.step % 20 == 0) csv << st.t << ',' << y << ',' << dmin / dx << '\n';
  };
  r.status = vv::run_status(sim, opt);
  res.series("plate_" + tag, res.file("plate_" + tag + ".csv"));
  r.half_periods = static_cast<int>(crossings.size());
  if (crossings.size() >= 3) {
    // Least-squares slope of the crossing times against their index: half a period.
    Eigen::MatrixXd A(static_cast<Eigen::Index>(crossings.size()), 2);
    Eigen::VectorXd b(A.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i) {
      A(i, 0) = 1.0;
      A(i, 1) = static_cast<double>(i);
      b(i) = crossings[static_cast<std::size_t>(i)];
    }
    r.period = 2.0 * A.colPivHouseholderQr().solve(b)(1);
    // Peak amplitude of the last complete half swing over the first's, per period.
    r.decay = std::pow(peaks.back() / peaks.front(), 2.0 / static_cast<double>(peaks.size() - 1));
  }
  std::printf("  H/dx = %d, V_f = %g, %s gradient, artificial stress %s: %s; period %.5f s (theory %.5f s), "
              "%d half periods, amplitude ratio per period %.4f, min pair distance / dx %.4f (first below 0.5 at %.4f s)\n",
              per_h, vf, to_string(g), artificial_stress ? "on" : "off", r.status.c_str(), r.period, T, r.half_periods,
              r.decay, r.min_ratio, r.t_below_half);
  std::fflush(stdout);
  return r;
}

// One plate configuration's metrics: judged (the requirement) or reported.
void add_metrics(CaseResults& res, const PlateRun& r, const std::string& label, bool judged) {
  const double T = theory_period();
  // 5 %: the bound of the requirement; the clamp's root rotation and shear (Timoshenko) lengthen the
  // period of a plate with H/L = 0.1 by ~1-2 % (README), the rest is for the SPH discretisation.
  res.add({label + ": period", r.period, T, judged ? 0.05 : 0.0, "s", judged ? "Euler-Bernoulli (Gray et al. 2001)" : "reported",
           judged ? Check::relative : Check::info});
  res.add({label + ": half periods swung", static_cast<double>(r.half_periods), NAN, judged ? 2.0 * kPeriods : 0.0, "-",
           judged ? ">= 2 x 5 (README)" : "reported", judged ? Check::at_least : Check::info});
  res.add({label + ": min pair distance / dx", r.min_ratio, NAN, judged ? 0.5 : 0.0, "-",
           judged ? "no clumping: >= 0.5 dx (README)" : "reported", judged ? Check::at_least : Check::info});
  res.add({label + ": first time below 0.5 dx", r.t_below_half, NAN, 0, "s", "NaN: never", Check::info});
  res.add({label + ": amplitude ratio per period", r.decay, NAN, 0, "-", "reported", Check::info});
  res.add({label + ": larger principal stress of the closest pair", r.tension_at_min, NAN, 0, "Pa", "> 0: in tension",
           Check::info});
  res.add({label + ": run completed", r.status == "completed" ? 1.0 : 0.0, NAN, 0, "-", r.status, Check::info});
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification",
                  "With the artificial stress on, the SPH plate clamped at its root and set swinging in its first "
                  "bending mode shall swing for at least 5 periods with a period within 5 % of Euler-Bernoulli "
                  "theory at each of two resolutions, its minimum pair distance above 0.5 dx; the runs without it, "
                  "and with the plain SPH velocity gradient, are reported.");
  // Judged: the corrected velocity gradient at H/dx = 10 and 20 (--per-thickness N, repeatable, picks
  // others). Reported: the plain gradient at 5 and 10, the corrected one at 5, each with and without
  // the artificial stress, and the large swing at 5 (README).
  std::vector<int> judged;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--per-thickness") judged.push_back(std::stoi(argv[i + 1]));
  if (judged.empty()) judged = {10, 20};
  const double T = theory_period();
  struct Config {
    int per_h;
    Gradient g;
    double vf;
    bool on, judged;
  };
  std::vector<Config> configs;
  for (int n : {5, 10})
    for (bool on : {true, false}) configs.push_back({n, Gradient::standard, kVfSmall, on, false});
  for (int n : judged) configs.push_back({n, Gradient::corrected, kVfSmall, true, true});
  for (int n : {5, 10})  // the corrected gradient without the artificial stress, where affordable
    if (n <= judged.front()) configs.push_back({n, Gradient::corrected, kVfSmall, false, false});
  if (std::find(judged.begin(), judged.end(), 5) == judged.end())
    configs.push_back({5, Gradient::corrected, kVfSmall, true, false});
  for (Gradient g : {Gradient::standard, Gradient::corrected})
    for (bool on : {true, false}) configs.push_back({5, g, kVfLarge, on, false});

  nlohmann::json table = nlohmann::json::array();
  for (const Config& c : configs) {
    const PlateRun r = plate_run(res, c.per_h, c.vf, c.on, c.g);
    std::string label = c.on ? "with artificial stress" : "without artificial stress";
    label += c.g == Gradient::corrected ? ", corrected gradient" : ", plain gradient";
    label += " [H/dx = " + std::to_string(c.per_h) + (c.vf == kVfLarge ? ", V_f = 0.05]" : "]");
    add_metrics(res, r, label, c.judged);
    table.push_back({{"per_thickness", c.per_h}, {"gradient", to_string(c.g)}, {"V_f", c.vf}, {"artificial_stress", c.on},
                     {"judged", c.judged}, {"period", r.period}, {"theory", T}, {"decay", r.decay},
                     {"min_ratio", r.min_ratio}, {"half_periods", r.half_periods}, {"status", r.status}});
  }
  std::vector<int> stiffness_levels = {5, 10};
  for (int n : judged)
    if (std::find(stiffness_levels.begin(), stiffness_levels.end(), n) == stiffness_levels.end()) stiffness_levels.push_back(n);
  for (int n : stiffness_levels)
    for (Gradient g : {Gradient::standard, Gradient::corrected}) {
      const std::string at = std::string(" (") + to_string(g) + " gradient) [H/dx = " + std::to_string(n) + "]";
      const double stiffness = bending_stiffness_ratio(n, g);
      res.add({"SPH bending stiffness / continuum's" + at, stiffness, NAN, 0, "-", "v_x = x y, one step", Check::info});
      res.add({"Euler-Bernoulli period at the SPH bending stiffness" + at, T / std::sqrt(stiffness), NAN, 0, "s",
               "T / sqrt(ratio)", Check::info});
    }
  res.extra()["runs"] = table;
  nlohmann::json plots = nlohmann::json::array();
  for (const Config& c : configs) {
    if (c.vf == kVfLarge && c.g == Gradient::corrected) continue;
    const std::string tag = run_tag(c.per_h, c.vf, c.on, c.g);
    const std::string what = c.vf == kVfLarge ? "minimum pair distance" : "tip deflection";
    plots.push_back({{"title", "oscillating plate H/dx = " + std::to_string(c.per_h) + ", " + to_string(c.g) +
                                   " gradient" + (c.vf == kVfLarge ? ", V_f = 0.05" : "") + ", artificial stress " +
                                   (c.on ? "on" : "off") + ": " + what},
                     {"series", "plate_" + tag}, {"x", "t"},
                     {"y", {c.vf == kVfLarge ? "min_pair_over_dx" : "tip_y_m"}}, {"xlabel", "t [s]"},
                     {"ylabel", c.vf == kVfLarge ? "min pair distance / dx" : "tip y [m]"}, {"logx", false}, {"logy", false}});
  }
  res.extra()["plots"] = plots;
  return res.write();
}
