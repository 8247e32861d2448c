// The surface contact model (contact/surface_contact.hpp) and the checks on bodies: nearest point
// of an outline, the law of a particle against a flat, the guards and the body history.
#include "contact/contact_law.hpp"
#include "core/error.hpp"
#include "input_error.hpp"
#include "body/geometry.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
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

namespace {

// nearest_on_outline as it was before it normalised only the nearest edge: the reference it must
// match bit for bit.
OutlinePoint nearest_every_edge(const std::vector<Vec2>& p, const Vec2& q) {
  OutlinePoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2 e = p[(k + 1) % p.size()] - p[k], r = q - p[k];
    if (e.x() * r.y() - e.y() * r.x() <= 0.0) inside = false;
    const Vec2 c = p[k] + std::clamp(r.dot(e) / e.squaredNorm(), 0.0, 1.0) * e;
    if (const double d2 = (q - c).squaredNorm(); d2 < best_d2) {
      best_d2 = d2;
      best.point = c;
      best.normal = Vec2(e.y(), -e.x()).normalized();
    }
  }
  best.distance = inside ? -std::sqrt(best_d2) : std::sqrt(best_d2);
  if (!inside && best.distance > 0) best.normal = (q - best.point) / best.distance;
  return best;
}

// Convex outlines: squares (ties on their diagonals), rotated rectangles and random convex
// polygons (points of an ellipse in angular order), with query points at random, on the vertices,
// at mid-edges and on the diagonals, inside and out.
struct OutlineCase {
  std::vector<Vec2> polygon;
  std::vector<Vec2> points;
};
std::vector<OutlineCase> outline_cases() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<OutlineCase> cases;
  for (int n = 0; n < 200; ++n) {
    OutlineCase c;
    if (n == 0) {
      c.polygon = kSquare;
    } else if (n % 2) {  // a rectangle 3.2 x 2.5 cm at an angle, as the walls' blocks
      const double a = 3.14159 * u(rng), co = std::cos(a), sn = std::sin(a);
      for (const Vec2& v : std::vector<Vec2>{{-0.016, -0.0125}, {0.016, -0.0125}, {0.016, 0.0125}, {-0.016, 0.0125}})
        c.polygon.emplace_back(co * v.x() - sn * v.y(), sn * v.x() + co * v.y());
    } else {
      std::vector<double> angles(3 + rng() % 6);
      for (double& a : angles) a = 3.14159 * u(rng);
      std::sort(angles.begin(), angles.end());
      const double rx = 1.0 + 0.5 * u(rng), ry = 1.0 + 0.5 * u(rng);
      for (const double a : angles) c.polygon.emplace_back(rx * std::cos(a), ry * std::sin(a));
      if (!convex_ccw(c.polygon)) continue;
    }
    const double scale = std::max(c.polygon[0].norm(), c.polygon[1].norm());
    for (std::size_t k = 0; k < c.polygon.size(); ++k) {
      const Vec2& a = c.polygon[k];
      const Vec2& b = c.polygon[(k + 1) % c.polygon.size()];
      c.points.push_back(a);
      c.points.push_back(0.5 * (a + b));
      c.points.push_back(0.5 * a);   // on a diagonal of a square: two edges equally near
      c.points.push_back(1.5 * a);   // beyond a vertex
    }
    for (int i = 0; i < 200; ++i) c.points.emplace_back(2.0 * scale * u(rng), 2.0 * scale * u(rng));
    cases.push_back(c);
  }
  return cases;
}

}  // namespace

TEST(Outline, NearestPointIsBitIdenticalToTheQueryOverEveryEdge) {
  std::size_t n = 0;
  for (const OutlineCase& c : outline_cases())
    for (const Vec2& q : c.points) {
      const OutlinePoint a = nearest_on_outline(c.polygon, q), b = nearest_every_edge(c.polygon, q);
      ASSERT_EQ(a.distance, b.distance);
      ASSERT_EQ(a.point, b.point);
      ASSERT_EQ(a.normal, b.normal);
      ++n;
    }
  EXPECT_GT(n, 20000u);
}

// The skip of a surface contact: a point out_of_reach is at least the reach from the outline as
// nearest_on_outline computes it, so skipping never drops a contact, also for points a hair inside
// or outside the reach of an edge or a vertex; points beyond the box by more than the margin are
// skipped, points at the reach exactly are not.
TEST(Outline, OutOfReachOfTheBoxIsOutOfReachOfTheOutline) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t skipped = 0, kept = 0;
  for (const OutlineCase& c : outline_cases()) {
    const OutlineBox box = outline_box(c.polygon);
    for (const double reach : {1e-3 * box.size, 0.1 * box.size, u(rng) * box.size}) {
      std::vector<Vec2> points = c.points;
      for (std::size_t k = 0; k < c.polygon.size(); ++k) {
        const Vec2& a = c.polygon[k];
        const Vec2 e = c.polygon[(k + 1) % c.polygon.size()] - a, n = Vec2(e.y(), -e.x()).normalized();
        for (const double f : {1 - 1e-12, 1 + 1e-12}) {
          points.push_back(a + 0.5 * e + f * reach * n);
          points.push_back(a + f * reach * n);
        }
      }
      for (const Vec2& q : points) {
        if (out_of_reach(box, q, reach)) {
          ++skipped;
          ASSERT_GE(nearest_on_outline(c.polygon, q).distance, reach);
        } else {
          ++kept;
        }
      }
    }
    const double reach = 0.05 * box.size;
    EXPECT_FALSE(out_of_reach(box, {box.hi.x() + reach, box.lo.y()}, reach));
    EXPECT_TRUE(out_of_reach(box, {box.hi.x() + reach * (1 + 1e-6), box.lo.y()}, reach));
    EXPECT_FALSE(out_of_reach(box, 0.5 * (box.lo + box.hi), reach));
  }
  EXPECT_GT(skipped, 1000u);
  EXPECT_GT(kept, 1000u);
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
