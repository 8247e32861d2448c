// Case V4: Hertz contact (README.md here). Head-on impacts of two discs and of a disc
// on a fixed wall, through the real effects (rigid_bodies + contact.block_block / block_wall):
// force-overlap law at every step, delta_max, t_c, restitution, energy drift, time-step
// convergence against a GSL rk8pd solution, and a block dropped on a base.
#include "analysis/order_fit.hpp"
#include "contact/contact_law.hpp"
#include "contact/particle_contact.hpp"
#include "contact/surface_contact.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_sf_gamma.h>

#include <algorithm>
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

constexpr double D = 0.01, rho = 2000, E = 1e7, nu = 0.3;  // disc diameter (m), material

std::string header(const std::string& effects, double zeta, double dt, double end, bool gravity,
                   const std::string& model = "particles", double dt_factor = 0.2) {
  std::ostringstream o;
  o.precision(17);
  o << "effects = [" << effects << "]\n[domain]\nmin = [-1.0, -1.0]\nmax = [1.0, 1.0]\n[time]\nend = " << end << '\n';
  if (dt > 0) o << "dt = " << dt << '\n';
  o << "[output]\nvtk = false\n";
  if (gravity) o << "[gravity]\nacceleration = [0.0, -9.81]\n";
  o << "[[materials]]\nname = \"disc\"\ndensity = " << rho << "\nyoung_modulus = " << E << "\npoisson_ratio = " << nu
    << "\n[contact]\ndamping_ratio = " << zeta << "\nmodel = \"" << model << "\"\ndt_factor = " << dt_factor << "\n";
  return o.str();
}

// Two equal discs approaching at v0 (relative), 0.1 D apart; or one disc onto a fixed wall whose
// particles are D apart, so only the one under the disc can touch (sqrt((D - delta)^2 + D^2) > D).
std::string impact_scene(bool wall, double v0, double zeta, double dt, double end, const std::string& model,
                         double dt_factor) {
  std::ostringstream o;
  o.precision(17);
  const double gap = 0.1 * D;
  if (!wall) {
    o << header("\"rigid_bodies\", \"contact.block_block\"", zeta, dt, end, false, model, dt_factor)
      << "[[bodies]]\nname = \"left\"\nmaterial = \"disc\"\nvelocity = [" << 0.5 * v0 << ", 0.0]\n"
      << "disc = {centre = [0.0, 0.0], diameter = " << D << "}\n"
      << "[[bodies]]\nname = \"right\"\nmaterial = \"disc\"\nvelocity = [" << -0.5 * v0 << ", 0.0]\n"
      << "disc = {centre = [" << D + gap << ", 0.0], diameter = " << D << "}\n";
  } else {
    o << header("\"rigid_bodies\", \"contact.block_wall\"", zeta, dt, end, false, model, dt_factor)
      << "[[bodies]]\nname = \"disc\"\nmaterial = \"disc\"\nvelocity = [0.0, " << -v0 << "]\n"
      << "disc = {centre = [0.0, " << 0.5 * D + gap << "], diameter = " << D << "}\n"
      << "[[bodies]]\nname = \"wall\"\nmaterial = \"disc\"\nfixed = true\nboundary_spacing = " << D << '\n'
      << "rectangle = {min = [" << -5.5 * D << ", " << -2 * D << "], max = [" << 5.5 * D << ", 0.0]}\n";  // a row particle at x = 0
  }
  return o.str();
}

struct Law {
  double K, m_eff;
};

// Surface model: two discs meet as in the particle model; a disc meets the wall's outline, a disc
// of diameter D on a flat (h* = D, contact/contact_law.hpp: surface_law).
Law law_of(bool wall, const std::string& model = "particles") {
  Material m;
  m.young = E;
  m.poisson = nu;
  ContactSide a = material_side(m), b = material_side(m);
  a.spacing = b.spacing = D;
  const double mass = rho * std::numbers::pi * D * D / 4;
  a.mass = mass;
  b.mass = wall ? INFINITY : mass;
  const PairLaw l = wall && model == "surface" ? surface_law(a, b) : pair_law(a, b);
  return {l.K, l.m_eff};
}

