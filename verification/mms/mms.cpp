// Case V1 (README.md here): order of accuracy by manufactured solutions. Three studies through the
// solver's own code (mms_study.hpp): the SPH operators on periodic lattices, the full solver on the
// manufactured shear wave, and the leapfrog's order in dt. Derivations and error measures: README.md.
#include "mms_study.hpp"

#include "analysis/order_fit.hpp"
#include "io/results.hpp"
#include "reference_kernel.hpp"

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using namespace sph;
namespace an = sph::analysis;

namespace {

// Adds the metrics and the study of one error series: the total error with its saturation (shown,
// not judged: the total error of uncorrected SPH at fixed h/dx must stop at the lattice limit), and
// the order of the distance to the predicted limit over the three finest levels (judged).
nlohmann::json judge(CaseResults& res, const std::string& what, const std::vector<double>& dx,
                     const std::vector<double>& total, const std::vector<double>& to_limit,
                     const std::vector<double>& wall) {
  const auto sat = an::fit_order_before_saturation(dx, total, {2.0, 0.3});
  std::size_t sat_n = 0;
  if (sat.saturated) sat_n = static_cast<std::size_t>(std::lround(1.0 / sat.h[sat.kept]));
  res.add({what + ": total error saturates at N", static_cast<double>(sat_n), NAN, 0, "-",
           "fit_order_before_saturation (0: not saturated)", Check::info});
  if (sat.fit) {
    res.add({what + ": order of the total error before saturation", sat.fit->order, 2.0, 0, "-",
             "least squares, levels before saturation", Check::info});
  }
  const auto fit = an::fit_order(dx, to_limit, 3);
  // 1.5: the case's requirement (README) (expected 2, the kernel's smoothing error O(h^2), Quinlan et al. 2006).
  res.add({what + ": order of |error - lattice limit|, 3 finest", fit.order, 2.0, 1.5, "-",
           "Quinlan et al. 2006: O(h^2) to the limit", Check::at_least});
  res.add({what + ": that order's std. error", fit.order_stderr, NAN, 0, "-", "gsl_fit_linear", Check::info});
  return nlohmann::json::array(
      {an::study_json({what + " (total error)", "dx [m]", dx, total, wall, "relative error", 2.0},
                      sat.fit ? *sat.fit : an::fit_order(dx, total)),
       an::study_json({what + " (distance to the lattice limit)", "dx [m]", dx, to_limit, wall,
                       "|signed error - predicted limit|", 2.0},
                      fit)});
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  const bool full = res.full();
  const std::string path = std::string(SPH_CASE_DIR) + "/mms.toml";
  const Scene base = load_scene(path);
  // From the case's own statement of the kernel (reference_kernel.hpp), not the solver's, so a wrong
  // kernel constant in the solver moves the measured limits and not the predicted one.
  const double m1 = reference::lattice_first_moment(base.h_over_dx);
  res.add({"lattice first moment m1 - 1 (predicted limit of the operators)", m1 - 1, NAN, 0, "-",
           "lattice sum of the Monaghan & Lattanzio kernel (verification/common/reference_kernel.hpp)", Check::info});
  std::vector<int> levels = {8, 16, 32, 64, 128};
  if (full) levels.push_back(256);
  nlohmann::json studies = nlohmann::json::array();

  // 1. Operators: every operator maps the fields to (m1 + O(h^2)) times the exact value.
  {
    std::vector<mms::OperatorLevel> ops;
    std::ofstream csv(res.file("operators.csv"));
    csv << "N,dx,wall_s,grad_l2,grad_signed,strain_l2,strain_signed,spin_l2,spin_signed,div_l2,div_signed,max_residual\n";
    double max_residual = 0;
    for (int n : levels) {
      ops.push_back(mms::operator_level(path, n));
      const auto& L = ops.back();
      const double r = std::max({L.gradient.residual, L.strain_rate.residual, L.spin.residual, L.divergence.residual});
      max_residual = std::max(max_residual, r);
      csv << n << ',' << L.dx << ',' << L.wall << ',' << L.gradient.l2 << ',' << L.gradient.signed_error << ','
          << L.strain_rate.l2 << ',' << L.strain_rate.signed_error << ',' << L.spin.l2 << ',' << L.spin.signed_error
          << ',' << L.divergence.l2 << ',' << L.divergence.signed_error << ',' << r << '\n';
      std::printf("  operators N=%4d: signed error grad %+.4e strain %+.4e spin %+.4e div %+.4e, residual %.1e, %.2f s\n",
                  n, L.gradient.signed_error, L.strain_rate.signed_error, L.spin.signed_error,
                  L.divergence.signed_error, r, L.wall);
    }
    res.series("operators", res.file("operators.csv"));
    // Round-off of sums of ~30 terms of O(1) over up to 65k particles: 1e-10 is far above it (measured
    // ~1e-14) and far below any structural defect (a seam error of the ghosts is O(1) at the seam).
    res.add({"operators: max residual off the single-mode structure", max_residual, 0.0, 1e-10, "-",
             "Fourier structure on a periodic lattice", Check::at_most});
    using Pick = std::function<const mms::FieldError&(const mms::OperatorLevel&)>;
    const std::vector<std::pair<std::string, Pick>> which = {
        {"SPH gradient of a scalar", [](const auto& L) -> const mms::FieldError& { return L.gradient; }},
        {"strain rate", [](const auto& L) -> const mms::FieldError& { return L.strain_rate; }},
        {"spin", [](const auto& L) -> const mms::FieldError& { return L.spin; }},
        {"stress divergence (eq. 2)", [](const auto& L) -> const mms::FieldError& { return L.divergence; }}};
    for (const auto& [what, pick] : which) {
      std::vector<double> dx, total, to_limit, wall;
      for (const auto& L : ops) {
        dx.push_back(L.dx);
        total.push_back(pick(L).l2);
        to_limit.push_back(std::abs(pick(L).signed_error - (m1 - 1)));
        wall.push_back(L.wall);
      }
      for (auto& s : judge(res, what, dx, total, to_limit, wall)) studies.push_back(s);
      // Richardson extrapolation (order 2) of the signed error from the two finest levels must give the
      // lattice limit m1 - 1: the h^4 remainder is < 1 % of it at 64/128 (measured), so 5 % is sharp.
      const double e1 = pick(ops.back()).signed_error, e2 = pick(ops[ops.size() - 2]).signed_error;
      res.add({what + ": extrapolated limit / (m1 - 1)", (e1 + (e1 - e2) / 3.0) / (m1 - 1), 1.0, 0.05, "-",
               "lattice first moment", Check::absolute});
    }
  }

  // 2. Full solver.
  {
    std::vector<mms::SolverLevel> lv;
    for (int n : levels) {
      lv.push_back(mms::solver_level(path, n));
      const auto& L = lv.back();
      std::printf("  solver N=%4d: %6zu particles %5zu steps  v: L2 %.3e Linf %.3e signed %+.4e | "
                  "sigma: L2 %.3e Linf %.3e signed %+.4e | %.2f s\n",
                  n, L.particles, L.steps, L.velocity.l2, L.velocity.linf, L.velocity.signed_error, L.stress.l2,
                  L.stress.linf, L.stress.signed_error, L.wall);
    }
    res.effects(lv.back().effects, lv.back().seconds);
    Simulation probe(mms::level_scene(path, 8));
    const auto sol = probe.find_effect<ManufacturedForce>()->solution();
    const auto lim = mms::limiting_error(sol, m1, lv.back().t_end);
    std::printf("  predicted limit (m1): velocity %+.4e, stress %+.4e\n", lim.velocity, lim.stress);
    std::ofstream csv(res.file("solver.csv"));
    csv << "N,dx,particles,steps,wall_s,v_l2,v_linf,v_signed,s_l2,s_linf,s_signed,v_residual,s_residual\n";
    double max_residual = 0;
    for (const auto& L : lv) {
      csv << L.n << ',' << L.dx << ',' << L.particles << ',' << L.steps << ',' << L.wall << ',' << L.velocity.l2 << ','
          << L.velocity.linf << ',' << L.velocity.signed_error << ',' << L.stress.l2 << ',' << L.stress.linf << ','
          << L.stress.signed_error << ',' << L.velocity.residual << ',' << L.stress.residual << '\n';
      if (L.n >= 16) max_residual = std::max({max_residual, L.velocity.residual, L.stress.residual});
      res.add({"wall time, N = " + std::to_string(L.n), L.wall, NAN, 0, "s", "", Check::info});
      res.add({"velocity L2 error, N = " + std::to_string(L.n), L.velocity.l2, NAN, 0, "-", "", Check::info});
      res.add({"stress L2 error, N = " + std::to_string(L.n), L.stress.l2, NAN, 0, "-", "", Check::info});
    }
    csv.close();
    res.series("solver", res.file("solver.csv"));
    // Off-pattern residual: the geometric non-linearity (particles move by A = 1e-6 m) leaves ~3e-6 at
    // N >= 16 (measured); 1e-4 is well above it and well below any mis-built ghost layer. N = 8 (8
    // particles per wavelength, O(1) error) is pre-asymptotic and left out (7.6e-5 there).
    res.add({"solver: max residual off the single-mode structure, N >= 16", max_residual, 0.0, 1e-4, "-",
             "linear regime, A k = 6e-6", Check::at_most});
    struct Field { std::string what; std::function<const mms::FieldError&(const mms::SolverLevel&)> pick;
                   std::function<double(const mms::SolverLevel&)> linf; double limit; };
    const std::vector<Field> fields = {
        {"solver velocity", [](const auto& L) -> const mms::FieldError& { return L.velocity; },
         [](const auto& L) { return L.velocity.linf; }, lim.velocity},
        {"solver stress", [](const auto& L) -> const mms::FieldError& { return L.stress; },
         [](const auto& L) { return L.stress.linf; }, lim.stress}};
    for (const auto& f : fields) {
      std::vector<double> dx, total, linf, to_limit, wall;
      for (const auto& L : lv) {
        dx.push_back(L.dx);
        total.push_back(f.pick(L).l2);
        linf.push_back(f.linf(L));
        to_limit.push_back(std::abs(f.pick(L).signed_error - f.limit));
        wall.push_back(L.wall);
      }
      for (auto& s : judge(res, f.what, dx, total, to_limit, wall)) studies.push_back(s);
      studies.push_back(an::study_json({f.what + " (Linf)", "dx [m]", dx, linf, wall, "relative Linf error", 2.0},
                                       an::fit_order(dx, linf, 3)));
      // Richardson extrapolation of the signed error (order 2) from the two finest levels vs the limit
      // predicted from m1 alone. The h^4 remainder is ~3 % of the limit at N = 32/64 (measured) and
      // 16x less at 64/128: 5 % is a sharp band (a 1 % gradient defect moves the limit by ~100 %).
      const double e1 = f.pick(lv[lv.size() - 1]).signed_error, e2 = f.pick(lv[lv.size() - 2]).signed_error;
      const double ext = e1 + (e1 - e2) / 3.0;
      res.add({f.what + ": extrapolated limit / predicted limit", ext / f.limit, 1.0, 0.05, "-",
               "Quinlan et al. 2006 limit via lattice first moment", Check::absolute});
    }
  }

  // 3. Time integration.
  {
    std::vector<double> dt, err, wall;
    std::ofstream csv(res.file("oscillator.csv"));
    csv << "dt,error,steps,wall_s\n";
    for (int n : {20, 40, 80, 160, 320}) {
      const auto L = mms::oscillator_level(n);
      dt.push_back(L.dt);
      err.push_back(L.error);
      wall.push_back(L.wall);
      csv << L.dt << ',' << L.error << ',' << L.steps << ',' << L.wall << '\n';
      std::printf("  oscillator dt = %.5f s: relative position error %.4e\n", L.dt, L.error);
    }
    csv.close();
    res.series("oscillator", res.file("oscillator.csv"));
    const auto fit = an::fit_order(dt, err);
    // 2 +- 0.1: the case's requirement (README); leapfrog's next error term is O(dt^4), 1e-3 relative at w dt = 0.3.
    res.add({"leapfrog order in dt (harmonic oscillator)", fit.order, 2.0, 0.1, "-", "kick-drift-kick: O(dt^2)",
             Check::absolute});
    res.add({"leapfrog order std. error", fit.order_stderr, NAN, 0, "-", "gsl_fit_linear", Check::info});
    studies.push_back(an::study_json({"leapfrog, harmonic oscillator", "dt [s]", dt, err, wall,
                                      "relative position error at 1.25 periods", 2.0}, fit));
  }
  // 3b. Rigid body: the free rotor (exact up to round-off) and the rocking block (order 2).
  {
    double rotor_err = 0;
    for (int n : {10, 100, 1000}) {
      const auto L = mms::rigid_level(n, false);
      rotor_err = std::max(rotor_err, std::abs(L.angle - L.exact));
    }
    // Round-off: n additions of dt omega to an angle of 0.04 rad, each within 1 ulp: n eps 0.04 = 1e-14 at n = 1000.
    res.add({"free rotor: max angle error, dt = T/10 .. T/1000", rotor_err, 0.0, 1000 * 2.3e-16 * 0.04, "rad",
             "omega constant: angle += dt omega is exact", Check::at_most});
    const auto ref = mms::rigid_level(20480, true);
    std::vector<double> dt, err, wall;
    std::ofstream csv(res.file("rigid_rocking.csv"));
    csv << "dt,error,steps,wall_s\n";
    for (int n : {80, 160, 320, 640, 1280}) {
      const auto L = mms::rigid_level(n, true);
      dt.push_back(L.dt);
      err.push_back(std::abs(L.angle - ref.angle));
      wall.push_back(L.wall);
      csv << L.dt << ',' << err.back() << ',' << L.steps << ',' << L.wall << '\n';
      std::printf("  rocking block dt = %.3e s: angle %.10e rad, error vs dt/%d %.4e\n", L.dt, L.angle, 20480 / n, err.back());
    }
    csv.close();
    res.series("rigid_rocking", res.file("rigid_rocking.csv"));
    const auto fit = an::fit_order(dt, err);
    // 2 +- 0.1 as for the oscillator; the reference at dt/16 of the finest level adds (1/16)^2 = 0.4 %
    // to its error, far inside the band.
    res.add({"leapfrog order in dt (rocking rigid block, angle at 0.02 s)", fit.order, 2.0, 0.1, "-",
             "kick-drift-kick: O(dt^2)", Check::absolute});
    res.add({"rocking block order std. error", fit.order_stderr, NAN, 0, "-", "gsl_fit_linear", Check::info});
    studies.push_back(an::study_json({"leapfrog, rocking rigid block", "dt [s]", dt, err, wall,
                                      "angle error at 0.02 s [rad]", 2.0}, fit));
  }
  res.extra()["studies"] = studies;
  auto plot = [](const std::string& title, const std::string& series, const std::string& x,
                 std::vector<std::string> y, const std::string& xl, const std::string& yl) {
    return nlohmann::json{{"title", title}, {"series", series}, {"x", x}, {"y", y}, {"xlabel", xl},
                          {"ylabel", yl}, {"logx", true}, {"logy", true}};
  };
  res.extra()["plots"] = nlohmann::json::array(
      {plot("SPH operators on periodic lattices, h/dx = 1.3", "operators", "dx",
            {"grad_l2", "strain_l2", "spin_l2", "div_l2"}, "dx [m]", "relative L2 error"),
       plot("MMS shear wave, full solver", "solver", "dx", {"v_l2", "v_linf", "s_l2", "s_linf"}, "dx [m]",
            "relative error at T"),
       plot("MMS: wall time per level", "solver", "dx", {"wall_s"}, "dx [m]", "wall time [s]"),
       plot("leapfrog on a harmonic oscillator", "oscillator", "dt", {"error"}, "dt [s]", "relative error"),
       plot("leapfrog on a rocking rigid block", "rigid_rocking", "dt", {"error"}, "dt [s]", "angle error [rad]")});
  res.extra()["parameters"] = {{"h_over_dx", base.h_over_dx}, {"m1", m1}, {"levels_N", levels},
                               {"amplitude_m", 1e-6}, {"wavelength_m", 1.0}, {"cfl", base.cfl}};
  res.note("The total error crosses zero between N = 32 and 64 (smoothing error negative, lattice limit "
           "+1.05 %), so its fit before saturation is not the order; the order is judged on the distance to "
           "the predicted limit (README).");
  return res.write();
}
