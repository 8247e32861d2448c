// The surface contact model (contact/surface_contact.hpp) and the checks on bodies: nearest point
// of an outline, the law of a particle against a flat, the guards and the body history.
#include "contact/contact_law.hpp"
#include "core/error.hpp"
#include "input_error.hpp"
#include "body/geometry.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

using namespace sph;

namespace {

const std::vector<Vec2> kSquare = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

// A block (outline 4 x 2 cm, spacing 5 mm) at height y0 of its bottom face above a fixed base
// (top face y = 0), no gravity: every contact force comes from the initial overlap -y0.
std::string block_on_base(double y0, const std::string& model, const std::string& extra = "",
                          const std::string& block_velocity = "[0.0, 0.0]") {
  return "effects = [\"rigid_bodies\", \"contact.block_wall\"]\n[domain]\nmin = [-1.0, -1.0]\nmax = [1.0, 1.0]\n"
         "[time]\nend = 0.001\n[output]\nvtk = false\n"
         "[[materials]]\nname = \"alu\"\ndensity = 2700.0\nyoung_modulus = 1e8\npoisson_ratio = 0.3\n"
         "[contact]\ndamping_ratio = 0.0\nmodel = \"" + model + "\"\n" + extra +
         "[[bodies]]\nname = \"base\"\nmaterial = \"alu\"\nfixed = true\nboundary_spacing = 0.005\n"
         "rectangle = {min = [-0.5, -0.02], max = [0.5, 0.0]}\n"
         "[[bodies]]\nname = \"block\"\nmaterial = \"alu\"\nboundary_spacing = 0.005\nvelocity = " + block_velocity +
         "\nrectangle = {min = [-0.02, " + std::to_string(y0) + "], max = [0.02, " + std::to_string(y0 + 0.02) + "]}\n";
}

}  // namespace

