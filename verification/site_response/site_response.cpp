// Case: 1D site response (README.md here). An elastic soil layer of height H on a rigid base shaken
// horizontally, a_g = A sin(omega t) (effect forces.base_motion: the run is in the base's frame),
// with mass-proportional damping a -= c v (effect damping). The layer is one shear column: periodic
// in x (boundary.periodic) with the base a band of clamped particles of the same material
// (boundary.clamp) and a gap above the free surface wider than the kernel support, so the surface
// never sees the base through the vertical period. Measured: the steady-state amplitude of the
// surface's total acceleration over the base's, at frequencies around the fundamental c_s / (4 H),
// against the 1D shear-wave solution with the same damping (README.md here, derivation).
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <gsl/gsl_multifit.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kH = 1.0;        // m, layer height
constexpr double kRho = 2000.0;   // kg/m^3
constexpr double kE = 2.6e6;      // Pa: G = E / (2 (1 + nu)) = 1 MPa
constexpr double kNu = 0.3;
constexpr double kXi = 0.05;      // damping ratio of the fundamental mode (c = 2 xi omega_0)
constexpr double kA = 0.01;       // m/s^2: the layer's strain stays ~1e-6, linear
constexpr int kBand = 3;          // clamped rows (>= the kernel support of 2.6 dx)
constexpr int kGap = 4;           // empty rows above the surface (> support + skin, 2.86 dx)
constexpr int kWidth = 6;         // columns (> twice the support + skin, 5.7 dx)
constexpr int kFit = 6;           // steady-state cycles fitted at the end of each run

const double kCs = std::sqrt(kE / (2 * (1 + kNu)) / kRho);   // shear-wave speed, 22.36 m/s
const double kF0 = kCs / (4 * kH);                           // fundamental frequency, 5.59 Hz
const double kC = 2 * kXi * 2 * std::numbers::pi * kF0;      // 1/s

// The 1D solution: rho u_tt = G u_yy - rho c u_t - rho a_g, u(0) = 0, u_y(H) = 0, a_g = A e^{i w t}:
// u = U_p (1 - cos(k (H - y)) / cos(k H)), U_p = A / (w^2 - i w c), k^2 = (w^2 - i w c) / c_s^2;
// the total acceleration at height y over the base's: |1 - w^2 U(y) / A|.
double transfer(double f, double y) {
  using C = std::complex<double>;
  const double w = 2 * std::numbers::pi * f;
  const C s = C(w * w, -w * kC);
  const C k = std::sqrt(s) / kCs;
  const C up = kA / s;
  const C u = up * (1.0 - std::cos(k * (kH - y)) / std::cos(k * kH));
  return std::abs(1.0 - w * w * u / kA);
}

std::string scene_text(int per_h, double f, double end) {
  const double dx = kH / per_h, band = kBand * dx, width = kWidth * dx;
  std::ostringstream o;
  o.precision(17);
  o << "name = \"site_response\"\n"
    << "effects = [\"soil.elastic\", \"boundary.periodic\", \"boundary.clamp\", \"forces.base_motion\", \"damping\"]\n"
    << "[domain]\nmin = [" << -10 * dx << ", " << -band - 10 * dx << "]\nmax = [" << width + 10 * dx << ", "
    << kH + (kGap + 10) * dx << "]\n"
    << "[time]\nend = " << end << "\n[output]\nvtk = false\n"
    << "[[materials]]\nname = \"layer\"\ndensity = " << kRho << "\nyoung_modulus = " << kE << "\npoisson_ratio = " << kNu
    << "\n[[soil]]\nmaterial = \"layer\"\nspacing = " << dx << "\nrectangle = {min = [0.0, " << -band << "], max = ["
    << width << ", " << kH << "]}\n"
    << "[periodic]\nmin = [0.0, " << -band << "]\nperiod = [" << width << ", " << band + kH + kGap * dx << "]\n"
    << "[clamp]\nmin = [" << -dx << ", " << -band - dx << "]\nmax = [" << width + dx << ", 0.0]\n"
    << "[base_motion]\nmotion = \"harmonic\"\namplitude = [" << kA << ", 0.0]\nfrequency = " << f << "\nramp_cycles = 2\n"
    << "[damping]\ncoefficient = " << kC << "\n";
  return o.str();
}

