// Rigid bodies (eqs 14-18): mass properties from geometry, boundary particles, free rotation,
// bad input.
#include "core/error.hpp"
#include "body/geometry.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include "input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

using namespace sph;

namespace {

std::string scene_text(const std::string& bodies, const std::string& extra = "", double density = 2500,
                       const std::string& effects = "\"rigid_bodies\"") {
  return "effects = [" + effects + "]\n[domain]\nmin = [-5.0, -5.0]\nmax = [5.0, 5.0]\n"
         "[time]\nend = 0.1\ndt = 1e-4\n[output]\nvtk = false\n"
         "[[materials]]\nname = \"alu\"\ndensity = " + std::to_string(density) +
         "\nyoung_modulus = 6.9e10\npoisson_ratio = 0.3\n" + extra + bodies;
}

}  // namespace

// Mass and polar moment per unit thickness of a b x h rectangle: rho b h and rho b h (b^2+h^2)/12,
// whatever its position and angle; round-off of the shoelace sums only (1e-12 relative).
TEST(RigidBody, RectangleMassAndInertiaFromGeometry) {
  const double b = 0.4, h = 0.1, rho = 2500;
  Simulation sim(parse_scene(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                                        "rectangle = {centre = [1.0, 2.0], width = 0.4, height = 0.1, angle = 30.0}\n"),
                             "rect.toml"));
  const RigidBody& body = sim.state().rigid.bodies.at(0);
  EXPECT_NEAR(body.mass, rho * b * h, 1e-12 * rho * b * h);
  const double I = rho * b * h * (b * b + h * h) / 12;
  EXPECT_NEAR(body.inertia, I, 1e-12 * I);
  EXPECT_NEAR(body.com.x(), 1.0, 1e-12);
  EXPECT_NEAR(body.com.y(), 2.0, 1e-12);
  EXPECT_NEAR(body.angle, 30.0 * std::numbers::pi / 180, 1e-15);
}

// A polygon given clockwise and off the origin: the triangle (0,0),(3,0),(0,3) has area 4.5,
// centroid (1,1) and polar moment about it I_x + I_y = 2 * (b h^3/36) = 4.5 for legs 3 (exact).
TEST(RigidBody, PolygonMassProperties) {
  const auto m = mass_properties({{0, 0}, {3, 0}, {0, 3}});
  EXPECT_NEAR(m.area, 4.5, 1e-12);
  EXPECT_NEAR(m.centroid.x(), 1.0, 1e-12);
  EXPECT_NEAR(m.centroid.y(), 1.0, 1e-12);
  EXPECT_NEAR(m.polar_moment, 4.5, 1e-12);
  EXPECT_FALSE(convex_ccw({{0, 0}, {0, 3}, {3, 0}}));                 // clockwise
  EXPECT_FALSE(convex_ccw({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}));  // re-entrant
}

// 0.4 x 0.1 at spacing 0.01: 40 + 10 + 40 + 10 = 100 particles, consecutive ones 0.01 apart
// (to round-off), corners included, every one on the outline.
// Particles sit on the outline inset by half the spacing (body/geometry.hpp): for a 0.4 x 0.1
// rectangle at spacing 0.01 that is the 0.39 x 0.09 rectangle, 39 + 9 + 39 + 9 = 96 equal parts.
TEST(RigidBody, BoundaryParticlesEquiSpacedOnInsetOutline) {
  Simulation sim(parse_scene(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                                        "rectangle = {min = [0.0, 0.0], max = [0.4, 0.1]}\n"),
                             "rect.toml"));
  const auto& p = sim.state().rigid.particles;
  ASSERT_EQ(p.size(), 96u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR((p.x[(i + 1) % p.size()] - p.x[i]).norm(), 0.01, 1e-12) << i;
    const Vec2& x = p.x[i];
    const double to_edge =
        std::min({std::abs(x.x() - 0.005), std::abs(x.x() - 0.395), std::abs(x.y() - 0.005), std::abs(x.y() - 0.095)});
    EXPECT_LT(to_edge, 1e-12) << i;
    EXPECT_NEAR(p.spacing[i], 0.01, 0.0);
  }
  EXPECT_NEAR(p.x[0].x(), 0.005, 1e-12);  // the inset corner
  EXPECT_NEAR(p.x[0].y(), 0.005, 1e-12);
  // Mass and inertia still come from the true outline.
  const auto& b = sim.state().rigid.bodies[0];
  EXPECT_NEAR(b.mass, 2500.0 * 0.4 * 0.1, 1e-9);
}

