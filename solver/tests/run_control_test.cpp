// Scene keys of [run] that spare a new user guesses: stop_at_rest (the run ends once the kinetic
// energy has fallen below a fraction of its peak, so no end time is needed) and remove_escaped (a
// stray grain that leaves the domain is removed and counted instead of stopping the run); and the
// effects table of data/scenes/README.md lists every effect the solver knows.
#include "input_error.hpp"
#include "run/effect_registry.hpp"
#include "scene/effect_catalogue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace sph {
namespace {

// A 10 x 5 block of cohesionless soil (2 mm) on a fixed base, thrown along it at 0.5 m/s.
std::string scene(const std::string& time, const std::string& run, const std::string& domain_max = "[1.0, 0.2]") {
  return R"(
effects = ["gravity", "soil.drucker_prager", "boundary.walls", "stabilisation.artificial_viscosity"]
[domain]
min = [-0.05, -0.05]
max = )" + domain_max + "\n" + time + "\n" + run + R"(
[[materials]]
name = "rods"
density = 2650.0
young_modulus = 0.84e6
poisson_ratio = 0.3
friction_angle = 19.8
[[soil]]
material = "rods"
spacing = 0.002
rectangle = { min = [0.0, 0.0], max = [0.02, 0.01] }
[[walls]]
point = [0.0, 0.0]
normal = [0.0, 1.0]
type = "fixed"
[artificial_viscosity]
alpha = 0.5
beta = 0.5
)";
}

void throw_along(Simulation& sim, double vx) {
  for (auto& v : sim.state().soil.v) v = Vec2(vx, 0.0);
}

RunOptions quiet() {
  RunOptions o;
  o.progress = false;
  return o;
}

// Without [time] and with stop_at_rest the run ends at rest: the block stops within its Coulomb time
// (v0 / (g tan phi) = 0.14 s), so 1e-4 of the peak kinetic energy is reached well before 1 s.
TEST(RunControl, StopAtRestNeedsNoEndTime) {
  Simulation sim(parse_scene(scene("", "[run]\nstop_at_rest = true\nrest_after = 0.05"), "rest.toml"));
  EXPECT_TRUE(std::isinf(sim.scene().end_time));
  throw_along(sim, 0.5);
  const auto j = sim.run(quiet());
  EXPECT_EQ(j["status"], "completed");
  ASSERT_TRUE(j.contains("stop_at_rest"));
  EXPECT_TRUE(j["stop_at_rest"]["reached"].get<bool>());
  const double t = j["final_time_s"];
  EXPECT_GT(t, 0.05);  // not before rest_after
  EXPECT_LT(t, 1.0);
  EXPECT_LT(sim.kinetic_energy(), 1e-4 * j["stop_at_rest"]["kinetic_energy_peak_J_per_m"].get<double>());
}

// With an end time that comes first, the end time is a cap and rest is not reached.
TEST(RunControl, EndTimeCapsStopAtRest) {
  Simulation sim(parse_scene(scene("[time]\nend = 0.02", "[run]\nstop_at_rest = true"), "rest.toml"));
  throw_along(sim, 0.5);
  const auto j = sim.run(quiet());
  EXPECT_FALSE(j["stop_at_rest"]["reached"].get<bool>());
  EXPECT_NEAR(j["final_time_s"].get<double>(), 0.02, 1e-3);
}

