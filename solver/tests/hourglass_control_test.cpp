// Hourglass control (soil/hourglass_control.hpp): it leaves a linear motion alone, resists the SPH
// gradient's zigzag mode with the force of its formula, conserves linear momentum, turns its stored
// vector with a rigid spin, and rejects scenes it cannot serve.
#include "input_error.hpp"
#include "reference_kernel.hpp"

#include "run/simulation.hpp"
#include "soil/hourglass_control.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace sph {
namespace {

constexpr double kSpacing = 0.01, kRho = 2000.0, kYoung = 1.0e6, kPoisson = 0.3, kXi = 4.0;
constexpr int kSide = 16;  // particles per side of the patch

std::string scene_text(const std::string& soil_effect = "soil.elastic", const std::string& gradient = "corrected",
                       const std::string& hourglass = "[hourglass]\ncoefficient = 4.0\n") {
  const std::string side = std::to_string(kSide * kSpacing);
  return R"(
effects = [")" + soil_effect + R"(", "stabilisation.hourglass"]
[domain]
min = [-1.0, -1.0]
max = [2.0, 2.0]
[time]
end = 1.0
dt = 1e-9
[output]
vtk = false
[kernel]
velocity_gradient = ")" + gradient + R"("
[[materials]]
name = "m"
density = 2000.0
young_modulus = 1.0e6
poisson_ratio = 0.3
friction_angle = 30.0
[[soil]]
material = "m"
spacing = 0.01
rectangle = { min = [0.0, 0.0], max = [)" + side + ", " + side + R"(] }
)" + hourglass;
}

constexpr double kShear = kYoung / (2.0 * (1.0 + kPoisson));

// sum_b V_b (dW/dr / r)_ab over an interior particle's full lattice (negative), with the tests' own
// kernel (reference_kernel.hpp); `odd_columns`: the neighbours in columns at odd offsets only.
double lattice_weight_sum(double h, bool odd_columns) {
  const double sigma = reference::spline_normalisation_2d() / (h * h);
  double sum = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      const double r = std::hypot(i, j) * kSpacing;
      if (r == 0.0 || r >= 2.0 * h || (odd_columns && i % 2 == 0)) continue;
      sum += kSpacing * kSpacing * sigma * reference::spline_shape_derivative(r / h) / (h * r);
    }
  return sum;
}

struct Patch {
  Simulation sim{parse_scene(scene_text(), "hourglass.toml")};
  HourglassControl* hg = sim.find_effect<HourglassControl>();
  SoilParticles& soil = sim.state().soil;
  // One step of dt from the velocities set now (the first half kick must not change them).
  void step(double dt) {
    for (auto& a : soil.a) a.setZero();
    sim.state().dt = dt;
    sim.step();
  }
  // Column index of a particle from its start position.
  int column(std::size_t a) const { return static_cast<int>(std::lround(soil.x0[a].x() / kSpacing - 0.5)); }
  // Particles at least two kernel supports inside the patch: a full, symmetric lattice around them.
  bool interior(std::size_t a) const {
    const double margin = 2.0 * sim.state().kernel->support(), side = kSide * kSpacing;
    const Vec2& x = soil.x0[a];
    return std::min({x.x(), x.y(), side - x.x(), side - x.y()}) >= margin;
  }
  // Alternate columns moving up and down at speed u: the SPH gradient's zero-energy mode.
  double zigzag_speed(std::size_t a, double u) const { return column(a) % 2 ? u : -u; }
  void set_zigzag(double u) {
    for (std::size_t a = 0; a < soil.size(); ++a) soil.v[a] = Vec2(0.0, zigzag_speed(a, u));
  }
  double max_acc() const {
    double m = 0;
    for (const Vec2& a : hg->acceleration()) m = std::max(m, a.norm());
    return m;
  }
};

// A linear field (strain and spin) is reproduced by the corrected gradient at every particle, edges
// included, and e_ab is taken at the step's start, where L belongs: e_ab = v_ab - L x_ab = 0 to
// round-off (terms of the zigzag's size, 1e-16 relative, over ~20 pairs: below 1e-12 of it). Even a
// step as long as the motion's time scale (dt |L| = 0.1) must not matter.
TEST(HourglassControl, LinearMotionFeelsNothing) {
  Patch linear, zigzag;
  Eigen::Matrix2d L;
  L << 0.3, -0.7, 0.4, -0.2;  // 1/s: stretch, shear and spin
  const Vec2 c(0.5 * kSide * kSpacing, 0.5 * kSide * kSpacing);
  for (std::size_t a = 0; a < linear.soil.size(); ++a) linear.soil.v[a] = L * (linear.soil.x[a] - c);
  zigzag.set_zigzag(L.norm() * kSpacing);
  linear.step(0.1);
  zigzag.step(0.1);
  ASSERT_GT(zigzag.max_acc(), 0.0);
  EXPECT_LT(linear.max_acc(), 1e-12 * zigzag.max_acc());
}

