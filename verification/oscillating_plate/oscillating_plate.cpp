// The oscillating elastic plate of Gray, Monaghan & Swift (2001, CMAME 190, sect. 5.2): a plate
// L x H clamped at its root, set swinging in its first bending mode, with and without the
// artificial stress; its period against Timoshenko beam theory, its amplitude decay and its minimum
// pair distance, and what the period is made of (README.md here: requirement, reference, tolerances).
#include "../common/run_status.hpp"
#include "analysis/timoshenko_beam.hpp"
#include "core/error.hpp"
#include "io/results.hpp"
#include "kernel/cubic_spline.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "soil/hourglass_control.hpp"

#include <Eigen/Dense>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

// Gray et al. (2001): L = 0.2 m, H = 0.02 m, rho 1000 kg/m^3, E 2 MPa, nu 0.3975; the root,
// SL = 0.06 m (three thicknesses, beyond two kernel supports at H/5), is held.
constexpr double kL = 0.2, kH = 0.02, kSL = 0.06, kRho = 1000.0, kE = 2e6, kNu = 0.3975;
// V_f: tip speed over c0. 0.01 (judged) gives a tip amplitude of ~0.13 L, where linear theory holds,
// and a peak bending strain of ~3 % at the root: the plate's faces swing into tension. 0.05 (the
// SPHinXsys setting, reported) swings the tip by ~0.5 L, ~15 % strain: the plain run clumps there.
constexpr double kVfSmall = 0.01, kVfLarge = 0.05;
constexpr int kPeriods = 5;
// Gray et al. (2001) for elastic solids: epsilon 0.3, n 4.
constexpr double kEpsilon = 0.3, kN = 4.0;
// Monaghan's viscosity at its standard alpha = 1 (Monaghan 1992), beta 0: it damps the zero-energy
// zigzag the compressed side of the root grows at H/dx = 20 with alpha = 0.1 (README); its cost to
// the swing is the decay the case reports.
constexpr double kAlpha = 1.0, kAlphaLight = 0.1;
// Hourglass control (soil/hourglass_control.hpp) at its authors' default strength, xi = 4 (the value
// SPHinXsys uses): a stiffness against the zigzag the gradient does not see. 0: off.
constexpr double kHourglass = 4.0;

// The plate as a plane-strain beam: bending modulus E / (1 - nu^2), Cowper's shear coefficient.
analysis::Beam beam() {
  return {kL, kH, kRho, kE / (1.0 - kNu * kNu), kE / (2.0 * (1.0 + kNu)), analysis::cowper_rectangle(kNu)};
}
double euler_bernoulli_period() { return 2.0 * std::numbers::pi / analysis::euler_bernoulli_omega(beam()); }
// The reference: Timoshenko (shear and rotary inertia), 0.94 % longer than Euler-Bernoulli here.
// Solved once (a shooting root search): every run and metric reads it.
double theory_period() {
  static const double period = 2.0 * std::numbers::pi / analysis::timoshenko_omega(beam());
  return period;
}

// The first mode f(x) = M (cos kx - cosh kx) - N (sin kx - sinh kx), M = sin kL + sinh kL,
// N = cos kL + cosh kL, scaled so f(L) = 1, and its derivatives in x.
struct ModeShape {
  double s = analysis::kClampedFreeRoot, M = std::sin(s) + std::sinh(s), N = std::cos(s) + std::cosh(s);
  double raw(double u) const { return M * (std::cos(s * u) - std::cosh(s * u)) - N * (std::sin(s * u) - std::sinh(s * u)); }
  double scale = raw(1.0);
  double f(double x) const { return raw(x / kL) / scale; }
  double df(double x) const {
    const double u = x / kL;
    return s / kL * (-M * (std::sin(s * u) + std::sinh(s * u)) - N * (std::cos(s * u) - std::cosh(s * u))) / scale;
  }
  double d2f(double x) const {
    const double u = x / kL;
    return s * s / (kL * kL) * (-M * (std::cos(s * u) + std::cosh(s * u)) + N * (std::sin(s * u) + std::sinh(s * u))) / scale;
  }
};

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

