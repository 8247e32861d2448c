// Case: flat stop (README.md here). A block pushed along a flat fixed base stops after
// v0^2/(2 mu g), neither lifting off nor tipping, for a block of the six-block wall (3.2 x 2.5 cm,
// aluminium 69 GPa) and a soft one (100 MPa), v0 = 0.5, 1, 2 m/s, mu = 0.5 and 0.6, with each
// contact model.
#include "block_scene.hpp"

#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double g = 9.81;

struct Stop {
  double distance = 0, lift = 0, rotation = 0, speed_end = 0, wall_s = 0;
  std::size_t steps = 0;
};

Stop run(const std::string& model, const vv::BlockMaterial& m, double v0, double mu) {
  vv::BlockScene sc;
  sc.model = model;
  sc.block = m;
  sc.mu_base = mu;
  sc.base_spacing = 0.0025 / 1.618;  // the six-block scene's base: incommensurate with the blocks' 2.5 mm
  sc.end = v0 / (mu * g) + 0.05;     // the stop, then 50 ms at rest
  sc.blocks = {vv::BlockSpec{0.0, 0.0, 0.032, 0.025, 0.0025, v0}};
  Simulation sim(parse_scene(sc.toml(), "flat_stop"));
  const RigidBody& b = sim.state().rigid.bodies[1];
  const Vec2 c0 = b.com;
  Stop s;
  RunOptions opt;
  opt.probe = [&](const Simulation&) {
    s.lift = std::max(s.lift, b.com.y() - c0.y());
    s.rotation = std::max(s.rotation, std::abs(b.angle));
  };
  const auto sum = sim.run(opt);
  s.distance = b.com.x() - c0.x();
  s.speed_end = b.vel.norm();
  s.wall_s = sum["wall_time_s"];
  s.steps = sim.state().step;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  const std::string src = "v0^2/(2 mu g): constant deceleration mu g while sliding (derived, README)";
  const vv::BlockMaterial stiff{}, soft{2701.3, 1e8, 0.3};
  constexpr double H = 0.025;  // block height, m
  std::ofstream csv(res.file("flat_stop.csv"));
  csv << "model,block_E_Pa,v0,mu,distance,reference,rel_error,lift_m,rotation_rad,speed_end,wall_s\n";
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string model : {"particles", "surface"}) {
    double err = 0, lift = 0, rot = 0, wall = 0;
    for (const auto* m : {&stiff, &soft})
      for (double v0 : {0.5, 1.0, 2.0})
        for (double mu : {0.5, 0.6}) {
          const Stop s = run(model, *m, v0, mu);
          const double ref = v0 * v0 / (2 * mu * g), e = (s.distance - ref) / ref;
          err = std::max(err, std::abs(e));
          lift = std::max(lift, s.lift);
          rot = std::max(rot, s.rotation);
          wall += s.wall_s;
          csv << model << ',' << m->young << ',' << v0 << ',' << mu << ',' << s.distance << ',' << ref << ',' << e << ','
              << s.lift << ',' << s.rotation << ',' << s.speed_end << ',' << s.wall_s << '\n';
          std::printf("  %-9s E %.0e v0 %.1f mu %.1f: stop %.5f m (ref %.5f, %+.3f %%), lift %.2e m, rotation %.2e rad, "
                      "%zu steps, %.1f s\n", model.c_str(), m->young, v0, mu, s.distance, ref, 100 * e, s.lift, s.rotation,
                      s.steps, s.wall_s);
        }
    const std::string tag = " [" + model + "]";
    // 1 %: the requirement; the deceleration of a flat Coulomb contact is exact, so a sound contact
    // model misses it only by the settling transient and the Hertz overlaps (~1e-7 m).
    res.add({"max stopping distance rel. error" + tag, err, 0.0, 0.01, "-", src, Check::at_most});
    // 1 % of the height (0.25 mm): far above the Hertz overlap, far below a hop.
    res.add({"max lift off the base" + tag, lift, 0.0, 0.01 * H, "m", "1 % of the block height", Check::at_most});
    res.add({"max rotation" + tag, rot, 0.0, 1e-3, "rad", "requirement (a flat block on a flat base does not tip)",
             Check::at_most});
    res.add({"wall time, 12 runs" + tag, wall, NAN, 0, "s", "", Check::info});
    rows.push_back({{"cells", {model, format_number(100 * err, "%.3f %%"), format_number(lift, "%.2e m"), format_number(rot, "%.2e rad"), format_number(wall, "%.1f s")}},
                    {"passed", err <= 0.01 && lift <= 0.01 * H && rot <= 1e-3}});
  }
  csv.close();
  res.series("flat_stop", res.file("flat_stop.csv"));
  res.extra()["review"] = nlohmann::json::array(
      {{{"title", "Flat stop (3.2 x 2.5 cm block, 69 GPa and 100 MPa, v0 0.5 / 1 / 2 m/s, mu 0.5 / 0.6)"},
        {"columns", {"model", "max stopping distance error (< 1 %)", "max lift (< 0.25 mm)", "max rotation (< 1e-3 rad)",
                     "wall time, 12 runs"}},
        {"rows", rows}}});
  res.extra()["parameters"] = {{"block_m", {0.032, 0.025}}, {"block_spacing_m", 0.0025}, {"base_spacing_m", 0.0025 / 1.618},
                               {"contact_damping_ratio", 0.5}};
  return res.write();
}