// Alternate columns moving up and down: the SPH gradient is zero for it at interior particles (the
// +-dx columns cancel in the sum), so the stress never sees it; the penalty is the whole pair sum,
// a_a = xi G / rho dt sum_b V_b (dW/dr / r) (v_a - v_b), written here with the tests' own kernel
// (reference_kernel.hpp). It opposes the particle's motion. Tolerance: the lattice moved by 1e-11 m
// (1e-9 of a spacing) in the step, and round-off of a sum of ~20 terms.
TEST(HourglassControl, ZigzagIsResistedByItsFormula) {
  Patch p;
  const double u = 1e-2;  // m/s
  p.set_zigzag(u);
  const double dt = 1e-9;
  p.step(dt);
  // Neighbours of an interior particle: columns at odd offsets move the other way (v_a - v_b = 2 v_a).
  const double sum = 2.0 * lattice_weight_sum(p.sim.scene().h_over_dx * kSpacing, true);
  int checked = 0;
  for (std::size_t a = 0; a < p.soil.size(); ++a) {
    if (!p.interior(a)) continue;
    const double va = p.zigzag_speed(a, u);
    const double want = kXi * kShear / kRho * dt * sum * va;
    const Vec2 got = p.hg->acceleration()[a];
    EXPECT_LT(got.y() * va, 0.0);
    EXPECT_NEAR(got.y(), want, 1e-8 * std::abs(want));
    EXPECT_NEAR(got.x(), 0.0, 1e-8 * std::abs(want));
    ++checked;
  }
  EXPECT_GE(checked, 16);
  // Once per step: evaluating the forces again at the same state adds nothing to the stored vectors.
  const std::vector<Vec2> once = p.hg->acceleration();
  p.hg->forces(p.sim.state());
  EXPECT_EQ(p.hg->acceleration(), once);
}

// The penalty's time-step bound holds from the first force evaluation (a fixed time.dt is checked
// against it before any step): finite, and 1 / sqrt(2 max_a sum_b K_ab) with K_ab = xi G V_b |dW/dr| / (r rho)
// for an interior particle's full lattice, the largest sum on a uniform patch.
TEST(HourglassControl, TimeStepBoundFromTheStart) {
  Patch p;
  const double sum = -lattice_weight_sum(p.sim.scene().h_over_dx * kSpacing, false);
  const double want = 1.0 / std::sqrt(2.0 * kXi * kShear / kRho * sum);
  EXPECT_NEAR(p.hg->stable_dt(p.sim.state()), want, 1e-12 * want);  // round-off of the lattice sum
}

// A checkpoint carries the stored vectors: a restored effect continues with the same ones.
TEST(HourglassControl, CheckpointKeepsTheStoredVectors) {
  Patch p;
  p.set_zigzag(1e-2);
  p.step(1e-9);
  std::stringstream file;
  p.hg->save(file);
  Patch q;
  q.hg->restore(file);
  EXPECT_EQ(q.hg->acceleration(), p.hg->acceleration());
  EXPECT_EQ(q.hg->stable_dt(q.sim.state()), p.hg->stable_dt(p.sim.state()));
}

// Each pair's term is antisymmetric (xi G_ab V_a V_b): one step's increments sum to zero,
// sum_a m_a a_a^hg = 0, free edges and all.
TEST(HourglassControl, ConservesLinearMomentum) {
  Patch p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  for (auto& v : p.soil.v) v = Vec2(noise(rng), noise(rng));
  p.step(1e-9);
  Vec2 total = Vec2::Zero();
  double scale = 0;
  for (std::size_t a = 0; a < p.soil.size(); ++a) {
    total += p.soil.m[a] * p.hg->acceleration()[a];
    scale += p.soil.m[a] * p.hg->acceleration()[a].norm();
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(total.norm(), 1e-13 * scale);  // round-off of a sum over the patch
}

// A rigid spin changes no pair's unexplained velocity and turns the stored vector by the angle the
// body turned, Omega dt (here 0.3 rad: a wrong sense of rotation would be 2 sin 0.3 = 0.59 of the
// vector away). Interior particles: around them the drifted lattice is still centrally symmetric, so
// the step's own motion (e_ab = dt Omega^2 x_ab, radial) sums to zero there, to round-off.
TEST(HourglassControl, RigidSpinTurnsTheStoredVector) {
  Patch p;
  p.set_zigzag(10.0);
  p.step(1e-9);
  const std::vector<Vec2> before = p.hg->acceleration();
  // Back onto the exact lattice: the zigzag's 1e-8 m would break the symmetry by 1e-6, and the
  // radial terms below, ~5e4 times the stored vector, would not cancel to better than 0.05 of it.
  p.soil.x = p.soil.x0;
  p.sim.state().build_neighbours(p.sim.state().kernel->support());
  const double omega = 3.0, dt = 0.1;  // rad/s, s: 0.3 rad in one step
  const Vec2 c(0.5 * kSide * kSpacing, 0.5 * kSide * kSpacing);
  for (std::size_t a = 0; a < p.soil.size(); ++a) {
    const Vec2 r = p.soil.x[a] - c;
    p.soil.v[a] = omega * Vec2(-r.y(), r.x());
  }
  p.step(dt);
  const Eigen::Rotation2Dd turn(omega * dt);
  int checked = 0;
  for (std::size_t a = 0; a < p.soil.size(); ++a) {
    if (!p.interior(a)) continue;
    const Vec2 want = turn * before[a];
    // Round-off of the radial terms' cancellation: ~20 terms x 1e-16 x 5e4 = 1e-10 of the vector.
    EXPECT_LT((p.hg->acceleration()[a] - want).norm(), 1e-8 * before[a].norm());
    ++checked;
  }
  EXPECT_GE(checked, 16);
}

TEST(HourglassControl, RejectsScenesItCannotServe) {
  expect_input_error(scene_text("soil.drucker_prager"), "needs the elastic soil 'soil.elastic'");
  expect_input_error(scene_text("soil.elastic", "standard"), "needs [kernel] velocity_gradient = \"corrected\"");
  expect_input_error(scene_text("soil.elastic", "corrected", "[hourglass]\ncoefficient = 0.0\n"), "coefficient");
  expect_input_error(scene_text("soil.elastic", "corrected", "[hourglass]\ncoefficient = 25.0\n"), "25");
  expect_input_error(scene_text("soil.elastic", "corrected", ""), "hourglass");
}

}  // namespace
}  // namespace sph