// One plate run: resolution, gradient, swing, the artificial stress's epsilon (0: off), the
// viscosity's alpha and the hourglass control's xi (0: off; corrected gradient only); judged runs
// are the requirement, the others are reported.
struct Config {
  int per_h = 10;
  Gradient g = Gradient::corrected;
  double vf = kVfSmall, epsilon = kEpsilon, alpha = kAlpha, hourglass = kHourglass;
  bool judged = false;
  bool on() const { return epsilon > 0; }
  // The name of the run's files and series, e.g. H10_corrected_hg_on, H10_corrected_hg_eps0.15_on.
  std::string tag() const {
    std::string t = "H";  // appended piece by piece: "H" + std::string trips GCC 12's false -Wrestrict
    t += std::to_string(per_h);
    t += g == Gradient::corrected ? "_corrected" : "";
    t += vf == kVfLarge ? "_large" : "";
    if (hourglass > 0) t += hourglass == kHourglass ? "_hg" : "_hg" + format_number(hourglass, "%g");
    if (on() && epsilon != kEpsilon) t += "_eps" + format_number(epsilon, "%g");
    if (alpha != kAlpha) t += "_alpha" + format_number(alpha, "%g");
    t += on() ? "_on" : "_off";
    return t;
  }
  std::string label() const {
    std::string l = on() ? "with artificial stress" : "without artificial stress";
    l += g == Gradient::corrected ? ", corrected gradient [H/dx = " : ", plain gradient [H/dx = ";
    l += std::to_string(per_h);
    if (hourglass > 0) l += hourglass == kHourglass ? ", hourglass control" : ", hourglass control xi = " + format_number(hourglass, "%g");
    if (vf == kVfLarge) l += ", V_f = 0.05";
    if (on() && epsilon != kEpsilon) l += ", epsilon = " + format_number(epsilon, "%g");
    if (alpha != kAlpha) l += ", alpha = " + format_number(alpha, "%g");
    return l + "]";
  }
};

std::string scene_text(const Config& c, double end, double fixed_dt = 0.0) {
  // domain.min lies a whole number of spacings below and left of the plate, so the lattice fills
  // the plate with exactly H/dx rows; +-0.25 m holds the large swing.
  std::ostringstream o;
  o << "name = \"oscillating_plate\"\n"
    << "effects = [\"soil.elastic\", \"stabilisation.artificial_viscosity\", \"boundary.clamp\""
    << (c.on() ? ", \"stabilisation.artificial_stress\"" : "")
    << (c.hourglass > 0 ? ", \"stabilisation.hourglass\"" : "") << "]\n"
    << "[domain]\nmin = [-0.08, -0.25]\nmax = [0.3, 0.25]\n"
    << "[time]\nend = " << end << "\n";
  if (fixed_dt > 0) o << "dt = " << fixed_dt << "\n";
  o << "[output]\nvtk = false\n"
    << "[kernel]\nvelocity_gradient = \"" << to_string(c.g) << "\"\n"
    << "[[materials]]\nname = \"plate\"\ndensity = " << kRho << "\nyoung_modulus = " << kE
    << "\npoisson_ratio = " << kNu << "\n"
    << "[artificial_viscosity]\nalpha = " << c.alpha << "\nbeta = 0.0\n";
  if (c.on()) o << "[artificial_stress]\nepsilon = " << c.epsilon << "\nn = " << kN << "\n";
  if (c.hourglass > 0) o << "[hourglass]\ncoefficient = " << c.hourglass << "\n";
  o << "[clamp]\nmin = [-0.08, -0.25]\nmax = [0.0, 0.25]\n"
    << "[[soil]]\nmaterial = \"plate\"\nspacing = " << kH / c.per_h << "\nrectangle = {min = [" << -kSL << ", " << -0.5 * kH
    << "], max = [" << kL << ", " << 0.5 * kH << "]}\n";
  return o.str();
}

