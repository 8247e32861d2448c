// Slopes at rest (README.md here): cohesionless slopes of the six-block scene's ground, faces below
// the material's limit angle, on the fixed base. A rate-independent soil below its limit state
// settles and stops; what is judged is the largest displacement of any particle over the second
// second after the settling (2-3 s), against 1e-6 m.
#include "core/error.hpp"
#include "io/results.hpp"
#include "run/recorded_run.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kHeight = 0.10;     // m, the slope's height
constexpr double kCrest = 0.10;      // m, the flat top's width behind the crest
constexpr double kWindow0 = 2.0;     // s, the creep window [kWindow0, end]
constexpr double kEnd = 3.0;         // s
constexpr double kRestBound = 1e-6;  // m over the window (README: tolerance)

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

struct Slope {
  double angle = 0, dx = 0, cfl = 0;
  double phi = 0;                   // rad, the soil's friction angle (from the scene)
  RecordedRun run;
  double largest = NAN, p99 = NAN;  // displacement over the window, m
  double at_x = NAN, at_y = NAN;    // where the fastest particle ends
  double depth = NAN;               // its depth below the face (normal to it), m
};

std::string tag(const Slope& s) {
  char b[64];
  std::snprintf(b, sizeof b, "%g deg, %g mm, cfl %g", s.angle, s.dx * 1e3, s.cfl);
  return b;
}

Slope run(const std::string& path, double angle, double dx, double cfl) {
  Slope r;
  r.angle = angle;
  r.dx = dx;
  r.cfl = cfl;
  auto t = std::make_shared<toml::table>(toml::parse_file(path));
  auto* soil = (*t)["soil"].as_array()->get(0)->as_table();
  soil->insert_or_assign("spacing", dx);
  const double toe = kCrest + kHeight / std::tan(rad(angle));
  soil->insert_or_assign("polygon", toml::array{toml::array{0.0, 0.0}, toml::array{toe, 0.0},
                                                toml::array{kCrest, kHeight}, toml::array{0.0, kHeight}});
  (*t)["time"].as_table()->insert_or_assign("cfl", cfl);
  const Scene scene = parse_scene(t, path);
  r.phi = scene.materials[static_cast<std::size_t>(scene.soil.front().material)].friction_angle;
  Simulation sim(scene);
  std::vector<Vec2> x0;
  RunOptions opt;
  opt.progress = false;
  opt.probe = [&](const Simulation& s) {
    if (x0.empty() && s.state().t >= kWindow0) x0 = s.state().soil.x;
  };
  r.run = run_recorded(sim, opt);
  if (!r.run.completed || x0.empty()) return r;
  const auto& x = sim.state().soil.x;
  std::vector<double> moved(x.size());
  std::size_t worst = 0;
  for (std::size_t a = 0; a < x.size(); ++a) {
    moved[a] = (x[a] - x0[a]).norm();
    if (moved[a] > moved[worst]) worst = a;
  }
  r.largest = moved[worst];
  r.at_x = x[worst].x();
  r.at_y = x[worst].y();
  // Depth below the face line through (toe, 0) and (crest, height), or below the flat top.
  const Vec2 n(std::sin(rad(angle)), std::cos(rad(angle)));  // the face's outward normal
  r.depth = r.at_x > kCrest ? -(x[worst] - Vec2(toe, 0.0)).dot(n) : kHeight - r.at_y;
  std::sort(moved.begin(), moved.end());
  r.p99 = moved[static_cast<std::size_t>(0.99 * static_cast<double>(moved.size() - 1))];
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "stability", case_requirement(SPH_CASE_DIR "/README.md"));
  const std::string path = std::string(SPH_CASE_DIR) + "/slope_rest.toml";
  // Quick: two faces at the scene's 5 mm and cfl 0.2. Full: the 16 deg face also at cfl 0.05,
  // 0.1 and 0.4 (the creep's dependence on the step) and at 2.5 mm.
  struct Point { double angle, dx, cfl; };
  std::vector<Point> points = {{12, 0.005, 0.2}, {16, 0.005, 0.2}};
  if (res.full())
    for (const Point p : {Point{16, 0.005, 0.05}, Point{16, 0.005, 0.1}, Point{16, 0.005, 0.4}, Point{16, 0.0025, 0.2}})
      points.push_back(p);
  std::vector<Slope> slopes;
  for (const Point& p : points) {
    slopes.push_back(run(path, p.angle, p.dx, p.cfl));
    const Slope& s = slopes.back();
    std::printf("%s: %s, largest displacement over %g-%g s %.3e m, %zu steps, %.1f s wall\n", tag(s).c_str(),
                s.run.completed ? "completed" : "STOPPED", kWindow0, kEnd, s.largest, s.run.steps, s.run.wall);
    std::fflush(stdout);
  }
  // Limit angles: tan(phi) for an associated material; Drescher & Detournay (1993) for psi = 0:
  // tan(phi*) = sin(phi) cos(psi) / (1 - sin(phi) sin(psi)) = sin(phi).
  const double phi = slopes.front().phi;
  const double phi_star = std::atan(std::sin(phi)) * 180.0 / std::numbers::pi;
  const std::string src = "README (requirement): a slope below its limit angle stops";
  for (const Slope& s : slopes) {
    const std::string p = tag(s) + ": ";
    if (!s.run.completed) res.note(p + "run stopped by a guard: " + s.run.diagnosis);
    res.add({p + "run completed without a guard stop", s.run.completed ? 1.0 : 0.0, 1.0, 1.0, "-", src, Check::at_least});
    res.add({p + "largest particle displacement over 2-3 s", s.largest, NAN, kRestBound, "m", src, Check::at_most});
    res.add({p + "99th percentile of the displacement over 2-3 s", s.p99, NAN, 0, "m", "", Check::info});
    res.add({p + "fastest particle's depth below the surface", s.depth, NAN, 0, "m", "", Check::info});
    res.add({p + "factor of safety tan(phi*) / tan(angle)", std::tan(rad(phi_star)) / std::tan(rad(s.angle)), NAN, 0, "-",
             "Drescher & Detournay (1993), psi = 0", Check::info});
    res.add({p + "steps", static_cast<double>(s.run.steps), NAN, 0, "-", "", Check::info});
    res.add({p + "wall time", s.run.wall, NAN, 0, "s", "", Check::info});
  }
  res.extra()["hazard"] = "a granular slope below its limit angle creeps instead of coming to rest";
  res.extra()["bound"] = "every particle moves less than 1e-6 m over 2-3 s";
  res.effects(slopes.back().run.effects, slopes.back().run.seconds);
  res.extra()["parameters"] = {{"height_m", kHeight}, {"friction_angle_deg", phi * 180.0 / std::numbers::pi}, {"limit_angle_psi0_deg", phi_star},
                               {"window_s", {kWindow0, kEnd}}, {"scene", "verification/slope_rest/slope_rest.toml"}};
  return res.write();
}