// Reference: m* x'' = -max(0, K x^1.5 + c(x) x') with c = 2 zeta sqrt(m* 1.5 K sqrt(x)), x(0) = 0,
// x'(0) = v0, by GSL rk8pd at 1e-13 tolerances; peak (x' = 0) and end (x = 0) by bisection.
struct Reference {
  double delta_max, t_c, restitution;
};

struct OdeParams {
  double K, m, zeta;
};

int rhs(double, const double y[], double f[], void* p) {
  const auto* q = static_cast<const OdeParams*>(p);
  const double x = std::max(y[0], 0.0);
  const double c = 2 * q->zeta * std::sqrt(q->m * 1.5 * q->K * std::sqrt(x));
  f[0] = y[1];
  f[1] = -std::max(0.0, q->K * x * std::sqrt(x) + c * y[1]) / q->m;
  return GSL_SUCCESS;
}

Reference reference(const Law& law, double v0, double zeta) {
  OdeParams p{law.K, law.m_eff, zeta};
  gsl_odeiv2_system sys{rhs, nullptr, 2, &p};
  auto state_at = [&](double t) {
    gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-9, 1e-13, 1e-13);
    double y[2] = {0.0, v0}, t0 = 0;
    gsl_odeiv2_driver_apply(d, &t0, t, y);
    gsl_odeiv2_driver_free(d);
    return std::pair{y[0], y[1]};
  };
  const double dm0 = std::pow(5 * law.m_eff * v0 * v0 / (4 * law.K), 0.4);
  const double T = 4 * dm0 / v0;  // beyond the contact
  auto bisect = [&](double lo, double hi, auto sign) {
    for (int k = 0; k < 80; ++k) {
      const double mid = 0.5 * (lo + hi);
      (sign(state_at(mid)) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  // Scan for the sign changes of x' and of x on a grid, then bisect.
  const int n = 400;
  double t_peak = 0, t_end = 0;
  for (int k = 1; k <= n && t_end == 0; ++k) {
    const double ta = T * (k - 1) / n, tb = T * k / n;
    if (t_peak == 0 && state_at(tb).second < 0) t_peak = bisect(ta, tb, [](auto s) { return s.second; });
    if (t_peak > 0 && state_at(tb).first < 0) t_end = bisect(ta, tb, [](auto s) { return s.first; });
  }
  return {state_at(t_peak).first, t_end, -state_at(t_end).second / v0};
}

struct Impact {
  double delta_max = 0, t_c = 0, restitution = 0, max_law_error = 0, energy_drift = 0, energy_final = 0;
  double dt_in_contact = 0;  // the smallest step taken while in contact
  double wall_s = 0;
  std::size_t steps = 0;
  std::vector<double> t, delta, force;  // the force-overlap series
};

// Runs one impact; the overlap is (h_a + h_i)/2 - d from the bodies' positions and the force is
// the contact force on the (first) disc, so the law is checked on what the effect really did.
// dt = 0: the adaptive step, dt_factor sqrt(m*/k) (contact/particle_contact.hpp).
Impact run_impact(bool wall, double v0, double zeta, double dt, bool keep_series, const std::string& model = "particles",
                  double dt_factor = 0.2) {
  const Law law = law_of(wall, model);
  const Reference guess = reference(law, v0, 0.0);
  const double end = (0.1 * D / v0 + 2 * guess.t_c) * (zeta > 0 ? 1.5 : 1.2);
  Simulation sim(parse_scene(impact_scene(wall, v0, zeta, dt, end, model, dt_factor), "hertz_contact"));
  Impact r;
  const double e0 = sim.kinetic_energy();
  double t_in = NAN, t_out = NAN, prev_t = sim.state().t, prev_delta = -1;
  auto overlap = [&](const State& s) {
    const auto& b = s.rigid.bodies;
    // The wall's particle row sits D/2 below its outline (y = 0): contact when the disc's surface
    // meets the outline, overlap D/2 - y.
    return wall ? 0.5 * D - b[0].com.y() : D - (b[1].com - b[0].com).norm();
  };
  prev_delta = overlap(sim.state());
  RunOptions opt;
  opt.probe = [&](const Simulation& sm) {
    const State& s = sm.state();
    const double delta = overlap(s);
    const double F = s.rigid.bodies[0].force_fast.norm();
    const double law_F = delta > 0 ? law.K * std::pow(delta, 1.5) : 0.0;
    if (zeta == 0) r.max_law_error = std::max(r.max_law_error, std::abs(F - law_F));
    r.delta_max = std::max(r.delta_max, delta);
    // Linear interpolation of the zero crossings: delta is linear in t there (speed ~ v0), O(dt^2).
    if (prev_delta <= 0 && delta > 0) t_in = prev_t + (s.t - prev_t) * (-prev_delta) / (delta - prev_delta);
    if (prev_delta > 0 && delta <= 0) t_out = prev_t + (s.t - prev_t) * prev_delta / (prev_delta - delta);
    if (delta > 0) r.dt_in_contact = r.dt_in_contact > 0 ? std::min(r.dt_in_contact, s.t - prev_t) : s.t - prev_t;
    const Effect* contact = sm.find_effect<ParticleContact>();
    if (!contact) contact = sm.find_effect<SurfaceContact>();
    const double e = sm.kinetic_energy() + contact->potential_energy(s);
    r.energy_drift = std::max(r.energy_drift, std::abs(e - e0) / e0);
    if (keep_series) {
      r.t.push_back(s.t);
      r.delta.push_back(delta);
      r.force.push_back(F);
    }
    prev_t = s.t;
    prev_delta = delta;
  };
  const auto sum = sim.run(opt);
  r.wall_s = sum["wall_time_s"];
  r.steps = sum["steps"];
  r.t_c = t_out - t_in;
  const auto& b = sim.state().rigid.bodies;
  r.restitution = wall ? b[0].vel.y() / v0 : (b[1].vel.x() - b[0].vel.x()) / v0;
  r.energy_final = (sim.kinetic_energy() - e0) / e0;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  gsl_set_error_handler_off();
  const std::string src = "energy balance of m* x'' = -K x^1.5 (derived, README)";

  // The t_c constant: t_c = 2 (delta_max / v0) int_0^1 (1 - x^(5/2))^(-1/2) dx. The integral is
  // (2/5) B(2/5, 1/2) (substitute u = x^(5/2)); by GSL QAWS with the (1 - x)^(-1/2) end weight.
  double integral = 0, abserr = 0;
  {
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(200);
    gsl_integration_qaws_table* tab = gsl_integration_qaws_table_alloc(0.0, -0.5, 0, 0);
    gsl_function f;
    f.function = [](double x, void*) { return std::sqrt((1 - x) / (1 - std::pow(x, 2.5))); };
    f.params = nullptr;
    // at x -> 1 the quotient tends to 1/2.5: evaluate just below 1 to keep it finite
    gsl_function g;
    g.function = [](double x, void* p) {
      const auto* ff = static_cast<gsl_function*>(p);
      return x >= 1 - 1e-12 ? std::sqrt(1 / 2.5) : ff->function(x, nullptr);
    };
    g.params = &f;
    gsl_integration_qaws(&g, 0.0, 1.0, tab, 1e-14, 1e-13, 200, w, &integral, &abserr);
    gsl_integration_qaws_table_free(tab);
    gsl_integration_workspace_free(w);
  }
  const double tc_const = 2 * integral, tc_beta = 2 * 0.4 * gsl_sf_beta(0.4, 0.5);
  std::printf("  t_c constant: QAWS %.12f, 0.8 B(2/5, 1/2) %.12f\n", tc_const, tc_beta);
  // The often quoted 2.9432 is the value truncated (not rounded) to 4 decimals: |error| < 1e-4.
  res.add({"reference self-check: t_c constant 2 int (1-x^2.5)^-1/2 (QAWS)", tc_const, 2.9432, 1e-4, "-",
           "the quoted constant, truncated to 4 decimals", Check::absolute});
  res.add({"reference self-check: t_c constant, QAWS vs 0.8 B(2/5,1/2)", tc_const - tc_beta, 0.0, 1e-10, "-",
           "gsl_sf_beta; quadrature tolerance 1e-13", Check::absolute});

  // Undamped impacts at a dt of t_c/200 (leapfrog error ~ (dt/t_c)^2 ~ 2.5e-5 relative).
  const double v0 = 1.0;
  // The contact model review: per model, disc-disc and disc-wall delta_max error and restitution.
  std::map<std::string, std::vector<std::string>> review;
  std::map<std::string, bool> review_ok;
  auto review_add = [&](const std::string& model, double err_d, double err_t, double e) {
    char b[96];
    std::snprintf(b, sizeof b, "%.1e / %.1e / %.7f", err_d, err_t, e);
    auto& cells = review[model];
    if (cells.empty()) cells.push_back(model);
    cells.push_back(b);
    const bool ok = err_d <= 1e-3 && err_t <= 1e-3 && std::abs(e - 1) <= 1e-3;
    review_ok[model] = (review_ok.count(model) ? review_ok[model] : true) && ok;
  };
  // The judged metrics of an undamped impact, the same for both contact models (each against its own law).
  auto add_undamped_impact = [&](const std::string& tag, const Impact& r, double dmax, double tc, double Fmax) {
    // The force the effect applied is the law at the step's overlap: round-off of ~1e-12 Fmax.
    res.add({tag + ": max |F - K delta^1.5| / F_max", r.max_law_error / Fmax, 0.0, 1e-9, "-",
             "eq. 19-20 with the 2D convention", Check::at_most});
    // Sampling a peak at dt = t_c/200 misses it by ~(pi dt/t_c)^2/8 ~ 3e-5; 1e-3 is the case's requirement.
    res.add({tag + ": delta_max rel. error", std::abs(r.delta_max - dmax) / dmax, 0.0, 1e-3, "-", src, Check::at_most});
    res.add({tag + ": t_c rel. error", std::abs(r.t_c - tc) / tc, 0.0, 1e-3, "-", src, Check::at_most});
    // 1e-3: the case's requirement (Project Chrono's contact tests use the same).
    res.add({tag + ": restitution (damping off)", r.restitution, 1.0, 1e-3, "-", "energy conservation", Check::absolute});
  };
  for (bool wall : {false, true}) {
    const std::string tag = wall ? "disc-wall" : "disc-disc";
    const Law law = law_of(wall);
    const double dmax = std::pow(5 * law.m_eff * v0 * v0 / (4 * law.K), 0.4), tc = tc_const * dmax / v0;
    const Impact r = run_impact(wall, v0, 0.0, tc / 200, true);
    const double Fmax = law.K * std::pow(dmax, 1.5);
    add_undamped_impact(tag, r, dmax, tc, Fmax);
    res.add({tag + ": max |E - E0|/E0 during impact", r.energy_drift, 0.0, 1e-3, "-",
             "leapfrog: bounded O((dt/t_c)^2) energy error", Check::at_most});
    res.add({tag + ": (E_end - E0)/E0 after impact", r.energy_final, NAN, 0, "-", "", Check::info});
    res.add({tag + ": delta_max", r.delta_max, dmax, 0, "m", src, Check::info});
    res.add({tag + ": t_c", r.t_c, tc, 0, "s", src, Check::info});
    std::printf("  %s: delta_max %.6e (exact %.6e), t_c %.6e (exact %.6e), e %.7f, law err %.2e, energy drift %.2e\n",
                tag.c_str(), r.delta_max, dmax, r.t_c, tc, r.restitution, r.max_law_error / Fmax, r.energy_drift);
    review_add("particles", std::abs(r.delta_max - dmax) / dmax, std::abs(r.t_c - tc) / tc, r.restitution);
    const std::string csv = res.file("force_overlap_" + tag + ".csv");
    std::ofstream o(csv);
    o << "t,delta,force,law\n";
    for (std::size_t k = 0; k < r.t.size(); ++k)
      o << r.t[k] << ',' << r.delta[k] << ',' << r.force[k] << ','
        << (r.delta[k] > 0 ? law.K * std::pow(r.delta[k], 1.5) : 0.0) << '\n';
    res.series("force_overlap_" + tag, csv);
  }

  // The surface model on the same impacts (its disc-wall law is a disc on a flat, h* = D): the
  // same requirements against its own law.
  for (bool wall : {false, true}) {
    const std::string tag = std::string(wall ? "disc-wall" : "disc-disc") + " [surface]";
    const Law law = law_of(wall, "surface");
    const double dmax = std::pow(5 * law.m_eff * v0 * v0 / (4 * law.K), 0.4), tc = tc_const * dmax / v0;
    const Impact r = run_impact(wall, v0, 0.0, tc / 200, false, "surface");
    const double Fmax = law.K * std::pow(dmax, 1.5);
    add_undamped_impact(tag, r, dmax, tc, Fmax);
    std::printf("  %s: delta_max %.6e (exact %.6e), t_c %.6e (exact %.6e), e %.7f, law err %.2e\n", tag.c_str(),
                r.delta_max, dmax, r.t_c, tc, r.restitution, r.max_law_error / Fmax);
    review_add("surface", std::abs(r.delta_max - dmax) / dmax, std::abs(r.t_c - tc) / tc, r.restitution);
  }
  {
    nlohmann::json rows = nlohmann::json::array();
    for (const std::string m : {"particles", "surface"}) rows.push_back({{"cells", review[m]}, {"passed", review_ok[m]}});
    res.extra()["review"] = nlohmann::json::array(
        {{{"title", "Hertz impact of discs (undamped, v0 = 1 m/s, dt = t_c/200; the surface model's disc-wall law is a disc on a flat)"},
          {"columns", {"model", "disc-disc: delta_max error / t_c error / restitution (1e-3, 1e-3, 1 +- 1e-3)",
                       "disc-wall: delta_max error / t_c error / restitution"}},
          {"rows", rows}}});
  }

  // Time-step convergence (disc-disc, undamped) against rk8pd.
  {
    const Law law = law_of(false);
    const Reference ref = reference(law, v0, 0.0);
    const double tc = ref.t_c;
    res.add({"reference self-check: rk8pd t_c vs closed form", std::abs(ref.t_c - tc_const * ref.delta_max / v0) / ref.t_c, 0.0, 1e-9, "-",
             "two routes to one number: ODE tolerance 1e-13", Check::at_most});
    std::vector<double> dts, e_d, e_t, wall_s;
    std::ofstream o(res.file("dt_convergence.csv"));
    o << "dt,steps_per_tc,delta_max_err,t_c_err,restitution\n";
    for (int n : {20, 40, 80, 160, 320, 640}) {
      const double dt = tc / n;
      const Impact r = run_impact(false, v0, 0.0, dt, false);
      dts.push_back(dt);
      e_d.push_back(std::abs(r.delta_max - ref.delta_max) / ref.delta_max);
      e_t.push_back(std::abs(r.t_c - ref.t_c) / ref.t_c);
      wall_s.push_back(r.wall_s);
      o << dt << ',' << n << ',' << e_d.back() << ',' << e_t.back() << ',' << r.restitution << '\n';
      std::printf("  dt = t_c/%d: delta_max err %.3e, t_c err %.3e, e %.8f\n", n, e_d.back(), e_t.back(), r.restitution);
    }
    o.close();
    res.series("dt_convergence", res.file("dt_convergence.csv"));
    const auto fd = analysis::fit_order(dts, e_d, 4), ft = analysis::fit_order(dts, e_t, 4);
    // Leapfrog is second order; the force's delta^0.5 derivative at touch-down costs nothing at
    // the peak. 1.8: second order with room for the fit's scatter over 4 levels.
    res.add({"observed order in dt, delta_max", fd.order, 2.0, 1.8, "-", "fit_order, 4 finest levels", Check::at_least});
    res.add({"observed order in dt, t_c", ft.order, 2.0, 1.8, "-", "fit_order, 4 finest levels", Check::at_least});
    res.extra()["studies"] = nlohmann::json::array(
        {analysis::study_json({"Hertz impact: delta_max vs dt", "dt [s]", dts, e_d, wall_s, "rel. error of delta_max", 2.0}, fd),
         analysis::study_json({"Hertz impact: t_c vs dt", "dt [s]", dts, e_t, wall_s, "rel. error of t_c", 2.0}, ft)});
  }

  // Damped: restitution vs damping ratio (v0 = 1) and vs impact speed (zeta = 0.2), against rk8pd
  // of the same law. This dashpot (c ~ delta^(1/4)) makes the equation scale-free in v0 (Tsuji et
  // al. 1992), so e must not depend on the speed.
  {
    const Law law = law_of(false);
    std::ofstream o(res.file("restitution.csv"));
    o << "zeta,v0,restitution,reference\n";
    double worst = 0;
    for (double zeta : {0.05, 0.1, 0.2, 0.4}) {
      const Reference ref = reference(law, v0, zeta);
      const Impact r = run_impact(false, v0, zeta, ref.t_c / 400, false);
      worst = std::max(worst, std::abs(r.restitution - ref.restitution));
      o << zeta << ',' << v0 << ',' << r.restitution << ',' << ref.restitution << '\n';
      res.add({"restitution, zeta = " + std::to_string(zeta).substr(0, 4), r.restitution, ref.restitution, 0, "-", "rk8pd", Check::info});
    }
    double emin = 1, emax = 0;
    for (double v : {0.1, 0.3, 1.0, 3.0}) {
      const Reference ref = reference(law, v, 0.2);
      const Impact r = run_impact(false, v, 0.2, ref.t_c / 400, false);
      worst = std::max(worst, std::abs(r.restitution - ref.restitution));
      emin = std::min(emin, r.restitution);
      emax = std::max(emax, r.restitution);
      o << 0.2 << ',' << v << ',' << r.restitution << ',' << ref.restitution << '\n';
      res.add({"restitution, zeta = 0.2, v0 = " + std::to_string(v).substr(0, 3), r.restitution, ref.restitution, 0, "-", "rk8pd", Check::info});
    }
    o.close();
    res.series("restitution", res.file("restitution.csv"));
    // dt = t_c/400: the undamped errors above are ~1e-5 at this step; 1e-3 as for e = 1.
    res.add({"damped restitution: max |e - e_rk8pd|", worst, 0.0, 1e-3, "-", "rk8pd of the same law", Check::at_most});
    res.add({"damped restitution spread over v0 = 0.1..3 m/s", emax - emin, 0.0, 1e-3, "-",
             "scale invariance of the law (derived)", Check::at_most});
  }

  // Restitution at the adaptive step a scene gets (dt = dt_factor sqrt(m*/k), k at the largest
  // overlap of the last step), over v0 = 0.1..5 m/s, zeta = 0.2, for dt_factor 0.2 (the default)
  // down to 0.005: the spread with speed, and its cost in steps per contact. Reported, not judged:
  // the requirement (spread < 1e-3) holds at the fixed step t_c/400 above.
  {
    const Law law = law_of(false);
    std::ofstream o(res.file("restitution_adaptive.csv"));
    o << "dt_factor,v0,restitution,reference,steps_per_contact\n";
    nlohmann::json adaptive_rows = nlohmann::json::array();
    nlohmann::json rows = nlohmann::json::array();
    for (double f : {0.2, 0.1, 0.05, 0.02, 0.01, 0.005}) {
      double emin = 1, emax = 0, steps = 0;
      for (double v : {0.1, 0.3, 1.0, 3.0, 5.0}) {
        const Reference ref = reference(law, v, 0.2);
        const Impact r = run_impact(false, v, 0.2, 0.0, false, "particles", f);
        const double per_contact = r.t_c / r.dt_in_contact;
        emin = std::min(emin, r.restitution);
        emax = std::max(emax, r.restitution);
        steps = std::max(steps, per_contact);
        o << f << ',' << v << ',' << r.restitution << ',' << ref.restitution << ',' << per_contact << '\n';
      }
      const std::string tag = "dt_factor " + std::to_string(f).substr(0, 5);
      char cell[96];
      std::snprintf(cell, sizeof cell, "%.2e", emax - emin);
      adaptive_rows.push_back({{"cells", {tag.substr(10), cell, std::to_string(static_cast<int>(std::lround(steps)))}}});
      res.add({"restitution spread over v0 = 0.1..5 m/s, " + tag, emax - emin, NAN, 0, "-", "adaptive step", Check::info});
      res.add({"steps per contact, " + tag, steps, NAN, 0, "-", "t_c / dt", Check::info});
      std::printf("  adaptive step, %s: restitution %.5f..%.5f (spread %.2e), %.0f steps per contact\n", tag.c_str(), emin,
                  emax, emax - emin, steps);
    }
    res.series("restitution_adaptive", res.file("restitution_adaptive.csv"));
    res.extra()["review"].push_back(
        {{"title", "Damped restitution (zeta 0.2) over v0 = 0.1-5 m/s at the adaptive step: spread against dt_factor (either model: disc-disc)"},
         {"columns", {"dt_factor", "restitution spread over v0", "steps per contact"}},
         {"rows", adaptive_rows}});
  }

  // A block dropped on a fixed base under gravity, damping ratio 0.2: rebound and rest.
  {
    const double s = 0.002, zeta = 0.2;
    std::ostringstream sc;
    sc.precision(17);
    sc << header("\"gravity\", \"rigid_bodies\", \"contact.block_wall\"", zeta, 0, 0.6, true)
       << "[[bodies]]\nname = \"block\"\nmaterial = \"disc\"\nboundary_spacing = " << s
       << "\nrectangle = {min = [-0.02, 0.005], max = [0.02, 0.025]}\n"
       << "[[bodies]]\nname = \"base\"\nmaterial = \"disc\"\nfixed = true\nboundary_spacing = " << s
       << "\nrectangle = {min = [-0.101, -0.02], max = [0.101, 0.0]}\n";
    Simulation sim(parse_scene(sc.str(), "block_drop"));
    const RigidBody& blk = sim.state().rigid.bodies[0];
    // Rows inset by s/2, the base's row offset by s/2 from the block's (x = -0.1 + k s against
    // -0.019 + k s): each bottom particle seats between two base particles, the stable rest of a
    // row on a row (a row on the crests is an unstable equilibrium that round-off tips over). The
    // pair normals are then 30 deg off vertical and the com sits (1 - cos 30) s below the height
    // at which the outlines touch, 0.01 m.
    const double cos30 = std::sqrt(3.0) / 2.0;
    const double y_touch = 0.01 - (1.0 - cos30) * s;
    std::ofstream o(res.file("block_drop.csv"));
    o << "t,y,vy,contact_force\n";
    double rebound_apex = -1, v_impact = 0, prev_vy = 0;
    bool left = false;
    RunOptions opt;
    opt.probe = [&](const Simulation& sm) {
      const RigidBody& b = sm.state().rigid.bodies[0];
      const double fc = b.force_fast.y() + b.mass * 9.81;  // contact part of the force
      if (sm.state().step % 20 == 0) o << sm.state().t << ',' << b.com.y() << ',' << b.vel.y() << ',' << fc << '\n';
      if (v_impact == 0 && fc > 0) v_impact = -prev_vy;
      if (v_impact > 0 && !left && fc == 0) left = true;
      if (left && rebound_apex < 0 && prev_vy > 0 && b.vel.y() <= 0) rebound_apex = b.com.y() - y_touch;
      prev_vy = b.vel.y();
    };
    const auto sum = sim.run(opt);
    o.close();
    res.series("block_drop", res.file("block_drop.csv"));
    const Law law = law_of(true);  // same material and spacing s: scale K to h* = s/2
    const double K = law.K * std::sqrt(D / 2) / std::sqrt(s / 2);
    const double pairs = 2 * (0.04 / s);  // 20 bottom particles (inset edge 0.038 in steps of s), two base particles each
    const double delta_rest = std::pow(blk.mass * 9.81 / (pairs * K * cos30), 2.0 / 3.0);
    const double delta_end = (y_touch - blk.com.y()) * cos30;  // overlap along the slanted pair normal
    // At rest the bottom row carries the weight: the overlap matches the static law; 1 % covers the
    // residual motion left after 0.6 s (damping ratio 0.2).
    res.add({"block drop: rest overlap / static prediction", delta_end / delta_rest, 1.0, 0.01, "-",
             "2n K delta^1.5 cos 30 = M g (derived)", Check::absolute});
    res.add({"block drop: final speed", blk.vel.norm(), 0.0, 0, "m/s", "", Check::info});
    res.add({"block drop: impact speed", v_impact, std::sqrt(2 * 9.81 * 0.005), 0, "m/s", "free fall 5 mm", Check::info});
    res.add({"block drop: first rebound height", rebound_apex, NAN, 0, "m", "", Check::info});
    res.add({"block drop: rotation at rest (symmetric drop)", std::abs(blk.angle), 0.0, 0, "rad", "", Check::info});
    res.effects(sim.effect_names(), sim.effect_seconds());
    std::printf("  block drop: impact %.4f m/s, rebound %.3e m, rest overlap %.4e (static %.4e), v_end %.2e, %zu steps\n",
                v_impact, rebound_apex, delta_end, delta_rest, blk.vel.norm(), static_cast<std::size_t>(sum["steps"]));
  }

  res.extra()["plots"] = nlohmann::json::array(
      {{{"title", "force-overlap, disc-disc (undamped)"}, {"series", "force_overlap_disc-disc"}, {"x", "delta"},
        {"y", {"force", "law"}}, {"xlabel", "overlap [m]"}, {"ylabel", "F [N/m]"}, {"logx", false}, {"logy", false}},
       {{"title", "force-overlap, disc-wall (undamped)"}, {"series", "force_overlap_disc-wall"}, {"x", "delta"},
        {"y", {"force", "law"}}, {"xlabel", "overlap [m]"}, {"ylabel", "F [N/m]"}, {"logx", false}, {"logy", false}},
       {{"title", "time-step convergence vs rk8pd"}, {"series", "dt_convergence"}, {"x", "dt"},
        {"y", {"delta_max_err", "t_c_err"}}, {"xlabel", "dt [s]"}, {"ylabel", "rel. error"}, {"logx", true}, {"logy", true}},
       {{"title", "block dropped on the base"}, {"series", "block_drop"}, {"x", "t"}, {"y", {"y"}},
        {"xlabel", "t [s]"}, {"ylabel", "com height [m]"}, {"logx", false}, {"logy", false}}});
  res.extra()["parameters"] = {{"disc_diameter_m", D}, {"density", rho}, {"E_Pa", E}, {"nu", nu}, {"v0_m_per_s", v0}};
  return res.write();
}
