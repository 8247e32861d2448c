// The soft contact law (eqs 19-27) for one pair, and the contact effects' input checks.
#include "contact/contact_law.hpp"
#include "contact/particle_contact.hpp"
#include "core/error.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include "input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace sph;

namespace {

const char* kMaterials =
    "[[materials]]\nname = \"a\"\ndensity = 1000.0\nyoung_modulus = 1.0e7\npoisson_ratio = 0.25\n"
    "[[materials]]\nname = \"b\"\ndensity = 3000.0\nyoung_modulus = 2.0e7\npoisson_ratio = 0.35\n";

std::string two_discs(const std::string& effects, const std::string& extra, double x2 = 0.0146) {
  return "effects = [" + effects + "]\n[domain]\nmin = [-1.0, -1.0]\nmax = [1.0, 1.0]\n[time]\nend = 0.01\n"
         "[output]\nvtk = false\n" + std::string(kMaterials) + extra +
         "[[bodies]]\nname = \"p\"\nmaterial = \"a\"\ndisc = {centre = [0.0, 0.0], diameter = 0.01}\n"
         "[[bodies]]\nname = \"q\"\nmaterial = \"b\"\ndisc = {centre = [" + std::to_string(x2) +
         ", 0.0], diameter = 0.02}\n";
}

// The law written out independently of contact_law.cpp (header comment there).
double expected_K(double E1, double nu1, double E2, double nu2, double h1, double h2) {
  const double Es = 1 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
  const double hs = h1 * h2 / (h1 + h2);
  return Es * std::sqrt(hs) / 3 / hs;  // eq. 20, 3D force per out-of-plane spacing h*
}

ContactSide side(double E, double nu, double h, double m, Vec2 x, Vec2 v) {
  Material mat;
  mat.young = E;
  mat.poisson = nu;
  ContactSide s = material_side(mat);
  s.spacing = h;
  s.mass = m;
  s.x = x;
  s.v = v;
  return s;
}

}  // namespace

// Two discs overlapping by 0.4 mm at rest (4 % of the smaller disc: within the static overlap a
// scene may start with): the force on each body is K delta^1.5 along the line of
// centres, equal and opposite, no torque (central force through both coms); round-off only.
TEST(ContactLaw, NormalForceIsKDelta15ThroughTheWholeEffect) {
  Simulation sim(parse_scene(
      two_discs("\"rigid_bodies\", \"contact.block_block\"", "[contact]\ndamping_ratio = 0.0\nmodel = \"particles\"\n"),
                             "pair.toml"));
  const auto& b = sim.state().rigid.bodies;
  const double K = expected_K(1e7, 0.25, 2e7, 0.35, 0.01, 0.02);
  const double delta = 0.015 - 0.0146, F = K * std::pow(delta, 1.5);
  EXPECT_NEAR(b[0].force_fast.x(), -F, 1e-9 * F);
  EXPECT_NEAR(b[0].force_fast.y(), 0.0, 1e-12 * F);
  EXPECT_NEAR(b[1].force_fast.x(), F, 1e-9 * F);
  EXPECT_NEAR(b[0].torque_fast, 0.0, 1e-12 * F);
  const auto* c = sim.find_effect<ParticleContact>();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->active_pairs(), 1u);
  EXPECT_NEAR(c->potential_energy(sim.state()), 0.4 * F * delta, 1e-9 * F * delta);
}

// Just outside the reach (h_a + h_i)/2 there is no force (eq. 19).
TEST(ContactLaw, NoForceBeyondReach) {
  Simulation sim(parse_scene(two_discs("\"rigid_bodies\", \"contact.block_block\"", "[contact]\ndamping_ratio = 0.0\n", 0.0151),
                             "pair.toml"));
  EXPECT_EQ(sim.state().rigid.bodies[0].force_fast.norm(), 0.0);
}

