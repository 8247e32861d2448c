// Case V3: sliding block (README.md here). A rigid block of boundary particles on a
// fixed plane of boundary particles, friction mu = 0.6 (effects rigid_bodies, contact.block_wall,
// friction). The plane stays horizontal and gravity is rotated by theta, so the slope direction is
// +x and the travelled distance is the com's x displacement.
#include "analysis/order_fit.hpp"
#include "contact/friction.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double g = 9.81, mu = 0.60, W = 0.1, H = 0.05, rho = 2650, E = 1e8, nu = 0.3;
constexpr double deg = std::numbers::pi / 180;
// Contact damping ratio: 0.5 settles the contacts (0.05 and 0.01 leave the block chattering and
// creeping by centimetres below the threshold, README); its dashpots riding over the particle
// bumps are part of the apparent friction measured below.
constexpr double kZeta = 0.5;

struct Setup {
  double theta = 0;       // rad
  double s_block = 0.005; // block boundary spacing, m
  double s_base = 0;      // base boundary spacing, m
  double v0 = 0;          // initial speed along +x
  double end = 0;         // s
  double zeta = kZeta;    // contact damping ratio
  std::string model = "particles";  // [contact] model
  double mu_k = NAN;      // kinetic coefficient; NaN: none given (kinetic = static)
};

std::string scene(const Setup& c) {
  // Particle rows sit half a spacing inside the outlines, so with the outlines touching the rows
  // are one reach (s_b + s_w)/2 apart: start the block's outline at y = 0 less the static overlap
  // of an aligned row (n K delta^1.5 = M g cos theta), so the normal settling transient is small.
  // Surface model: the block's n bottom particles and the base's W/s_base particles under it
  // meet the other outline, each pass at weight 1/2, with h* = its own spacing.
  const double hs = c.s_block * c.s_base / (c.s_block + c.s_base);
  const double Es = E / (2 * (1 - nu * nu)), K = Es / (3 * std::sqrt(hs));
  const double n = W / c.s_block + 1, M = rho * W * H;
  const double nK = c.model == "surface" ? 0.5 * (n * Es / (3 * std::sqrt(c.s_block)) + W / c.s_base * Es / (3 * std::sqrt(c.s_base)))
                                         : n * K;
  const double delta = std::pow(M * g * std::cos(c.theta) / nK, 2.0 / 3.0);
  const double y0 = -delta;
  std::ostringstream o;
  o.precision(17);
  o << "effects = [\"gravity\", \"rigid_bodies\", \"contact.block_wall\", \"friction\"]\n"
    << "[domain]\nmin = [-1.0, -1.0]\nmax = [3.0, 1.0]\n[time]\nend = " << c.end << "\n[output]\nvtk = false\n"
    << "[gravity]\nacceleration = [" << g * std::sin(c.theta) << ", " << -g * std::cos(c.theta) << "]\n"
    << "[[materials]]\nname = \"block\"\ndensity = " << rho << "\nyoung_modulus = " << E << "\npoisson_ratio = " << nu << '\n'
    << "[[materials]]\nname = \"base\"\ndensity = " << rho << "\nyoung_modulus = " << E << "\npoisson_ratio = " << nu << '\n'
    << "[contact]\ndamping_ratio = " << c.zeta << "\nmodel = \"" << c.model << "\"\n"
    << "[friction]\npairs = [{a = \"block\", b = \"base\", mu = " << mu
    << (std::isnan(c.mu_k) ? std::string() : ", mu_kinetic = " + std::to_string(c.mu_k)) << "}]\n"
    << "[[bodies]]\nname = \"block\"\nmaterial = \"block\"\nboundary_spacing = " << c.s_block << '\n'
    << "velocity = [" << c.v0 << ", 0.0]\n"
    << "rectangle = {min = [0.0, " << y0 << "], max = [" << W << ", " << y0 + H << "]}\n"
    << "[[bodies]]\nname = \"base\"\nmaterial = \"base\"\nfixed = true\nboundary_spacing = " << c.s_base << '\n'
    << "rectangle = {min = [-0.2, -0.02], max = [2.4, 0.0]}\n";
  return o.str();
}

struct Run {
  std::vector<double> t, x, v;
  double wall_s = 0;
  std::vector<std::string> effects;
  nlohmann::json seconds;
};

