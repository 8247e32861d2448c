// Case: soil sliding on a fixed (rough) wall (README.md here). Cohesionless soil on a fixed base,
// thrown along a flat base or released on an inclined one (gravity tilted), against Coulomb
// friction with the soil's own friction angle: deceleration g tan(phi) on the flat, acceleration
// g (sin theta - tan(phi) cos theta) on a slope theta > phi.
#include "fixed_base_scene.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kDx = 0.002;  // m, the bar collapse's middle level
constexpr double kG = 9.81;    // m/s^2
constexpr double kV0 = 0.5;    // m/s, the order of the front speed in a 0.1 m high collapse
// "At rest": every |v| below 1e-3 m/s, 0.2 % of v0.
constexpr double kStopSpeed = 1e-3;

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

struct Slide {
  double travel = 0;   // m, centre of mass travel along x
  double t_stop = NAN;  // s, from when every |v| < kStopSpeed to the end
  double late_travel = NAN;  // m, largest travel of any particle along the base after t_late
  double wall = 0;     // s
  std::vector<std::string> effects;
  nlohmann::json effect_seconds;
};

// A block thrown at v0 along x (v0 > 0) or released at rest (v0 = 0) and run for t_end.
Slide slide(int rows, int cols, double phi_deg, double tilt_deg, double v0, double t_end, bool viscosity = true,
            double t_late = INFINITY) {
  Simulation sim(parse_scene(fixed_base_scene(rows, cols, kDx, phi_deg, radians(tilt_deg), kG, viscosity),
                             "soil_wall_friction.toml"));
  State& st = sim.state();
  for (auto& v : st.soil.v) v = Vec2(v0, 0.0);
  Slide out;
  RunOptions opt;
  opt.progress = false;
  opt.end_time = t_end;
  std::vector<Vec2> x_late;
  opt.probe = [&](const Simulation& s) {
    update_rest_time(s.state(), kStopSpeed, out.t_stop);
    if (x_late.empty() && s.state().t >= t_late) x_late = s.state().soil.x;
  };
  out.wall = sim.run(opt)["wall_time_s"];
  out.effects = sim.effect_names();
  out.effect_seconds = sim.effect_seconds();
  for (std::size_t a = 0; a < st.soil.size(); ++a)
    out.travel += (st.soil.x[a].x() - st.soil.x0[a].x()) / static_cast<double>(st.soil.size());
  if (!x_late.empty()) {
    out.late_travel = 0;
    for (std::size_t a = 0; a < st.soil.size(); ++a)
      out.late_travel = std::max(out.late_travel, std::abs(st.soil.x[a].x() - x_late[a].x()));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  const std::string coulomb = "Coulomb friction, tan(phi) of the soil (README)";
  // 3 %: a grain starts stress-free dx/2 above the base and settles onto its image in the first few
  // ms, held less meanwhile; the measured excess travel is 0.4-1.2 % (README). A friction coefficient
  // off by 10 % moves the flat distance by 11 % and the 30 deg slide by 17 %.
  const double grain_tol = 0.03;
  // 5 %: a layer's two end columns (of 40) lose their stress and may stick while the rest slides.
  const double layer_tol = 0.05;

  // Flat base, phi = 19.8 deg (Bui et al. 2008 aluminium rods): a lone grain and a layer.
  {
    const double phi = 19.8, tp = std::tan(radians(phi));
    const double sc = kV0 * kV0 / (2 * kG * tp), tc = kV0 / (kG * tp);
    const Slide grain = slide(1, 1, phi, 0.0, kV0, 1.5 * tc);
    const Slide layer = slide(4, 40, phi, 0.0, kV0, 1.5 * tc);
    res.effects(layer.effects, layer.effect_seconds);  // those of every run but one; timed on this one
    std::printf("  flat, phi %.1f: grain travel %.5f m, at rest from %.4f s; layer travel %.5f m (s_c %.5f m, t_c %.4f s)\n",
                phi, grain.travel, grain.t_stop, layer.travel, sc, tc);
    res.add({"grain, flat base: travel / s_c", grain.travel / sc, 1.0, grain_tol, "-", coulomb, Check::absolute});
    res.add({"grain, flat base: time to rest / t_c", grain.t_stop / tc, 1.0, grain_tol, "-", coulomb, Check::absolute});
    res.add({"layer 4 x 40, flat base: centre of mass travel / s_c", layer.travel / sc, 1.0, layer_tol, "-", coulomb,
             Check::absolute});
    // mu_app = v0^2 / (2 g travel): the friction coefficient that would stop the layer where it stopped.
    res.add({"layer 4 x 40, flat base: apparent friction / tan(phi)", sc / layer.travel, 1.0, 0, "-", coulomb, Check::info});
  }
  // Inclined bases: released at rest, travel over 0.2 s.
  // The last: the same layer without artificial viscosity, the cause of the layers' excess
  // resistance (README), shown, not judged.
  struct Slope { int rows, cols; double phi, theta; const char* name; double tol; bool viscosity; };
  const Slope slopes[] = {{1, 1, 19.8, 30.0, "grain, 30 deg base", grain_tol, true},
                          {1, 1, 30.0, 40.0, "grain, phi 30 deg, 40 deg base", grain_tol, true},
                          {4, 40, 19.8, 30.0, "layer 4 x 40, 30 deg base", layer_tol, true},
                          {4, 40, 19.8, 30.0, "layer 4 x 40, 30 deg base, no artificial viscosity", 0, false}};
  const double T = 0.2;
  for (const auto& s : slopes) {
    const double th = radians(s.theta), a = kG * (std::sin(th) - std::tan(radians(s.phi)) * std::cos(th));
    const Slide r = slide(s.rows, s.cols, s.phi, s.theta, 0.0, T, s.viscosity);
    const double want = 0.5 * a * T * T;
    std::printf("  %s (phi %.1f): travel %.5f m, Coulomb %.5f m\n", s.name, s.phi, r.travel, want);
    res.add({std::string(s.name) + ": travel / (a t^2 / 2)", r.travel / want, 1.0, s.tol, "-", coulomb,
             s.viscosity ? Check::absolute : Check::info});
    // mu_app = tan(theta) - a_measured / (g cos theta), a_measured = 2 x / T^2.
    const double mu_app = std::tan(th) - 2 * r.travel / (T * T) / (kG * std::cos(th));
    res.add({std::string(s.name) + ": apparent friction / tan(phi)", mu_app / std::tan(radians(s.phi)), 1.0, 0, "-",
             coulomb, Check::info});
  }
  // A base inclined below phi, steeper than the images' own shear holds (apparent friction ~0.2,
  // boundary/mirror_walls.hpp): the wall's Coulomb term must hold the grain released at rest, not
  // let it creep. Judged over 0.1-0.3 s, after it has settled onto its image (a few ms). Bound 1e-8 m
  // (1/200000 of the spacing) over 0.2 s: a friction that only removes the velocity already there
  // lets the grain creep at about a_t dt, 1.3e-5 m over the window (README). (A layer's vertical end
  // faces, cohesionless, slump whatever the base does; a slope held by the base is
  // verification/slope_rest.)
  const double held_bound = 1e-8;
  struct Held { int rows, cols; double theta; const char* name; };
  for (const Held h : {Held{1, 1, 15.0, "grain, 15 deg base"}}) {
    const Slide r = slide(h.rows, h.cols, 19.8, h.theta, 0.0, 0.3, true, 0.1);
    std::printf("  %s (phi 19.8, tan theta / tan phi %.2f): largest travel over 0.1-0.3 s %.3e m\n", h.name,
                std::tan(radians(h.theta)) / std::tan(radians(19.8)), r.late_travel);
    res.add({std::string(h.name) + ": largest travel over 0.1-0.3 s (held by static friction)", r.late_travel, NAN,
             held_bound, "m", coulomb, Check::at_most});
  }
  res.extra()["parameters"] = {{"dx_m", kDx}, {"v0_m_per_s", kV0}, {"density", 2650.0}, {"E_Pa", 0.84e6},
                               {"nu", 0.3}, {"slope_time_s", T}};
  return res.write();
}