// Against the law directly, for a range of overlaps, with damping: F_n = K delta^1.5 - c_n v_n,
// c_n = 2 zeta sqrt(m* 1.5 K sqrt(delta)), clipped at zero on separation.
TEST(ContactLaw, NormalDampingAndNoTension) {
  const double zeta = 0.3, m1 = 0.2, m2 = 0.6, meff = m1 * m2 / (m1 + m2);
  const double K = expected_K(1e7, 0.25, 2e7, 0.35, 0.01, 0.02);
  ContactParameters p;
  p.damping_ratio = zeta;
  for (double delta : {1e-6, 1e-5, 1e-4, 1e-3}) {
    for (double vn : {-0.5, 0.0, 0.01}) {
      const ContactSide a = side(1e7, 0.25, 0.01, m1, {0.015 - delta, 0}, {vn, 0});
      const ContactSide b = side(2e7, 0.35, 0.02, m2, {0, 0}, {0, 0});
      Vec2 shear = Vec2::Zero();
      const ContactForce f = contact_force(pair_law(a, b), a, b, p, shear, 1e-5);
      const double cn = 2 * zeta * std::sqrt(meff * 1.5 * K * std::sqrt(delta));
      const double expect = std::max(0.0, K * std::pow(delta, 1.5) - cn * vn);
      EXPECT_NEAR(f.on_a.x(), expect, 1e-9 * K * std::pow(delta, 1.5) + 1e-15);
      EXPECT_NEAR(f.overlap, delta, 1e-15);
    }
  }
}

// Tangential spring below the cap: F_s = -k_s v_s dt (no damping), k_s = 4 G* sqrt(delta/h*);
// above it: |F_s| = mu F_n exactly, opposite the slip, and the spring reset to F_s / k_s.
TEST(ContactLaw, TangentialSpringAndCoulombCap) {
  const double delta = 1e-4, v = 0.2, mu = 0.5;
  const ContactSide a = side(1e7, 0.25, 0.01, 0.2, {0.015 - delta, 0}, {0, v});
  const ContactSide b = side(2e7, 0.35, 0.02, 0.6, {0, 0}, {0, 0});
  const PairLaw law = pair_law(a, b);
  const double G1 = 1e7 / 2.5, G2 = 2e7 / 2.7, Gs = 1 / ((2 - 0.25) / G1 + (2 - 0.35) / G2);
  const double ks = 4 * Gs * std::sqrt(delta / law.h_eq);
  EXPECT_NEAR(law.shear_stiffness(delta), ks, 1e-12 * ks);
  ContactParameters p;
  p.friction = true;
  p.mu = mu;
  const double Fn = law.K * std::pow(delta, 1.5);
  {
    const double dt = 1e-5;  // k_s v dt = 0.1 mu Fn: sticks
    Vec2 shear = Vec2::Zero();
    const ContactForce f = contact_force(law, a, b, p, shear, dt);
    ASSERT_LT(ks * v * dt, mu * Fn);
    EXPECT_FALSE(f.sliding);
    EXPECT_NEAR(f.on_a.y(), -ks * v * dt, 1e-12 * Fn);
    EXPECT_NEAR(shear.y(), v * dt, 1e-18);
  }
  {
    const double dt = 1e-3;  // k_s v dt = 10 mu Fn: far past the cap
    Vec2 shear = Vec2::Zero();
    const ContactForce f = contact_force(law, a, b, p, shear, dt);
    ASSERT_GT(ks * v * dt, mu * Fn);
    EXPECT_TRUE(f.sliding);
    EXPECT_NEAR(f.on_a.y(), -mu * Fn, 1e-12 * Fn);
    EXPECT_NEAR(f.on_a.x(), Fn, 1e-12 * Fn);
    EXPECT_NEAR(shear.y(), mu * Fn / ks, 1e-12 * mu * Fn / ks);
  }
}