// The SPH plate's stiffness in its first mode, as the Rayleigh quotient of the beam's mode field
// with sections plane and normal: v_y = f(x), v_x = -y f'(x) on the free part, zero in the clamp
// (continuous there: f(0) = f'(0) = 0), so the strain rate is d_xx = -y f'' alone. One tiny step
// gives the SPH strain rate d of that field at every particle; the quotient
// sum_a V_a d:C:d / sum_a m_a |v_a|^2 over the continuum's, M (H^3/12) int f''^2 dx /
// (rho int (H f^2 + H^3/12 f'^2) dx) (M = lambda + 2G: the field has d_yy = 0), is the squared
// frequency ratio for this field, and 1 / sqrt(ratio) the period factor the discretisation brings.
// The field is a trial field, the same on both sides: the free faces' Poisson contraction
// (sigma_yy = 0) is left out so that it stays continuous at the held particles. For the corrected
// gradient, whose mode is near the field, the factor is a close estimate; for the plain one its
// spurious face strains (d_yy where the support is cut) put the quotient above the continuum's and
// the plate relaxes into another shape (README).
// With the hourglass control (corrected gradient), the same step stores the penalty's response to
// the field, a_hg = -dt K v; its work -sum_a m_a a_hg . v / dt is the penalty's quadratic form, so
// over the same kinetic norm and continuum quotient it is the stiffness the control adds to the mode.
struct ModeStiffness {
  double elastic = NAN, hourglass = NAN;  // quotients over the continuum's (hourglass: NaN when off)
};
ModeStiffness rayleigh_stiffness(int per_h, Gradient g) {
  const double dt = 1e-9;  // the step only evaluates d: the particles (|v| <= 1 m/s) move by 1e-9 m
  Config c{per_h, g, kVfSmall, 0.0, 0.0, g == Gradient::corrected ? kHourglass : 0.0, false};
  Simulation sim(parse_scene(scene_text(c, dt, dt), "oscillating_plate_rayleigh.toml"));
  auto& soil = sim.state().soil;
  const ModeShape mode;
  double kinetic = 0;
  for (std::size_t a = 0; a < soil.size(); ++a) {
    const double x = soil.x[a].x(), y = soil.x[a].y();
    soil.v[a] = x > 0.0 ? Vec2(-y * mode.df(x), mode.f(x)) : Vec2::Zero();
    kinetic += soil.m[a] * soil.v[a].squaredNorm();
  }
  sim.step();
  double penalty = NAN;
  if (const auto* hg = sim.find_effect<HourglassControl>()) {
    penalty = 0;
    for (std::size_t a = 0; a < soil.size(); ++a) penalty -= soil.m[a] * hg->acceleration()[a].dot(soil.v[a]) / dt;
  }
  const double G = kE / (2.0 * (1.0 + kNu)), lambda = kE * kNu / ((1.0 + kNu) * (1.0 - 2.0 * kNu));
  double strain = 0;
  for (std::size_t a = 0; a < soil.size(); ++a) {
    const StrainRate& d = soil.d[a];
    const double tr = d.xx + d.yy;
    strain += soil.m[a] / soil.rho[a] * (lambda * tr * tr + 2.0 * G * (d.xx * d.xx + d.yy * d.yy + 2.0 * d.xy * d.xy));
  }
  // The continuum's integrals: over y in closed form (int y^2 dy = H^3/12), over x by GSL's
  // adaptive Gauss-Kronrod to 1e-12 relative (GSL's error handler off: a failure is thrown here).
  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> w(gsl_integration_workspace_alloc(200),
                                                                                          &gsl_integration_workspace_free);
  const auto integral = [&](const std::function<double(double)>& fn) {
    gsl_function F{[](double x, void* p) { return (*static_cast<const std::function<double(double)>*>(p))(x); },
                   const_cast<std::function<double(double)>*>(&fn)};
    double r = 0, err = 0;
    if (gsl_integration_qags(&F, 0.0, kL, 0.0, 1e-12, 200, w.get(), &r, &err) != GSL_SUCCESS) r = NAN;
    return r;
  };
  const double y2 = std::pow(kH, 3) / 12.0;
  const double strain_c = (lambda + 2.0 * G) * y2 * integral([&](double x) { return std::pow(mode.d2f(x), 2); });
  const double kinetic_c = kRho * integral([&](double x) { return kH * std::pow(mode.f(x), 2) + y2 * std::pow(mode.df(x), 2); });
  gsl_set_error_handler(old_handler);
  if (!std::isfinite(strain_c) || !std::isfinite(kinetic_c)) throw InputError("rayleigh_stiffness: the continuum's quadrature failed");
  const double continuum = strain_c / kinetic_c;
  return {(strain / kinetic) / continuum, (penalty / kinetic) / continuum};
}