// A free body spinning and translating with no force: Omega stays exactly (nothing changes it),
// the com moves V t, and every particle keeps its distance to the com and to its neighbour
// (placement is a rotation of fixed offsets; 1e-12 m is round-off over 1000 steps).
TEST(RigidBody, FreeRotationKeepsOmegaAndShape) {
  Simulation sim(parse_scene(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                                        "velocity = [1.0, -0.5]\nangular_velocity = 7.0\n"
                                        "rectangle = {centre = [0.0, 0.0], width = 0.2, height = 0.1}\n"),
                             "spin.toml"));
  const auto p0 = sim.state().rigid.particles.x;
  for (int k = 0; k < 1000; ++k) sim.step();
  const auto& st = sim.state();
  const RigidBody& b = st.rigid.bodies[0];
  EXPECT_EQ(b.omega, 7.0);
  EXPECT_NEAR(b.angle, 7.0 * st.t, 1e-12);
  EXPECT_NEAR(b.com.x(), 1.0 * st.t, 1e-12);
  EXPECT_NEAR(b.com.y(), -0.5 * st.t, 1e-12);
  const auto& p = st.rigid.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR((p.x[i] - b.com).norm(), p0[i].norm(), 1e-12);
    EXPECT_NEAR((p.x[(i + 1) % p.size()] - p.x[i]).norm(), (p0[(i + 1) % p.size()] - p0[i]).norm(), 1e-12);
    // eq. 18: v_i = V + Omega x r_i
    const Vec2 r = p.x[i] - b.com;
    EXPECT_NEAR((p.v[i] - (b.vel + b.omega * Vec2(-r.y(), r.x()))).norm(), 0.0, 1e-12);
  }
}

// A held body does not move before its release time and falls freely after it.
TEST(RigidBody, HeldBodyMovesFromReleaseTime) {
  Simulation sim(parse_scene(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\nrelease_time = 0.05\n"
                                        "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n",
                                        "[gravity]\nacceleration = [0.0, -10.0]\n", 2500, "\"gravity\", \"rigid_bodies\""),
                             "held.toml"));
  while (sim.state().t < 0.05 - 1e-9) sim.step();
  EXPECT_EQ(sim.state().rigid.bodies[0].com.y(), 0.0);
  while (sim.state().t < 0.1 - 1e-9) sim.step();
  // Leapfrog is exact for constant acceleration; the release may fall one step either side of
  // 0.05 s (t is a sum of dt's), which shifts the fall by at most g t dt.
  const double t = sim.state().t - 0.05;
  EXPECT_NEAR(sim.state().rigid.bodies[0].com.y(), -0.5 * 10.0 * t * t, 1e-12 + 10.0 * 1e-4 * t);
}

// A prescribed body is at rest before prescribed_from and then moves at prescribed_velocity
// whatever acts on it (gravity here); its particles follow it rigidly.
TEST(RigidBody, PrescribedBodyFollowsItsVelocity) {
  Simulation sim(parse_scene(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                                        "prescribed_velocity = [0.2, 0.0]\nprescribed_from = 0.05\n"
                                        "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n",
                                        "[gravity]\nacceleration = [0.0, -10.0]\n", 2500, "\"gravity\", \"rigid_bodies\""),
                             "prescribed.toml"));
  const RigidBody& b = sim.state().rigid.bodies[0];
  const Vec2 p0 = sim.state().rigid.particles.x[0];
  while (sim.state().t < 0.05 - 1e-9) sim.step();
  EXPECT_EQ(b.com, Vec2::Zero());
  while (sim.state().t < 0.1 - 1e-9) sim.step();
  // The start may fall one step (1e-4 s) either side of 0.05 s (t is a sum of dt's).
  EXPECT_NEAR(b.com.x(), 0.2 * (sim.state().t - 0.05), 0.2 * 1e-4 + 1e-12);
  EXPECT_EQ(b.com.y(), 0.0);
  EXPECT_EQ(b.vel, Vec2(0.2, 0.0));
  EXPECT_NEAR((sim.state().rigid.particles.x[0] - p0 - b.com).norm(), 0.0, 1e-12);
}

// With a ramp the velocity rises linearly: after from + ramp the body has travelled v (t - from -
// ramp / 2) (the leapfrog integrates the linear rise exactly up to one step of timing).
TEST(RigidBody, PrescribedRampIsLinear) {
  Simulation sim(parse_scene(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                                        "prescribed_velocity = [0.0, -0.3]\nprescribed_from = 0.02\nprescribed_ramp = 0.04\n"
                                        "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n"),
                             "ramp.toml"));
  const RigidBody& b = sim.state().rigid.bodies[0];
  while (sim.state().t < 0.04 - 1e-9) sim.step();
  EXPECT_NEAR(b.vel.y(), -0.3 * 0.5, 0.3 * 1e-4 / 0.04 + 1e-12);
  while (sim.state().t < 0.1 - 1e-9) sim.step();
  EXPECT_NEAR(b.com.y(), -0.3 * (sim.state().t - 0.02 - 0.02), 0.3 * 2e-4);
}