Run run(const Setup& c) {
  Simulation sim(parse_scene(scene(c), "sliding_block"));
  Run r;
  const double x0 = sim.state().rigid.bodies[0].com.x();
  RunOptions opt;
  opt.probe = [&](const Simulation& sm) {
    const RigidBody& b = sm.state().rigid.bodies[0];
    r.t.push_back(sm.state().t);
    r.x.push_back(b.com.x() - x0);
    r.v.push_back(b.vel.x());
  };
  const auto sum = sim.run(opt);
  r.wall_s = sum["wall_time_s"];
  r.effects = sim.effect_names();
  r.seconds = sim.effect_seconds();
  return r;
}


double at(const Run& r, double t) {  // linear interpolation of x at time t
  for (std::size_t k = 1; k < r.t.size(); ++k)
    if (r.t[k] >= t) return r.x[k - 1] + (r.x[k] - r.x[k - 1]) * (t - r.t[k - 1]) / (r.t[k] - r.t[k - 1]);
  return r.x.back();
}

// x'' = g (sin - mu cos) while sliding (v > 0), by GSL rk8pd (the reference the case asks for;
// for this piecewise-constant force it must agree with a t^2/2 to its tolerance).
double rk8pd_distance(double theta, double T) {
  struct P { double a; } p{g * (std::sin(theta) - mu * std::cos(theta))};
  gsl_odeiv2_system sys{[](double, const double y[], double f[], void* q) -> int {
                          f[0] = y[1];
                          f[1] = static_cast<P*>(q)->a;
                          return GSL_SUCCESS;
                        },
                        nullptr, 2, &p};
  gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-13, 1e-13);
  double y[2] = {0, 0}, t = 0;
  gsl_odeiv2_driver_apply(d, &t, T, y);
  gsl_odeiv2_driver_free(d);
  return y[0];
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  const bool full = res.full();
  gsl_set_error_handler_off();
  const std::string src = "Newton's law with Coulomb friction (derived, README)";
  // The base spacing 0.005/1.618: incommensurate with the block's, so the bottom particles meet
  // the base bumps in every phase (see README: the commensurate choice interlocks).
  const double s_b = 0.005, s_main = s_b / 1.618;
  const double T = 0.5;  // s of sliding measured

  std::vector<double> thetas = {20, 25, 28, 30, 32, 35, 38, 40, 45};
  if (full) thetas = {20, 22, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 38, 40, 42, 45};
  // Both contact models through the same sweep: the paper's particle rows and the surface model
  // (particles against the base's outline). Metric names without a suffix are the particle
  // model's (kept from before the surface model existed, so the audit follows them).
  struct Sweep {
    std::vector<double> x;
    double worst_slide = 0, worst_creep = 0, worst_rk = 0, mu_45 = NAN;
    Run last;
  };
  nlohmann::json table = nlohmann::json::array();
  auto sweep = [&](const std::string& model) {
    Sweep w;
    for (double th_deg : thetas) {
      const double th = th_deg * deg, tn = std::tan(th);
      const bool slides = tn - mu >= 0.1, sticks = tn < mu - 0.05;
      Setup c{th, s_b, s_main, 0, sticks ? 1.1 : T};
      c.model = model;
      const Run r = run(c);
      const double a = g * (std::sin(th) - mu * std::cos(th));
      const double x_an = tn > mu ? 0.5 * a * T * T : 0.0;
      const double x_rk = tn > mu ? rk8pd_distance(th, T) : 0.0;
      const double x_m = at(r, T);
      const double creep = sticks ? std::abs(at(r, 1.1) - at(r, 0.1)) : NAN;
      const double err = x_an > 0 ? std::abs(x_m - x_an) / x_an : NAN;
      if (slides) w.worst_slide = std::max(w.worst_slide, err);
      if (sticks) w.worst_creep = std::max(w.worst_creep, creep);
      if (x_an > 0) w.worst_rk = std::max(w.worst_rk, std::abs(x_rk - x_an) / x_an);
      if (th_deg == 45) w.mu_45 = tn - 2 * x_m / (T * T) / (g * std::cos(th));
      w.x.push_back(x_m);
      table.push_back({{"model", model}, {"theta_deg", th_deg}, {"tan_theta", tn}, {"distance_model_m", x_m},
                       {"distance_analytic_m", x_an}, {"distance_rk8pd_m", x_rk}, {"rel_error", err}, {"creep_m", creep}});
      std::printf("  %s: theta %4.1f (tan %.3f): x(%.1f s) model %.6e, analytic %.6e, err %.3e, creep %.3e (%.1f s)\n",
                  model.c_str(), th_deg, tn, T, x_m, x_an, err, creep, r.wall_s);
      if (th_deg == 45 && model == "surface") {
        std::ofstream tr(res.file("trajectory_45.csv"));
        tr << "t,x_surface,x_analytic\n";
        for (std::size_t k = 0; k < r.t.size(); k += 20) tr << r.t[k] << ',' << r.x[k] << ',' << 0.5 * a * r.t[k] * r.t[k] << '\n';
        res.series("trajectory_45", res.file("trajectory_45.csv"));
      }
      w.last = r;
    }
    return w;
  };
  const Sweep P = sweep("particles"), S = sweep("surface");
  {
    std::ofstream tab(res.file("theta_sweep.csv"));
    tab << "theta_deg,tan_theta,distance_particles,distance_surface,distance_analytic\n";
    for (std::size_t k = 0; k < thetas.size(); ++k) {
      const double th = thetas[k] * deg, tn = std::tan(th);
      tab << thetas[k] << ',' << tn << ',' << P.x[k] << ',' << S.x[k] << ','
          << (tn > mu ? 0.5 * g * (std::sin(th) - mu * std::cos(th)) * T * T : 0.0) << '\n';
    }
  }
  res.series("theta_sweep", res.file("theta_sweep.csv"));
  res.effects(S.last.effects, S.last.seconds);
  res.extra()["theta_sweep"] = table;
  // 2 % and 1e-6 m: the requirements of the case.
  res.add({"max distance rel. error, tan(theta) - mu >= 0.1", P.worst_slide, 0.0, 0.02, "-", src, Check::at_most});
  res.add({"max creep over 1 s, tan(theta) < mu - 0.05", P.worst_creep, 0.0, 1e-6, "m", src, Check::at_most});
  res.add({"max distance rel. error, tan(theta) - mu >= 0.1 [surface]", S.worst_slide, 0.0, 0.02, "-", src, Check::at_most});
  res.add({"max creep over 1 s, tan(theta) < mu - 0.05 [surface]", S.worst_creep, 0.0, 1e-6, "m", src, Check::at_most});
  // The surface model's friction from the 45 deg run: info beside the judged distance error.
  res.add({"apparent friction at 45 deg [surface]", S.mu_45, mu, 0, "-", "45 deg slope, a from x(0.5 s)", Check::info});
  const double worst_rk = std::max(P.worst_rk, S.worst_rk);
  // rk8pd against the closed form: ODE tolerance 1e-13.
  res.add({"reference self-check: rk8pd vs analytic distance", worst_rk, 0.0, 1e-9, "-", "gsl_odeiv2 rk8pd", Check::at_most});

  // Apparent friction the particle surfaces produce, from the acceleration on a 45 deg slope:
  // mu_app = tan(theta) - a / (g cos theta), a = 2 x(T) / T^2, for three base spacings.
  std::ofstream fr(res.file("apparent_friction.csv"));
  fr << "s_base_over_s_block,mu_apparent\n";
  // Incommensurate ratios phi^-1, phi^-2, phi^-3 (phi the golden ratio, the "most irrational" ratio, so no
  // row of the block locks in phase with the base) against the commensurate 1 and 1/2.
  for (double ratio : {1.0, 0.5, 1 / 1.618, 1 / 2.618, 1 / 4.236}) {
    const double th = 45 * deg;
    const Run r = run({th, s_b, s_b * ratio, 0, T});
    const double a = 2 * at(r, T) / (T * T);
    const double mu_app = std::tan(th) - a / (g * std::cos(th));
    fr << ratio << ',' << mu_app << '\n';
    std::printf("  s_base/s_block = %.3f: mu_apparent %.4f (mu %.2f)\n", ratio, mu_app, mu);
    res.add({"apparent friction, s_base/s_block = " + std::to_string(ratio).substr(0, 5), mu_app, mu, 0, "-",
             "45 deg slope, a from x(0.5 s)", Check::info});
  }
  fr.close();
  res.series("apparent_friction", res.file("apparent_friction.csv"));

  // Refinement of both spacings at the fixed ratio 1/1.618 (a GCI for every resolution
  // study). The particle bumps are self-similar in s (amplitude and wavelength both scale with it),
  // so mu_app need not tend to mu as s -> 0; the GCI states whether the sequence converges at all.
  {
    std::vector<double> xs, err, val, wall;
    for (double s : {0.01, 0.005, 0.0025, 0.00125}) {
      const double th = 45 * deg;
      const Run r = run({th, s, s / 1.618, 0, T});
      const double mu_app = std::tan(th) - 2 * at(r, T) / (T * T) / (g * std::cos(th));
      xs.push_back(s);
      val.push_back(mu_app);
      err.push_back(std::abs(mu_app - mu) / mu);
      wall.push_back(r.wall_s);
      std::printf("  spacing study: s_block = %.5f m: mu_apparent %.5f\n", s, mu_app);
      res.add({"spacing study: apparent friction, s_block = " + std::to_string(s * 1e3).substr(0, 4) + " mm", mu_app, mu,
               0, "-", "45 deg slope, s_base = s_block / 1.618", Check::info});
    }
    nlohmann::json study = analysis::study_json(
        {"sliding block: boundary spacing", "s_block [m]", xs, err, wall, "|mu_app - mu| / mu", 0.0},
        analysis::fit_order(xs, err));
    study["value"] = val;
    study["value_label"] = "apparent friction mu_app";
    study["reference_value"] = mu;
    res.extra()["studies"] = nlohmann::json::array({study});
  }

  // Stopping distance on a flat plane from v0 = 0.5 m/s: v0^2 / (2 mu g), both models.
  std::map<std::string, double> stop_error;
  for (const std::string model : {"particles", "surface"}) {
    const double v0 = 0.5, d_ref = v0 * v0 / (2 * mu * g);
    Setup c{0.0, s_b, s_main, v0, 0.3};
    c.model = model;
    const Run r = run(c);
    const double d = r.x.back();
    const std::string tag = model == "surface" ? " [surface]" : "";
    res.add({"stopping distance rel. error" + tag, std::abs(d - d_ref) / d_ref, 0.0, 0.02, "-",
             "v0^2/(2 mu g) (derived); 2 % as for the slide", Check::at_most});
    res.add({"stopping distance" + tag, d, d_ref, 0, "m", src, Check::info});
    res.add({"speed at the end (stopped)" + tag, std::abs(r.v.back()), 0.0, 0, "m/s", "", Check::info});
    stop_error[model] = (d - d_ref) / d_ref;
    std::printf("  %s stop: distance %.6e m (v0^2/2mu g = %.6e), final speed %.2e\n", model.c_str(), d, d_ref, r.v.back());
  }
  // Static and kinetic friction (surface model): mu_s = mu = 0.6, mu_k = 0.45 (kinetic 25 % below
  // static, inside the 10-30 % commonly measured for metal on metal). Held by mu_s where
  // mu_k < tan(theta) < mu_s; sliding at g (sin - mu_k cos) once tan(theta) > mu_s; a push on the
  // flat stops after v0^2 / (2 mu_k g). Tolerances as for the one-coefficient metrics above.
  {
    constexpr double mu_k = 0.45;
    const std::string src_k = "Newton's law with Coulomb friction, static and kinetic (derived, README)";
    double creep = 0, worst = 0;
    for (double tn : {0.50, 0.55}) {  // between mu_k and mu_s - 0.05
      Setup c{std::atan(tn), s_b, s_main, 0, 1.1};
      c.model = "surface";
      c.mu_k = mu_k;
      const Run r = run(c);
      creep = std::max(creep, std::abs(at(r, 1.1) - at(r, 0.1)));
      std::printf("  kinetic: tan %.2f (mu_k %.2f, mu_s %.2f): creep %.3e m\n", tn, mu_k, mu, std::abs(at(r, 1.1) - at(r, 0.1)));
    }
    for (double th_deg : {38.0, 45.0}) {  // tan - mu_s = 0.18, 0.4
      const double th = th_deg * deg;
      Setup c{th, s_b, s_main, 0, T};
      c.model = "surface";
      c.mu_k = mu_k;
      const Run r = run(c);
      // The law's own closed form: static (mu_s) until the slip speed reaches the stick window w
      // (the scenes' default), at t1 = w / a_s, kinetic after. Without the window, g (sin - mu_k cos) T^2/2.
      const double a_s = g * (std::sin(th) - mu * std::cos(th)), a_k = g * (std::sin(th) - mu_k * std::cos(th));
      const double w = kDefaultStickSpeed, t1 = w / a_s;
      const double x_an = 0.5 * a_s * t1 * t1 + w * (T - t1) + 0.5 * a_k * (T - t1) * (T - t1);
      const double err = std::abs(at(r, T) - x_an) / x_an;
      worst = std::max(worst, err);
      std::printf("  kinetic: theta %.0f: x(%.1f s) %.6e, closed form %.6e (without the window %.6e), err %.3e\n", th_deg,
                  T, at(r, T), x_an, 0.5 * a_k * T * T, err);
    }
    const double v0 = 0.5, d_ref = v0 * v0 / (2 * mu_k * g);
    Setup c{0.0, s_b, s_main, v0, 0.3};
    c.model = "surface";
    c.mu_k = mu_k;
    const Run r = run(c);
    const double stop_err = std::abs(r.x.back() - d_ref) / d_ref;
    std::printf("  kinetic stop: %.6e m (v0^2/2 mu_k g = %.6e), err %.3e\n", r.x.back(), d_ref, stop_err);
    res.add({"kinetic: max creep over 1 s, mu_k < tan(theta) < mu_s - 0.05 [surface]", creep, 0.0, 1e-6, "m", src_k, Check::at_most});
    res.add({"kinetic: max distance rel. error, tan(theta) - mu_s >= 0.1 [surface]", worst, 0.0, 0.02, "-", src_k, Check::at_most});
    res.add({"kinetic: stopping distance rel. error [surface]", stop_err, 0.0, 0.02, "-", "v0^2/(2 mu_k g) (derived)", Check::at_most});
    res.extra()["parameters_kinetic"] = {{"mu_static", mu}, {"mu_kinetic", mu_k}, {"stick_speed_m_s", kDefaultStickSpeed}};
  }
  // The contact model review: a row per model (the report's "Contact model review" section).
  {
    auto row = [&](const std::string& model, const Sweep& w) {
      const bool ok = w.worst_slide <= 0.02 && w.worst_creep <= 1e-6 && std::abs(stop_error[model]) <= 0.02;
      return nlohmann::json{{"cells", {model, format_number(100 * w.worst_slide, "%.2f %%"), format_number(w.worst_creep, "%.1e m"),
                                       format_number(w.mu_45, "%.4f"), format_number(100 * stop_error[model], "%+.2f %%")}},
                            {"passed", ok}};
    };
    res.extra()["review"] = nlohmann::json::array(
        {{{"title", "Sliding block (10 x 5 cm, 100 MPa, mu 0.60, base spacing s/1.618)"},
          {"columns", {"model", "max distance error, tan - mu >= 0.1 (< 2 %)", "max creep below threshold (< 1e-6 m)",
                       "apparent friction, 45 deg (0.60)", "stopping distance error, 0.5 m/s (< 2 %)"}},
          {"rows", {row("particles", P), row("surface", S)}}}});
  }
  res.extra()["plots"] = nlohmann::json::array(
      {{{"title", "travelled distance at 0.5 s vs slope"}, {"series", "theta_sweep"}, {"x", "tan_theta"},
        {"y", {"distance_particles", "distance_surface", "distance_analytic"}}, {"xlabel", "tan(theta)"}, {"ylabel", "x [m]"}, {"logx", false}, {"logy", false}},
       {{"title", "trajectory on a 45 deg slope (surface model)"}, {"series", "trajectory_45"}, {"x", "t"}, {"y", {"x_surface", "x_analytic"}},
        {"xlabel", "t [s]"}, {"ylabel", "x [m]"}, {"logx", false}, {"logy", false}}});
  res.extra()["parameters"] = {{"mu", mu}, {"block_m", {W, H}}, {"density", rho}, {"E_Pa", E}, {"nu", nu},
                               {"s_block_m", s_b}, {"s_base_m", s_main}, {"contact_damping_ratio", 0.5}};
  return res.write();
}