// The artificial stress's long-wave effect. Its sum over a row of particles in a smooth tension
// field does not vanish as the spacing shrinks: with f = W(r)/W(dx), the pairs' weight f^n in
// sum_b m_b (R_a + R_b) f^n grad W_ab turns it, in the long-wave limit, into the divergence of
// kappa rho^2 R = -kappa epsilon sigma_1 P_1, kappa = sum_b V_b f_ab^n (x_b - x_a)_x (grad_a W_ab)_x
// over a lattice (kappa = 1 without the weight: the kernel's first moment). The tension side of the
// plate bends as if its modulus were (1 - kappa epsilon) E; a section whose tension side is softer
// by s has EI_eff / EI = 4 s / (1 + sqrt s)^2 (the bimodular beam), and the period grows by
// 1 / sqrt of that. Independent of dx: it does not converge away.
struct ArtificialStressBias {
  double kappa = NAN, period_factor = NAN;
};
ArtificialStressBias artificial_stress_bias(double epsilon) {
  const double dx = 1.0, h = Scene{}.h_over_dx * dx;
  const CubicSpline W(h);
  ArtificialStressBias b;
  b.kappa = 0;
  const int reach = static_cast<int>(std::ceil(W.support() / dx));
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j) {
      const Vec2 xba(i * dx, j * dx);  // x_b - x_a
      const double r = xba.norm();
      if (r == 0.0 || r >= W.support()) continue;
      const Vec2 grad_a = W.gradW(-xba);  // grad_a W_ab, x_ab = -x_ba
      b.kappa += dx * dx * std::pow(W.W(r) / W.W(dx), kN) * xba.x() * grad_a.x();
    }
  const double s = 1.0 - b.kappa * epsilon;
  b.period_factor = 1.0 / std::sqrt(4.0 * s / std::pow(1.0 + std::sqrt(s), 2));
  return b;
}