// The peak of stop_at_rest counts from the last release. Two blocks: one dropped 2 mm onto the base
// at t = 0 (the settling motion), one held 1 cm above it until 0.1 s. Counted from t = 0, the peak
// is the first block's impact, and at 0.1 s, when the first block has settled and the second has
// only just been let go, the kinetic energy is far below it: the run read "at rest" at once. From the
// release, the run waits for the second block to fall (sqrt(2 h / g) = 45 ms) and settle.
TEST(RunControl, StopAtRestPeakCountsFromTheLastRelease) {
  const std::string text = R"(
effects = ["gravity", "rigid_bodies", "contact.block_wall", "contact.block_block"]
[domain]
min = [-0.2, -0.1]
max = [0.2, 0.2]
[time]
end = 1.0
[output]
vtk = false
[run]
stop_at_rest = true
rest_after = 0.1
[gravity]
acceleration = [0.0, -9.81]
[[materials]]
name = "soft"
density = 2000.0
young_modulus = 1e7
poisson_ratio = 0.3
[contact]
damping_ratio = 0.5
[[bodies]]
name = "base"
material = "soft"
fixed = true
boundary_spacing = 0.005
rectangle = { min = [-0.15, -0.02], max = [0.15, 0.0] }
[[bodies]]
name = "settler"
material = "soft"
boundary_spacing = 0.005
rectangle = { min = [-0.1, 0.002], max = [-0.06, 0.022] }
[[bodies]]
name = "held"
material = "soft"
boundary_spacing = 0.005
release_time = 0.1
rectangle = { min = [0.06, 0.01], max = [0.1, 0.03] }
)";
  Simulation sim(parse_scene(text, "release.toml"));
  const auto j = sim.run(quiet());
  ASSERT_TRUE(j.contains("stop_at_rest"));
  EXPECT_TRUE(j["stop_at_rest"]["reached"].get<bool>());
  EXPECT_DOUBLE_EQ(j["stop_at_rest"]["peak_since_s"].get<double>(), 0.1);
  const double fall = std::sqrt(2.0 * 0.01 / 9.81);
  std::printf("at rest at t = %.4f s (release 0.1 s, free fall %.4f s)\n", sim.state().t, fall);
  EXPECT_GT(sim.state().t, 0.1 + fall);  // it waited for the released block to land
  const auto& held = sim.state().rigid.bodies[2];
  EXPECT_LT(held.com.y(), 0.0101);  // landed: its centre came down from 0.02 m to ~0.01 m
}

TEST(RunControl, BadRunKeys) {
  expect_input_error(scene("", ""), "missing required table [time]");
  expect_input_error(scene("[time]\ncfl = 0.2", ""), "missing required key 'end'");
  expect_input_error(scene("", "[run]\nstop_at_rest = true\nrest_fraction = 0.0"), "'run.rest_fraction'");
  expect_input_error(scene("", "[run]\nstop_at_rest = true\nrest_fraction = 1.5"), "'run.rest_fraction'");
  expect_input_error(scene("", "[run]\nstop_at_rest = true\nrest_after = -1.0"), "'run.rest_after'");
  expect_input_error(scene("[time]\nend = 1.0", "[run]\nrest_fraction = 0.01"), "only with run.stop_at_rest");
  expect_input_error(scene("[time]\nend = 1.0", "[run]\nremove_escaped = 1"), "'run.remove_escaped'");
  expect_input_error(scene("[time]\nend = 1.0", "[run]\nstop_at_rest = \"yes\""), "'run.stop_at_rest'");
}

// One grain of the block thrown upwards out of the domain (max y = 0.03 m).
void throw_one_out(Simulation& sim) {
  auto& soil = sim.state().soil;
  std::size_t top = 0;
  for (std::size_t a = 0; a < soil.size(); ++a)
    if (soil.x[a].y() > soil.x[top].y() || (soil.x[a].y() == soil.x[top].y() && soil.x[a].x() > soil.x[top].x())) top = a;
  soil.v[top] = Vec2(0.0, 3.0);  // 3 m/s: would rise 0.46 m; leaves y = 0.03 m within ~10 ms
}

TEST(RunControl, EscapedGrainStopsTheRunByDefault) {
  Simulation sim(parse_scene(scene("[time]\nend = 0.05", "", "[1.0, 0.03]"), "escape.toml"));
  throw_one_out(sim);
  try {
    sim.run(quiet());
    FAIL() << "no guard stop";
  } catch (const RunAborted& e) {
    EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run.remove_escaped"), std::string::npos) << e.what();
  }
}

