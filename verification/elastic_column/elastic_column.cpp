// Case V2: elastic column under gravity (README.md here). Static profile after damped settling and the
// period of the undamped oscillation after release, at several resolutions.
#include "analysis/order_fit.hpp"
#include "io/atomic_file.hpp"
#include "io/results.hpp"
#include "reference_kernel.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

struct Column {
  double H, width, rho, g, E, nu;
  double M() const { return E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)); }
  double cp() const { return std::sqrt(M() / rho); }
  double period() const { return 4 * H / cp(); }                          // fixed-free rod, mode 1
  double syy(double y) const { return -rho * g * (H - y); }              // exact (weight above)
  double sxx(double y) const { return nu / (1 - nu) * syy(y); }          // lateral restraint
  double uy(double y) const { return -(rho * g / M()) * (H * y - 0.5 * y * y); }  // integral of syy/M
};

struct Level {
  int n = 0;
  double dx = 0, l2_syy = 0, l2_sxx = 0, settlement_err = 0, period_err = 0, wall_static = 0, wall_dynamic = 0;
  std::size_t particles = 0, steps = 0;
};

std::shared_ptr<toml::table> scene_table(const std::string& path, double dx, bool damped, double end) {
  auto t = std::make_shared<toml::table>(toml::parse_file(path));
  (*t)["soil"].as_array()->get(0)->as_table()->insert_or_assign("spacing", dx);
  (*t)["time"].as_table()->insert_or_assign("end", end);
  if (!damped) {
    toml::array effects;
    for (auto& e : *(*t)["effects"].as_array())
      if (e.value<std::string>() != "damping") effects.push_back(*e.value<std::string>());
    t->insert_or_assign("effects", effects);
    t->erase("damping");
  }
  return t;
}