PlateRun plate_run(CaseResults& res, const Config& c) {
  const double dx = kH / c.per_h, T = theory_period();
  const std::string tag = c.tag();
  // 7 theory periods: the SPH plate swings up to ~1.3 times slower (README), and still completes 5.
  const std::string text = scene_text(c, (kPeriods + 2.0) * T);
  std::ofstream(res.file("scene_" + tag + ".toml")) << text;  // the initial velocity is set below
  Simulation sim(parse_scene(text, "oscillating_plate.toml"));
  auto& soil = sim.state().soil;
  // c0 = sqrt(K / rho), the bulk sound speed of Gray et al.; v_y = V_f c0 f(x) on the free part.
  const double c0 = std::sqrt(kE / (3.0 * (1.0 - 2.0 * kNu) * kRho));
  const ModeShape mode;
  std::vector<std::size_t> tip;
  for (std::size_t a = 0; a < soil.size(); ++a) {
    if (soil.x[a].x() > 0.0) soil.v[a] = Vec2(0.0, c.vf * c0 * mode.f(soil.x[a].x()));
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
  std::printf("  %s: %s; period %.5f s (Timoshenko %.5f s), %d half periods, amplitude ratio per period %.4f, "
              "min pair distance / dx %.4f (first below 0.5 at %.4f s)\n",
              c.label().c_str(), r.status.c_str(), r.period, T, r.half_periods, r.decay, r.min_ratio, r.t_below_half);
  std::fflush(stdout);
  return r;
}

// One plate configuration's metrics: judged (the requirement) or reported.
void add_metrics(CaseResults& res, const PlateRun& r, const Config& c) {
  const double T = theory_period();
  const std::string label = c.label();
  const bool judged = c.judged;
  // 5 %: the bound of the requirement, against Timoshenko's period; the SPH's own errors (its
  // stiffness in the mode, the artificial stress's bias, README) have to fit inside it.
  res.add({label + ": period", r.period, T, judged ? 0.05 : 0.0, "s", judged ? "Timoshenko beam (analysis/timoshenko_beam)" : "reported",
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

// The runs: judged, the corrected gradient with the artificial stress and the hourglass control at
// the judged resolutions. Reported: the same without the hourglass control at the finest (the
// zigzag it stops); the plain gradient and the corrected one without hourglass control, with and
// without the artificial stress, at H/dx = 5 and 10; with hourglass control at H/dx = 10, the
// artificial stress off and halved (its bias, on ordered lattices), the light viscosity, and xi 1
// and 16 (what the control's strength does to the period); the large swing at H/dx = 5.
std::vector<Config> plate_configs(const std::vector<int>& judged) {
  std::vector<Config> cs;
  std::vector<int> finest_first = judged;  // the costliest, and the likeliest to go unstable, first
  std::sort(finest_first.rbegin(), finest_first.rend());
  for (int n : finest_first) cs.push_back({n, Gradient::corrected, kVfSmall, kEpsilon, kAlpha, kHourglass, true});
  cs.push_back({finest_first.front(), Gradient::corrected, kVfSmall, kEpsilon, kAlpha, 0.0, false});
  for (int n : {5, 10})
    for (Gradient g : {Gradient::standard, Gradient::corrected})
      for (double eps : {kEpsilon, 0.0})
        if (g == Gradient::standard || eps == 0.0 || n != finest_first.front())
          cs.push_back({n, g, kVfSmall, eps, kAlpha, 0.0, false});
  for (double eps : {0.0, 0.5 * kEpsilon}) cs.push_back({10, Gradient::corrected, kVfSmall, eps, kAlpha, kHourglass, false});
  cs.push_back({10, Gradient::corrected, kVfSmall, kEpsilon, kAlphaLight, kHourglass, false});
  for (double xi : {0.25 * kHourglass, 4.0 * kHourglass}) cs.push_back({10, Gradient::corrected, kVfSmall, kEpsilon, kAlpha, xi, false});
  for (Gradient g : {Gradient::standard, Gradient::corrected})
    for (double eps : {kEpsilon, 0.0}) cs.push_back({5, g, kVfLarge, eps, kAlpha, 0.0, false});
  for (double eps : {kEpsilon, 0.0}) cs.push_back({5, Gradient::corrected, kVfLarge, eps, kAlpha, kHourglass, false});
  return cs;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  // Judged: the corrected velocity gradient at H/dx = 10 and 20 (--per-thickness N, repeatable, picks
  // others).
  std::vector<int> judged;
  for (double n : res.option_values(argc, argv, "--per-thickness", {2.0, 100.0}, true)) judged.push_back(static_cast<int>(n));
  if (judged.empty()) judged = {10, 20};
  std::sort(judged.begin(), judged.end());
  judged.erase(std::unique(judged.begin(), judged.end()), judged.end());  // a repeated N: one run
  const double T = theory_period();
  res.add({"Timoshenko period", T, NAN, 0, "s", "analysis/timoshenko_beam, Cowper's kappa", Check::info});
  res.add({"Euler-Bernoulli period", euler_bernoulli_period(), NAN, 0, "s", "closed form", Check::info});
  // What the period is made of (first: they take a step each): the discretisation's stiffness in
  // the mode and the artificial stress's bias (README, "Where the period comes from").
  std::vector<int> stiffness_levels = {5, 10};
  for (int n : judged)
    if (std::find(stiffness_levels.begin(), stiffness_levels.end(), n) == stiffness_levels.end()) stiffness_levels.push_back(n);
  for (int n : stiffness_levels)
    for (Gradient g : {Gradient::standard, Gradient::corrected}) {
      const std::string at = std::string(" (") + to_string(g) + " gradient) [H/dx = " + std::to_string(n) + "]";
      const ModeStiffness q = rayleigh_stiffness(n, g);
      std::printf("  Rayleigh quotient%s: %.4f (period factor %.4f)\n", at.c_str(), q.elastic, 1.0 / std::sqrt(q.elastic));
      res.add({"Rayleigh quotient of the first mode over the continuum's" + at, q.elastic, NAN, 0, "-",
               "one step of the mode field", Check::info});
      res.add({"period factor of that stiffness" + at, 1.0 / std::sqrt(q.elastic), NAN, 0, "-", "1 / sqrt(quotient)",
               Check::info});
      if (std::isnan(q.hourglass)) continue;
      std::printf("  hourglass penalty's quotient%s: %.5f (period factor with it %.4f)\n", at.c_str(), q.hourglass,
                  1.0 / std::sqrt(q.elastic + q.hourglass));
      res.add({"hourglass control's quotient in the first mode" + at, q.hourglass, NAN, 0, "-",
               "its work on the mode field, one step", Check::info});
      res.add({"period factor of the stiffness with hourglass control" + at, 1.0 / std::sqrt(q.elastic + q.hourglass), NAN,
               0, "-", "1 / sqrt(both quotients)", Check::info});
    }
  const ArtificialStressBias bias = artificial_stress_bias(kEpsilon);
  std::printf("  artificial stress: kappa %.4f, predicted period factor %.4f\n", bias.kappa, bias.period_factor);
  res.add({"artificial stress: kappa (weight of the nearest pairs)", bias.kappa, NAN, 0, "-", "lattice sum", Check::info});
  res.add({"artificial stress: predicted period factor (epsilon 0.3)", bias.period_factor, NAN, 0, "-",
           "bimodular section, 1 - kappa epsilon on the tension side", Check::info});
  // --stiffness-only: the theory and the two measurements above (seconds), without the runs.
  if (has_flag(argc, argv, "--stiffness-only")) return res.write();
  const std::vector<Config> configs = plate_configs(judged);
  nlohmann::json table = nlohmann::json::array();
  for (const Config& c : configs) {
    const PlateRun r = plate_run(res, c);
    add_metrics(res, r, c);
    table.push_back({{"per_thickness", c.per_h}, {"gradient", to_string(c.g)}, {"V_f", c.vf}, {"epsilon", c.epsilon},
                     {"alpha", c.alpha}, {"hourglass_xi", c.hourglass}, {"judged", c.judged}, {"period", r.period}, {"theory", T}, {"decay", r.decay},
                     {"min_ratio", r.min_ratio}, {"half_periods", r.half_periods}, {"status", r.status}});
  }
  res.extra()["runs"] = table;
  nlohmann::json plots = nlohmann::json::array();
  for (const Config& c : configs) {
    if (c.vf == kVfLarge && c.g == Gradient::corrected) continue;
    const std::string what = c.vf == kVfLarge ? "minimum pair distance" : "tip deflection";
    plots.push_back({{"title", "oscillating plate " + c.label() + ": " + what},
                     {"series", "plate_" + c.tag()}, {"x", "t"},
                     {"y", {c.vf == kVfLarge ? "min_pair_over_dx" : "tip_y_m"}}, {"xlabel", "t [s]"},
                     {"ylabel", c.vf == kVfLarge ? "min pair distance / dx" : "tip y [m]"}, {"logx", false}, {"logy", false}});
  }
  res.extra()["plots"] = plots;
  return res.write();
}