// A shaken body (prescribed_acceleration) follows x = A (tau - sin(w tau) / w) / w from rest for
// its cycles and then stands still. The drift is integrated with the velocity of each kick, so its
// position carries an O(dt) error: A dt tau / 2 ~ 2e-6 m here; 1e-5 m bounds it.
TEST(RigidBody, PrescribedShakingFollowsItsAcceleration) {
  Simulation sim(parse_scene(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                                        "prescribed_acceleration = [2.0, 0.0]\nprescribed_frequency = 5.0\n"
                                        "prescribed_cycles = 2\nprescribed_from = 0.01\n"
                                        "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n"),
                             "shake.toml"));
  const RigidBody& b = sim.state().rigid.bodies[0];
  const double A = 2.0, w = 2 * std::numbers::pi * 5.0;
  auto x_of = [&](double tau) { return A * (tau - std::sin(w * tau) / w) / w; };
  while (sim.state().t < 0.01 + 0.13 - 1e-9) sim.step();
  EXPECT_NEAR(b.com.x(), x_of(sim.state().t - 0.01), 1e-5);
  EXPECT_EQ(b.omega, 0.0);
  while (sim.state().t < 0.6 - 1e-9) sim.step();  // after the 2 cycles (0.4 s): at rest, moved x_of(0.4)
  EXPECT_NEAR(b.vel.x(), 0.0, 1e-12);
  EXPECT_NEAR(b.com.x(), x_of(0.4), 1e-5);
}

// A free block thrown at a prescribed body at rest bounces off it; the prescribed body does not
// move (infinite mass in contacts) but the contact force on it is summed in its force, so a load on
// it can be read.
TEST(RigidBody, PrescribedBodyTakesContactForceWithoutMoving) {
  const std::string bodies =
      "[[bodies]]\nname = \"pusher\"\nmaterial = \"alu\"\nboundary_spacing = 0.01\nprescribed_velocity = [0.0, 0.0]\n"
      "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n"
      "[[bodies]]\nname = \"free\"\nmaterial = \"alu\"\nboundary_spacing = 0.01\nvelocity = [-1.0, 0.0]\n"
      "rectangle = {centre = [0.105, 0.0], width = 0.1, height = 0.1}\n";
  std::string text = scene_text(bodies, "[contact]\ndamping_ratio = 0.0\n", 2500,
                                "\"rigid_bodies\", \"contact.block_block\"");
  text.replace(text.find("dt = 1e-4"), 9, "dt = 1e-6");
  Simulation sim(parse_scene(text, "pusher.toml"));
  const auto& bodies_now = sim.state().rigid.bodies;
  double push = 0;
  while (sim.state().t < 0.02) {
    sim.step();
    push = std::min(push, bodies_now[0].force_fast.x());
  }
  EXPECT_EQ(bodies_now[0].com, Vec2::Zero());
  EXPECT_GT(bodies_now[1].vel.x(), 0.9);   // elastic bounce (no damping): back at ~ +1 m/s
  EXPECT_LT(push, 0.0);                    // the free block pushed the prescribed one toward -x
}