TEST(Outline, NearestPointOutsideAtAnEdgeAndAtACorner) {
  // Beside an edge: the edge's point and normal.
  OutlinePoint o = nearest_on_outline(kSquare, {3.0, 0.5});
  EXPECT_NEAR(o.distance, 2.0, 1e-15);
  EXPECT_NEAR((o.point - Vec2(1.0, 0.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((o.normal - Vec2(1.0, 0.0)).norm(), 0.0, 1e-15);
  // Beyond a corner: the vertex, with the normal from the vertex to the point.
  o = nearest_on_outline(kSquare, {2.0, 2.0});
  EXPECT_NEAR(o.distance, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR((o.point - Vec2(1.0, 1.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((o.normal - Vec2(1.0, 1.0).normalized()).norm(), 0.0, 1e-15);
}

TEST(Outline, InsideIsNegativeWithTheNearestEdgesNormal) {
  const OutlinePoint o = nearest_on_outline(kSquare, {0.25, 0.9});
  EXPECT_NEAR(o.distance, -0.1, 1e-15);
  EXPECT_NEAR((o.normal - Vec2(0.0, 1.0)).norm(), 0.0, 1e-15);
}

TEST(Outline, CoverIsTheLargestGapToTheParticles) {
  // Particles at the four corners only: the mid-edge points are 1 from the nearest.
  EXPECT_NEAR(outline_cover(kSquare, kSquare), 1.0, 1e-12);
}

TEST(Outline, PenetrationDepthBySeparatingAxes) {
  std::vector<Vec2> b = kSquare;
  for (auto& v : b) v += Vec2(1.5, 0.0);
  EXPECT_NEAR(penetration_depth(kSquare, b), 0.5, 1e-15);
  for (auto& v : b) v += Vec2(1.0, 0.0);
  EXPECT_LT(penetration_depth(kSquare, b), 0.0);
}

// A disc of radius s/2 against a flat (h* = s): F = K delta^1.5 with K = E*/(3 sqrt(s)).
TEST(SurfaceLaw, ParticleOnAFlatIsHertzWithTheParticlesSpacing) {
  Material m;
  m.young = 1e8;
  m.poisson = 0.3;
  ContactSide p = material_side(m), wall = material_side(m);
  p.spacing = 0.005;
  p.mass = 0.1;
  wall.mass = std::numeric_limits<double>::infinity();
  const PairLaw law = surface_law(p, wall);
  EXPECT_DOUBLE_EQ(law.reach, 0.0025);
  EXPECT_DOUBLE_EQ(law.h_eq, 0.005);
  const double Es = 1e8 / (2 * (1 - 0.09));
  EXPECT_NEAR(law.K, Es / (3 * std::sqrt(0.005)), 1e-9 * law.K);
  Vec2 shear = Vec2::Zero();
  const ContactForce f = contact_force_along(law, {0, 1}, 1e-6, Vec2::Zero(), {}, shear, 1e-6, law.m_eff);
  EXPECT_NEAR(f.on_a.y(), law.K * std::pow(1e-6, 1.5), 1e-12 * law.K * 1e-9);
}

// The whole effect: a block pressed 1 um into a flat base. Each pass (block particles on the
// base's outline, base particles under the block on the block's outline) counts half, so the
// normal force is (n_block K(s) + n_base K(s)) / 2 delta^1.5, straight up, without torque, and
// no horizontal force (a flat face on a flat face).
TEST(SurfaceContact, FlatOnFlatCountsEachPassHalf) {
  const double delta = 1e-6;
  Simulation sim(parse_scene(block_on_base(-delta, "surface"), "flat.toml"));
  const RigidBody& b = sim.state().rigid.bodies[1];
  const double Es = 1e8 / (2 * (1 - 0.09)), K = Es / (3 * std::sqrt(0.005));
  // Block: 8 bottom particles (the row inset 2.5 mm: 3.5 cm / 5 mm + 1, corners included); base:
  // the particles with x in [-0.02, 0.02] (x = -0.4975 + 0.005 k on the inset 1 m edge): 8.
  const double F = 0.5 * (8 + 8) * K * std::pow(delta, 1.5);
  EXPECT_NEAR(b.force_fast.y(), F, 1e-6 * F);
  EXPECT_NEAR(b.force_fast.x(), 0.0, 1e-9 * F);
  EXPECT_NEAR(b.torque_fast, 0.0, 1e-9 * F * 0.02);
}

// The contact's dashpots (contact/body_dashpots.hpp): the block above, pressed 1 um in and moving
// down at v, is damped as one contact of stiffness K = sum of its springs' dF/d delta on the
// block's mass, C = 2 zeta sqrt(M K), with either model. Surface: the 16 springs of the two passes
// count half (K = 8 x 1.5 K(s) sqrt(delta)); particles: the 8 block particles sit straight above 8
// base particles (both rows at x = -0.0175 + 0.005 i), h* = s/2. Round-off of sums of 16 terms.
TEST(BodyContact, ContactIsDampedAsOneWithTheBodiesReducedMass) {
  const double delta = 1e-6, v = 1e-3, zeta = 0.3, M = 0.04 * 0.02 * 2700.0, Es = 1e8 / (2 * (1 - 0.09));
  for (const std::string model : {"surface", "particles"}) {
    const double h = model == "surface" ? 0.005 : 0.0025;
    const double K = 8 * 1.5 * Es / (3 * std::sqrt(h)) * std::sqrt(delta);
    auto force = [&](double speed) {
      std::string text = block_on_base(-delta, model, "", "[0.0, " + std::to_string(-speed) + "]");
      text.replace(text.find("damping_ratio = 0.0"), 19, "damping_ratio = " + std::to_string(zeta));
      Simulation sim(parse_scene(text, "damped.toml"));
      return sim.state().rigid.bodies[1].force_fast.y();
    };
    const double C = (force(v) - force(0)) / v;
    EXPECT_NEAR(C, 2 * zeta * std::sqrt(M * K), 1e-9 * C) << model;
  }
}

TEST(SurfaceContact, BlockHalfInsideAnotherIsAnInputErrorNamingBothAndTheDepth) {
  expect_input_error(block_on_base(-0.01, "surface"), "'base' and 'block' overlap by 0.01 m at t = 0");
  expect_input_error(block_on_base(-0.01, "particles"), "allowed: the static overlap of resting contact");
}

TEST(SurfaceContact, UnknownModelIsAnInputError) {
  expect_input_error(block_on_base(0.0, "smooth"), "model");
  expect_input_error(block_on_base(0.0, "surface", "block_wall_model = \"rough\"\n"), "block_wall_model");
}

TEST(BodyGuards, ABodyLeavingTheDomainStopsTheRun) {
  // 30 m/s upward from y = 0: the domain's top (y = 1 m) is reached within 0.033 s.
  std::string text = block_on_base(0.001, "surface", "", "[0.0, 30.0]");
  text.replace(text.find("end = 0.001"), 11, "end = 0.1");
  Simulation sim(parse_scene(text, "flying.toml"));
  try {
    sim.run({});
    FAIL() << "no guard trip";
  } catch (const RunAborted& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("left the domain"), std::string::npos) << m;
    EXPECT_NE(m.find("'block'"), std::string::npos) << m;
  }
}

TEST(BodyHistory, BodiesCsvHoldsEveryOutputTimeInDoublePrecision) {
  std::string text = block_on_base(0.001, "surface", "", "[0.5, 0.0]");
  text.replace(text.find("vtk = false"), 11, "vtk = false\nevery = 0.0005");
  const auto dir = std::filesystem::temp_directory_path() / "sph_bodies_csv_test";
  std::filesystem::remove_all(dir);
  Simulation sim(parse_scene(text, "history.toml"));
  RunOptions opt;
  opt.out_dir = dir.string();
  const auto summary = sim.run(opt);
  std::ifstream in(dir / "bodies.csv");
  std::string header, line, last;
  std::getline(in, header);
  EXPECT_EQ(header, "t_s,body,x_m,y_m,angle_rad,vx_m_per_s,vy_m_per_s,omega_rad_per_s");
  int rows = 0;
  while (std::getline(in, line)) ++rows, last = line;
  EXPECT_EQ(rows, 3 * 2);  // t = 0, 0.0005, 0.001; two bodies each
  // The last row is the block at the end (t within half a step of 1 ms): x = 0.5 m/s x t, free
  // flight, to round-off of 17 digits.
  const double t = std::stod(last), x = std::stod(last.substr(last.find(",block,") + 7));
  EXPECT_NEAR(t, 0.001, 1e-4);
  EXPECT_NEAR(x, 0.5 * t, 1e-15);
  EXPECT_NEAR(summary["bodies"][1]["centre_m"][0].get<double>(), x, 1e-15);
  std::filesystem::remove_all(dir);
}