// Up-crossings of the mean line by linear interpolation; the period is their mean spacing.
double measured_period(const std::vector<double>& t, const std::vector<double>& u) {
  double mean = 0;
  for (double x : u) mean += x;
  mean /= static_cast<double>(u.size());
  std::vector<double> cross;
  for (std::size_t k = 1; k < u.size(); ++k)
    if (u[k - 1] < mean && u[k] >= mean) cross.push_back(t[k - 1] + (mean - u[k - 1]) * (t[k] - t[k - 1]) / (u[k] - u[k - 1]));
  if (cross.size() < 2) return NAN;
  return (cross.back() - cross.front()) / static_cast<double>(cross.size() - 1);
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  const bool full = res.full();
  const std::string scene_path = std::string(SPH_CASE_DIR) + "/column.toml";
  const Scene base = load_scene(scene_path);
  const Material& mat = base.materials[0];
  const Column col{1.0, 0.2, mat.density, 9.81, mat.young, mat.poisson};
  const double T = col.period();

  std::vector<int> resolutions = {10, 20, 40};
  if (full) resolutions.push_back(80);
  std::vector<Level> levels;
  std::ofstream profile_csv(res.file("profile_40.csv"));
  profile_csv << "y,syy,syy_exact,sxx,sxx_exact\n";
  std::vector<std::string> effects;
  nlohmann::json seconds;
  for (int n : resolutions) {
    Level L;
    L.n = n;
    L.dx = col.H / n;
    // Static: damped settling over 4 periods; the damping (2 omega_1) decays every mode as exp(-omega_1 t),
    // so 4T leaves exp(-8 pi) ~ 1e-11 of the initial transient.
    {
      Simulation sim(parse_scene(scene_table(scene_path, L.dx, true, 4 * T), scene_path));
      RunOptions opt;
      const auto sum = sim.run(opt);
      L.wall_static = sum["wall_time_s"];
      L.steps = sum["steps"];
      const auto& s = sim.state().soil;
      L.particles = s.size();
      double e_yy = 0, n_yy = 0, e_xx = 0, n_xx = 0, top_u = 0, top_ref = 0;
      int top_count = 0;
      double ytop = 0;
      for (std::size_t a = 0; a < s.size(); ++a) ytop = std::max(ytop, s.x0[a].y());
      for (std::size_t a = 0; a < s.size(); ++a) {
        const double y0 = s.x0[a].y();  // Lagrangian: the weight above a material point is exact
        e_yy += std::pow(s.s[a].yy - col.syy(y0), 2);
        n_yy += std::pow(col.syy(y0), 2);
        e_xx += std::pow(s.s[a].xx - col.sxx(y0), 2);
        n_xx += std::pow(col.sxx(y0), 2);
        if (std::abs(y0 - ytop) < 1e-9) {
          top_u += s.x[a].y() - y0;
          top_ref += col.uy(y0);
          ++top_count;
        }
        if (n == 40) profile_csv << y0 << ',' << s.s[a].yy << ',' << col.syy(y0) << ',' << s.s[a].xx << ',' << col.sxx(y0) << '\n';
      }
      L.l2_syy = std::sqrt(e_yy / n_yy);
      L.l2_sxx = std::sqrt(e_xx / n_xx);
      L.settlement_err = std::abs(top_u - top_ref) / std::abs(top_ref);
      if (n == 40) {
        effects = sim.effect_names();
        seconds = sim.effect_seconds();
      }
    }
    // Dynamic: undamped release from a stress-free state; top displacement over 3.3 periods.
    {
      Simulation sim(parse_scene(scene_table(scene_path, L.dx, false, 3.3 * T), scene_path));
      const auto& s = sim.state().soil;
      double ytop = 0;
      for (std::size_t a = 0; a < s.size(); ++a) ytop = std::max(ytop, s.x0[a].y());
      std::vector<std::size_t> top;
      for (std::size_t a = 0; a < s.size(); ++a)
        if (std::abs(s.x0[a].y() - ytop) < 1e-9) top.push_back(a);
      std::vector<double> ts, us;
      RunOptions opt;
      opt.probe = [&](const Simulation& sm) {
        double u = 0;
        for (auto a : top) u += sm.state().soil.x[a].y() - sm.state().soil.x0[a].y();
        ts.push_back(sm.state().t);
        us.push_back(u / static_cast<double>(top.size()));
      };
      const auto sum = sim.run(opt);
      L.wall_dynamic = sum["wall_time_s"];
      L.period_err = std::abs(measured_period(ts, us) - T) / T;
      if (n == 40) {
        std::ofstream csv(res.file("top_displacement_40.csv"));
        csv << "t,u_top\n";
        for (std::size_t k = 0; k < ts.size(); k += 4) csv << ts[k] << ',' << us[k] << '\n';
        res.series("top_displacement_40", res.file("top_displacement_40.csv"));
      }
    }
    std::printf("  n = %3d: dx %.4f m, %zu particles, L2(syy) %.3e, L2(sxx) %.3e, settlement err %.3e, period err %.3e, wall %.2f + %.2f s\n",
                n, L.dx, L.particles, L.l2_syy, L.l2_sxx, L.settlement_err, L.period_err, L.wall_static, L.wall_dynamic);
    levels.push_back(L);
  }
  profile_csv.close();
  res.series("profile_40", res.file("profile_40.csv"));
  res.effects(effects, seconds);

  const std::string src = "derived: weight above, lateral restraint, 1D wave (README)";
  const Level& L40 = levels[2];
  // The paper's uncorrected SPH gradient of a linear field is m1 times the true one (lattice first
  // moment): the column's stress is linear, so its error is that limit from the coarsest level on,
  // and does not fall with dx at fixed h/dx. m1 from the case's own statement of the kernel
  // (verification/common/reference_kernel.hpp), not the solver's: a wrong kernel constant in the
  // solver moves the error and leaves this prediction where the literature puts it.
  const double lim = reference::lattice_first_moment(base.h_over_dx) - 1.0;
  res.add({"lattice limiting error m1 - 1 (predicted)", lim, NAN, 0, "-",
           "Quinlan et al. 2006; lattice sum of the Monaghan & Lattanzio kernel (reference_kernel.hpp)", Check::info});
  // 2 %: the case's requirement at 40 particles over H (README).
  res.add({"L2 rel. error sigma_yy, 40/H", L40.l2_syy, 0.0, 0.02, "-", src, Check::at_most});
  // Sharp check: the error is the predicted limit, not something else (a wrong term would move it).
  // 10 % of the limit leaves room for the free-surface rows, which carry ~1/40 of the particles.
  res.add({"sigma_yy error / predicted limit, 40/H", L40.l2_syy / std::abs(lim), 1.0, 0.10, "-",
           "lattice first moment", Check::absolute});
  // sigma_xx = nu/(1-nu) sigma_yy is produced by the same gradient: same limit, same band.
  res.add({"sigma_xx error / predicted limit, 40/H", L40.l2_sxx / std::abs(lim), 1.0, 0.10, "-",
           "lattice first moment", Check::absolute});
  // Settlement integrates the strain, itself measured with the same gradient: the stress deficit and
  // the displacement-per-strain deficit add, so its limit is 2 |m1 - 1|; 25 % margin for the surface row.
  res.add({"top settlement rel. error / (2 x limit), 40/H", L40.settlement_err / (2 * std::abs(lim)), 1.0, 0.25, "-",
           "lattice first moment", Check::absolute});
  res.add({"top settlement rel. error, 40/H", L40.settlement_err, NAN, 0, "-", src, Check::info});
  // Period: the wave operator's stiffness carries the same factor, so T errs by ~|m1 - 1| in the
  // limit, approached as the O(dx^2) dispersion vanishes; 1.5 |m1 - 1| bounds it.
  res.add({"period rel. error, 40/H", L40.period_err, 0.0, 1.5 * std::abs(lim), "-", "T = 4H/c_p (derived)", Check::at_most});

  std::vector<double> dx, err, wall, perr;
  for (const auto& L : levels) {
    dx.push_back(L.dx);
    err.push_back(L.l2_syy);
    wall.push_back(L.wall_static);
    perr.push_back(L.period_err);
  }
  const auto fit = analysis::fit_order(dx, err);
  // Reported, not judged: at the lattice limit the expected order at fixed h/dx is 0.
  res.add({"observed order, L2 sigma_yy", fit.order, 0.0, 0, "-", "least squares over all levels", Check::info});
  res.add({"observed order std. error", fit.order_stderr, NAN, 0, "-", "gsl_fit_linear", Check::info});
  std::vector<double> wall_dyn;
  for (const auto& L : levels) wall_dyn.push_back(L.wall_dynamic);
  res.extra()["studies"] = nlohmann::json::array(
      {analysis::study_json({"elastic column: sigma_yy", "dx [m]", dx, err, wall, "relative L2 error of sigma_yy", 0.0}, fit),
       analysis::study_json({"elastic column: period", "dx [m]", dx, perr, wall_dyn, "relative period error", 0.0},
                            analysis::fit_order(dx, perr))});
  nlohmann::json table = nlohmann::json::array();
  std::ofstream levels_csv(res.file("levels.csv"));
  levels_csv << "n,dx,particles,steps,l2_syy,l2_sxx,settlement_err,period_err,wall_static_s,wall_dynamic_s\n";
  for (const auto& L : levels) {
    levels_csv << L.n << ',' << L.dx << ',' << L.particles << ',' << L.steps << ',' << L.l2_syy << ',' << L.l2_sxx << ','
               << L.settlement_err << ',' << L.period_err << ',' << L.wall_static << ',' << L.wall_dynamic << '\n';
    const std::string level = "level " + std::to_string(L.n) + "/H: ";
    res.add({level + "L2 rel. error sigma_yy", L.l2_syy, NAN, 0, "-", src, Check::info});
    res.add({level + "period rel. error", L.period_err, NAN, 0, "-", src, Check::info});
    res.add({level + "wall time", L.wall_static + L.wall_dynamic, NAN, 0, "s", "", Check::info});
  }
  levels_csv.close();
  res.series("levels", res.file("levels.csv"));
  res.extra()["plots"] = nlohmann::json::array(
      {{{"title", "sigma_yy profile at 40 particles over H"}, {"series", "profile_40"}, {"x", "y"},
        {"y", {"syy", "syy_exact", "sxx", "sxx_exact"}}, {"xlabel", "y0 [m]"}, {"ylabel", "stress [Pa]"},
        {"logx", false}, {"logy", false}},
       {{"title", "top displacement after undamped release, 40/H"}, {"series", "top_displacement_40"}, {"x", "t"},
        {"y", {"u_top"}}, {"xlabel", "t [s]"}, {"ylabel", "u_y [m]"}, {"logx", false}, {"logy", false}}});
  res.extra()["parameters"] = {{"H_m", col.H}, {"width_m", col.width}, {"density", col.rho}, {"E_Pa", col.E},
                               {"nu", col.nu}, {"period_s", T}, {"h_over_dx", base.h_over_dx}, {"cfl", base.cfl}};
  return res.write();
}