TEST(RigidBody, BadInput) {
  const auto fails = expect_input_error;
  fails(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                   "rectangle = {centre = [0.0, 0.0], width = 0.0, height = 0.1}\n"), "width");
  fails(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                   "rectangle = {centre = [0.0, 0.0], width = 0.1, height = -0.1}\n"), "height");
  fails(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                   "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n", "", 0.0), "density");
  fails(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                   "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n", "", -5.0), "density");
  fails(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.2\n"
                   "rectangle = {centre = [0.0, 0.0], width = 0.5, height = 0.1}\n"), "larger than half the block");
  fails(scene_text("[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                   "polygon = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.2], [2.0, 2.0], [0.0, 2.0]]\n"), "convex");
  fails(scene_text("[[bodies]]\nmaterial = \"steel\"\nboundary_spacing = 0.01\n"
                   "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n"), "names no [[materials]]");
  fails(scene_text(""), "no [[bodies]]");
  const std::string box = "[[bodies]]\nmaterial = \"alu\"\nboundary_spacing = 0.01\n"
                          "rectangle = {centre = [0.0, 0.0], width = 0.1, height = 0.1}\n";
  fails(scene_text(box + "fixed = true\nprescribed_velocity = [0.1, 0.0]\n"), "a wall never moves");
  fails(scene_text(box + "velocity = [0.1, 0.0]\nprescribed_velocity = [0.1, 0.0]\n"), "given with a prescribed motion");
  const std::string shake = "prescribed_acceleration = [1.0, 0.0]\nprescribed_frequency = 4.0\n";
  fails(scene_text(box + shake), "prescribed_cycles'");
  fails(scene_text(box + shake + "prescribed_cycles = 0\n"), "prescribed_cycles'");
  fails(scene_text(box + "prescribed_acceleration = [1.0, 0.0]\nprescribed_cycles = 2\n"), "prescribed_frequency'");
  fails(scene_text(box + shake + "prescribed_cycles = 2\nprescribed_velocity = [0.1, 0.0]\n"), "one prescribed motion");
  fails(scene_text(box + shake + "prescribed_cycles = 2\nprescribed_ramp = 0.1\n"), "prescribed_ramp'");
  fails(scene_text(box + "prescribed_frequency = 4.0\n"), "without prescribed_velocity or prescribed_acceleration");
  fails(scene_text(box + "release_time = 0.1\nprescribed_velocity = [0.1, 0.0]\n"), "given with release_time");
  fails(scene_text(box + "prescribed_from = 0.1\n"), "without prescribed_velocity");
  fails(scene_text(box + "prescribed_ramp = 0.1\n"), "without prescribed_velocity");
  fails(scene_text(box + "prescribed_velocity = [0.1, 0.0]\nprescribed_from = -1.0\n"), "prescribed_from");
}

// A disc's mass and polar moment per unit thickness: rho pi r^2 and m r^2 / 2 (a solid disc, not a
// ring's m r^2): what sets how it rolls, a = g sin(theta) / (1 + I / (m r^2)).
TEST(RigidBody, DiscMassAndInertia) {
  const double rho = 2500, r = 0.01;
  Simulation sim(parse_scene(scene_text("[[bodies]]\nmaterial = \"alu\"\ndisc = {centre = [0.5, 0.2], diameter = 0.02}\n"),
                             "disc.toml"));
  const RigidBody& body = sim.state().rigid.bodies.at(0);
  const double m = rho * std::numbers::pi * r * r;
  EXPECT_NEAR(body.mass, m, 1e-12 * m);
  EXPECT_NEAR(body.inertia, 0.5 * m * r * r, 1e-12 * m * r * r);
}

// A disc rolls down a rough slope without slipping (mu = 0.6 > tan(theta) / 3) with the surface
// contact: its centre accelerates at g sin(theta) / (1 + I / (m r^2)) = (2/3) g sin(theta), and the
// contact point is at rest (v = -omega r). The slope is rotated gravity on a flat fixed base. 2 %:
// the tangential spring stretches before it carries the rolling friction, within milliseconds of
// the 0.2 s.
TEST(RigidBody, DiscRollsWithoutSlipping) {
  const double theta = 20 * std::numbers::pi / 180, g = 9.81;
  const std::string scene =
      "effects = [\"gravity\", \"rigid_bodies\", \"contact.block_wall\", \"friction\"]\n"
      "[domain]\nmin = [-0.5, -0.5]\nmax = [1.5, 0.5]\n[time]\nend = 0.2\n[output]\nvtk = false\n"
      "[gravity]\nacceleration = [" + std::to_string(g * std::sin(theta)) + ", " + std::to_string(-g * std::cos(theta)) + "]\n"
      "[[materials]]\nname = \"a\"\ndensity = 2700.0\nyoung_modulus = 1.0e8\npoisson_ratio = 0.3\n"
      "[contact]\ndamping_ratio = 0.5\nmodel = \"surface\"\n[friction]\npairs = [{a = \"a\", b = \"a\", mu = 0.6}]\n"
      "[[bodies]]\nname = \"base\"\nmaterial = \"a\"\nfixed = true\nboundary_spacing = 0.002\n"
      "rectangle = {min = [-0.1, -0.02], max = [1.0, 0.0]}\n"
      "[[bodies]]\nname = \"disc\"\nmaterial = \"a\"\ndisc = {centre = [0.0, 0.01], diameter = 0.02}\n";
  Simulation sim(parse_scene(scene, "rolling.toml"));
  const RigidBody& d = sim.state().rigid.bodies[1];
  const double x0 = d.com.x();
  sim.run(RunOptions{});
  const double t = sim.state().t, expected = g * std::sin(theta) * t * t / 3;
  EXPECT_NEAR(d.com.x() - x0, expected, 0.02 * expected);
  EXPECT_NEAR(d.vel.x(), -d.omega * 0.01, 0.02 * std::abs(d.vel.x()));
}