struct Point {
  double f = 0, measured = 0, reference = 0, wall_s = 0;
  long steps = 0;
};

// One frequency: run until the fundamental's transient has decayed (exp(-xi w0 t) < 1 %: 15 of its
// periods) and at least 10 drive cycles, then fit v = a sin + b cos over the last kFit cycles to the
// mean horizontal velocity of the top row; the total acceleration is (A - w b) sin + w a cos.
Point run(int per_h, double f) {
  const double dx = kH / per_h;
  const double cycles = std::ceil(std::max(10.0, 15.0 * f / kF0)) + kFit;
  const double end = cycles / f;
  Simulation sim(parse_scene(scene_text(per_h, f, end), "site_response.toml"));
  std::vector<std::size_t> top;
  for (std::size_t i = 0; i < sim.state().soil.size(); ++i)
    if (sim.state().soil.x0[i].y() > kH - dx) top.push_back(i);
  std::vector<double> t, v;
  RunOptions opt;
  opt.progress = false;
  opt.probe = [&](const Simulation& s) {
    if (s.state().t < end - kFit / f) return;
    double m = 0;
    for (auto i : top) m += s.state().soil.v[i].x();
    t.push_back(s.state().t);
    v.push_back(m / static_cast<double>(top.size()));
  };
  const auto j = sim.run(opt);
  const double w = 2 * std::numbers::pi * f;
  gsl_matrix* X = gsl_matrix_alloc(t.size(), 2);
  gsl_vector* y = gsl_vector_alloc(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    gsl_matrix_set(X, k, 0, std::sin(w * t[k]));
    gsl_matrix_set(X, k, 1, std::cos(w * t[k]));
    gsl_vector_set(y, k, v[k]);
  }
  gsl_vector* c = gsl_vector_alloc(2);
  gsl_matrix* cov = gsl_matrix_alloc(2, 2);
  double chisq = 0;
  gsl_multifit_linear_workspace* ws = gsl_multifit_linear_alloc(t.size(), 2);
  gsl_multifit_linear(X, y, c, cov, &chisq, ws);
  const double a = gsl_vector_get(c, 0), b = gsl_vector_get(c, 1);
  gsl_multifit_linear_free(ws);
  gsl_matrix_free(cov);
  gsl_vector_free(c);
  gsl_vector_free(y);
  gsl_matrix_free(X);
  Point p;
  p.f = f;
  p.measured = std::hypot(kA - w * b, w * a) / kA;
  p.reference = transfer(f, kH - 0.5 * dx);  // the top row's height
  p.wall_s = j["wall_time_s"];
  p.steps = j["steps"];
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification",
                  "The solver shall shake an elastic layer on a rigid base (forces.base_motion) as the 1D shear-wave "
                  "solution with the scene's damping: the amplification of the surface's acceleration at the "
                  "fundamental frequency c_s / (4 H) and the transfer function around it, at two resolutions.");
  const bool full = res.full();
  const std::vector<int> levels = full ? std::vector<int>{20, 40, 80} : std::vector<int>{20, 40};
  // Around the fundamental every 2.5 % of f0 (the resonance's half-power width is 2 xi = 10 %), and
  // the flanks.
  const std::vector<double> ratios{0.5, 0.8, 0.9, 0.925, 0.95, 0.975, 1.0, 1.025, 1.05, 1.1, 1.2, 1.5, 2.0};
  nlohmann::json table = nlohmann::json::array();
  std::vector<double> f_err, amp_err;
  for (int per_h : levels) {
    const double dx = kH / per_h, y_top = kH - 0.5 * dx;
    const std::string csv_path = res.file("transfer_" + std::to_string(per_h) + ".csv");
    std::ofstream csv(csv_path);
    csv << "f_over_f0,measured,reference,wall_time_s,steps\n";
    std::vector<Point> pts;
    double wall = 0;
    for (double r : ratios) {
      pts.push_back(run(per_h, r * kF0));
      const Point& p = pts.back();
      std::printf("  %d/H  f/f0 %.3f: |T| %.4f (1D %.4f)\n", per_h, r, p.measured, p.reference);
      std::fflush(stdout);
      csv << r << ',' << p.measured << ',' << p.reference << ',' << p.wall_s << ',' << p.steps << '\n';
      wall += p.wall_s;
      table.push_back({{"per_H", per_h}, {"f_over_f0", r}, {"measured", p.measured}, {"reference", p.reference}});
    }
    // The measured peak: a parabola in 1/|T|^2 (quadratic in f near a resonance) through the largest
    // point and its neighbours on the grid; the 1D solution's peak by sampling every 1e-4 f0.
    std::size_t k = 1;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
      if (pts[i].measured > pts[k].measured) k = i;
    const double x0 = pts[k - 1].f, x1 = pts[k].f, x2 = pts[k + 1].f;
    const double y0 = 1 / (pts[k - 1].measured * pts[k - 1].measured), y1 = 1 / (pts[k].measured * pts[k].measured),
                 y2 = 1 / (pts[k + 1].measured * pts[k + 1].measured);
    // Newton form P(x) = y0 + d01 (x - x0) + a2 (x - x0)(x - x1); its vertex and value there.
    const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1), a2 = (d12 - d01) / (x2 - x0);
    const double f_peak = 0.5 * (x0 + x1) - d01 / (2 * a2);
    const double amp_peak = 1 / std::sqrt(y0 + d01 * (f_peak - x0) + a2 * (f_peak - x0) * (f_peak - x1));
    double f_ref = 0, amp_ref = 0;
    for (double r = 0.9; r <= 1.1; r += 1e-4)
      if (const double t = transfer(r * kF0, y_top); t > amp_ref) amp_ref = t, f_ref = r * kF0;
    const std::string l = " (" + std::to_string(per_h) + "/H)";
    // Bounds: the layer's effective height. Its base is the clamp, whose held particles the free
    // ones see through the kernel, and its top a free surface whose rows see a cut support: each end
    // is uncertain by about the smoothing length h = 1.3 dx. f0 goes as 1/H, so the peak frequency
    // may be off by h/H; the peak amplification goes as 1/xi = 2 omega / c, so by as much again,
    // and the top rows' cut support softens the surface's response further: 2 h/H.
    const double h_over_H = 1.3 * dx / kH;
    f_err.push_back(std::abs(f_peak / f_ref - 1));
    amp_err.push_back(std::abs(amp_peak / amp_ref - 1));
    res.add({"resonance frequency / f0" + l, f_peak / kF0, f_ref / kF0, h_over_H, "-",
             "1D shear-wave solution with damping (its peak)", Check::relative});
    res.add({"peak amplification" + l, amp_peak, amp_ref, 2 * h_over_H, "-", "1D shear-wave solution with damping",
             Check::relative});
    const Point& at_f0 = pts[std::find(ratios.begin(), ratios.end(), 1.0) - ratios.begin()];
    res.add({"amplification at f0 (grid point)" + l, at_f0.measured, at_f0.reference, 0, "-",
             "1D shear-wave solution with damping", Check::info});
    res.add({"amplification at 0.5 f0" + l, pts[0].measured, pts[0].reference, 0, "-", "1D solution", Check::info});
    res.add({"amplification at 2 f0" + l, pts.back().measured, pts.back().reference, 0, "-", "1D solution", Check::info});
    res.add({"wall time" + l, wall, NAN, 0, "s", "measured", Check::info});
  }
  // First order expected (the ends' positions): the errors' observed order between the levels.
  for (std::size_t i = 1; i < levels.size(); ++i) {
    const std::string l = " (" + std::to_string(levels[i - 1]) + " -> " + std::to_string(levels[i]) + "/H)";
    res.add({"observed order, resonance frequency error" + l, std::log(f_err[i - 1] / f_err[i]) / std::log(2.0), NAN,
             0, "-", "measured", Check::info});
    res.add({"observed order, peak amplification error" + l, std::log(amp_err[i - 1] / amp_err[i]) / std::log(2.0),
             NAN, 0, "-", "measured", Check::info});
  }
  res.extra()["transfer_table"] = table;
  res.extra()["parameters"] = {{"H_m", kH}, {"rho", kRho}, {"E_Pa", kE}, {"nu", kNu}, {"c_s_m_per_s", kCs},
                               {"f0_Hz", kF0}, {"damping_c_per_s", kC}, {"xi_at_f0", kXi}, {"A_m_per_s2", kA}};
  return res.write();
}