TEST(RunControl, EscapedGrainIsRemovedAndCounted) {
  Simulation sim(parse_scene(scene("[time]\nend = 0.05", "[run]\nremove_escaped = true", "[1.0, 0.03]"), "escape.toml"));
  const std::size_t n0 = sim.state().soil.size();
  throw_one_out(sim);
  const int id = [&] {
    const auto& soil = sim.state().soil;
    for (std::size_t a = 0; a < soil.size(); ++a)
      if (soil.v[a].y() > 1.0) return soil.id[a];
    return -1;
  }();
  const auto j = sim.run(quiet());
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(sim.state().soil.size(), n0 - 1);
  ASSERT_TRUE(j.contains("removed_particles"));
  EXPECT_EQ(j["removed_particles"]["count"].get<std::size_t>(), 1u);
  EXPECT_EQ(j["removed_particles"]["ids"].size(), 1u);
  EXPECT_EQ(j["removed_particles"]["ids"][0].get<int>(), id);
  EXPECT_EQ(j["particles"]["soil"].get<std::size_t>(), n0 - 1);
  // The rest of the block is intact and in the domain: every array has the new size.
  const auto& soil = sim.state().soil;
  EXPECT_EQ(soil.s.size(), n0 - 1);
  EXPECT_EQ(soil.plastic_strain.size(), n0 - 1);
  for (std::size_t a = 0; a < soil.size(); ++a) {
    EXPECT_NE(soil.id[a], id);
    EXPECT_TRUE(soil.x[a].allFinite());
    EXPECT_LE(soil.x[a].y(), 0.03);
  }
}

// Energy guard: without a source the total energy cannot grow, so energy that appears from nowhere
// (what an unstable step produces) stops the run with the guard's diagnosis. The block at rest is
// given, after the guard has taken its reference, a kinetic energy three times the mechanical
// energy in play (kinetic + elastic; the guard's bound is half of the largest such energy seen,
// which then includes the injected energy: the guard must trip once the injection exceeds what was
// there before). Another guard stopping it instead, or none, is a failure.
TEST(RunControl, EnergyFromNowhereStopsTheRunWithTheEnergyGuard) {
  Simulation sim(parse_scene(scene("[time]\nend = 1.0", ""), "energy.toml"));
  for (int k = 0; k < 20; ++k) sim.step();  // the guard takes its reference at step 10
  double in_play = sim.kinetic_energy();
  for (const auto& e : sim.effects())
    if (e->name() != "gravity") in_play += e->potential_energy(sim.state());
  ASSERT_GT(in_play, 0.0);
  double mass = 0;
  for (double m : sim.state().soil.m) mass += m;
  throw_along(sim, std::sqrt(2.0 * 3.0 * in_play / mass));  // slow (mm/s): no other guard is near
  try {
    for (int k = 0; k < 20; ++k) sim.step();
    FAIL() << "no guard stop";
  } catch (const RunAborted& e) {
    EXPECT_NE(std::string(e.what()).find("guard 'energy growth'"), std::string::npos) << e.what();
  }
}

// Non-finite guard: a NaN in one particle's stress (what an overflow in a constitutive update
// produces) stops the run at the next step with the guard's diagnosis, before it spreads through
// the SPH sums into positions (a NaN position compares as inside the domain, so the domain guard
// cannot stand in for it). Another guard stopping it instead, or none, is a failure.
TEST(RunControl, NonFiniteStressStopsTheRunWithTheNonFiniteGuard) {
  Simulation sim(parse_scene(scene("[time]\nend = 1.0", ""), "nan.toml"));
  for (int k = 0; k < 5; ++k) sim.step();
  sim.state().soil.s[7].xx = std::numeric_limits<double>::quiet_NaN();
  try {
    for (int k = 0; k < 20; ++k) sim.step();
    FAIL() << "no guard stop";
  } catch (const RunAborted& e) {
    EXPECT_NE(std::string(e.what()).find("guard 'non-finite'"), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    FAIL() << "stopped by something else: " << e.what();
  }
}

// Every effect of the catalogue (what `sph effects` lists) has a row in the effects table.
TEST(RunControl, EveryEffectIsDocumented) {
  std::ifstream in(std::string(SPH_SOURCE_DIR) + "/data/scenes/README.md");
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const auto a = doc.find("## Effects"), b = doc.find("\n## ", a + 1);
  ASSERT_NE(a, std::string::npos);
  const std::string table = doc.substr(a, b - a);
  for (const auto& [name, entry] : effect_catalogue())
    EXPECT_NE(table.find("| `" + name + "` |"), std::string::npos) << name << " is not in the effects table of data/scenes/README.md";
}

// The scene reader's catalogue and the factory name the same effects: none readable but unbuildable.
TEST(RunControl, EveryCataloguedEffectHasAConstructor) {
  std::vector<std::string> catalogued, built;
  for (const auto& [name, info] : effect_catalogue()) catalogued.push_back(name);
  for (const auto& [name, make] : effect_makers()) built.push_back(name);
  EXPECT_EQ(catalogued, built);
}

}  // namespace
}  // namespace sph