// Static and kinetic friction (mu_s 0.5, mu_k 0.3, stick speed 1e-2 m/s): a pair slipping slower
// than the stick speed is held up to mu_s F_n (a trial force between mu_k and mu_s F_n sticks, one
// beyond mu_s F_n is capped there); one slipping faster is capped at mu_k F_n.
TEST(ContactLaw, StaticAndKineticFriction) {
  const double delta = 1e-4, mu_s = 0.5, mu_k = 0.3;
  ContactParameters p;
  p.friction = true;
  p.mu = mu_s;
  p.mu_kinetic = mu_k;
  p.stick_speed = 1e-2;
  for (const double v : {0.5 * p.stick_speed, 2 * p.stick_speed}) {
    const ContactSide a = side(1e7, 0.25, 0.01, 0.2, {0.015 - delta, 0}, {0, v});
    const ContactSide b = side(2e7, 0.35, 0.02, 0.6, {0, 0}, {0, 0});
    const PairLaw law = pair_law(a, b);
    const double ks = law.shear_stiffness(delta), Fn = law.K * std::pow(delta, 1.5);
    const bool slow = v < p.stick_speed;
    for (const double trial : {0.4, 0.6}) {  // k_s v dt in units of F_n: between mu_k and mu_s, beyond mu_s
      Vec2 shear = Vec2::Zero();
      const ContactForce f = contact_force(law, a, b, p, shear, trial * Fn / (ks * v));
      const double expected = slow ? std::min(trial, mu_s) : mu_k;
      EXPECT_NEAR(f.on_a.y(), -expected * Fn, 1e-12 * Fn) << "v " << v << ", trial " << trial;
      EXPECT_EQ(f.sliding, !(slow && trial < mu_s)) << "v " << v << ", trial " << trial;
    }
  }
}

// The stored displacement is turned into the new tangent plane with its length kept (eq. 25).
TEST(ContactLaw, ShearHistoryRotatesWithTheNormal) {
  const double delta = 1e-4;
  const Vec2 n(std::cos(0.3), std::sin(0.3));
  const ContactSide a = side(1e7, 0.25, 0.01, 0.2, (0.015 - delta) * n, {0, 0});
  const ContactSide b = side(2e7, 0.35, 0.02, 0.6, {0, 0}, {0, 0});
  ContactParameters p;
  p.friction = true;
  p.mu = 10;  // no sliding
  Vec2 shear(0, 2e-7);  // tangent to the old normal (1, 0)
  contact_force(pair_law(a, b), a, b, p, shear, 1e-6);
  EXPECT_NEAR(shear.norm(), 2e-7, 1e-20);
  EXPECT_NEAR(shear.dot(n), 0.0, 1e-20);
}

TEST(ContactLaw, BadInput) {
  const auto fails = expect_input_error;
  const std::string contact = "[contact]\ndamping_ratio = 0.1\n";
  const std::string fx = "\"rigid_bodies\", \"contact.block_block\", \"friction\"";
  fails(two_discs(fx, contact + "[friction]\npairs = [{a = \"a\", b = \"b\", mu = -0.1}]\n"), "must be >= 0");
  fails(two_discs(fx, contact + "[friction]\npairs = [{a = \"a\", b = \"a\", mu = 0.3}]\n"),
        "no coefficient for materials \"a\" and \"b\"");
  fails(two_discs(fx, contact + "[friction]\npairs = [{a = \"a\", b = \"b\", mu = 0.3}, {a = \"b\", b = \"a\", mu = 0.2}]\n"),
        "already given");
  // A kinetic coefficient above the static one, and a stick speed that is not positive.
  fails(two_discs(fx, contact + "[friction]\npairs = [{a = \"a\", b = \"b\", mu = 0.3, mu_kinetic = 0.4}]\n"),
        "mu_kinetic");
  fails(two_discs(fx, contact + "[friction]\nstick_speed = 0.0\npairs = [{a = \"a\", b = \"b\", mu = 0.3}]\n"),
        "stick_speed");
  fails(two_discs("\"rigid_bodies\", \"contact.block_wall\"", contact), "at least one block and one fixed body");
  fails(two_discs("\"rigid_bodies\", \"contact.soil_block\"", contact), "needs [[soil]]");
  fails(two_discs("\"contact.block_block\", \"rigid_bodies\"", contact), "list rigid_bodies first");
  fails(two_discs("\"rigid_bodies\", \"contact.block_block\"", ""), "missing section [contact]");
  fails(two_discs("\"rigid_bodies\", \"friction\"", "[friction]\npairs = [{a = \"a\", b = \"b\", mu = 0.3}]\n"),
        "needs a contact effect");
  // One body only: block_block needs two.
  const std::string one = "effects = [\"rigid_bodies\", \"contact.block_block\"]\n[domain]\nmin = [-1.0, -1.0]\n"
                          "max = [1.0, 1.0]\n[time]\nend = 0.01\n" + std::string(kMaterials) + contact +
                          "[[bodies]]\nmaterial = \"a\"\ndisc = {centre = [0.0, 0.0], diameter = 0.01}\n";
  fails(one, "needs at least two bodies");
}
