// One test aimed at each physics term that otherwise only a case's pinned value or a run that fails
// to come to rest would notice: the artificial viscosity's pair force, the tangential dashpot while
// a contact sticks, the SPH strain rate of a simple shear, and the torque of an off-centre force.
#include "contact/contact_law.hpp"
#include "prescribed_flow.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "soil/artificial_viscosity.hpp"
#include "soil/sph_neighbour.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace sph;

namespace {

// Two soil particles 1 cm apart on x, no other effect than the soil and the viscosity.
std::string pair_scene(double alpha, double beta) {
  return R"(
effects = ["soil.elastic", "stabilisation.artificial_viscosity"]
[domain]
min = [-1.0, -1.0]
max = [1.0, 1.0]
[time]
end = 0.01
[output]
vtk = false
[[materials]]
name = "sand"
density = 2000.0
young_modulus = 1.0e7
poisson_ratio = 0.3
[[soil]]
material = "sand"
spacing = 0.01
rectangle = { min = [0.0, 0.0], max = [0.02, 0.01] }
[artificial_viscosity]
alpha = )" + std::to_string(alpha) + "\nbeta = " + std::to_string(beta) + "\n";
}

// Monaghan's viscosity with alpha = 0: Pi_ab = beta mu_ab^2 / rho_bar, mu_ab = h v_ab.x_ab /
// (r^2 + 0.01 h^2), on approaching pairs only; a_a = -m_b Pi_ab grad_a W_ab, which pushes the two
// apart. Written out here with the pair's dW/dr / r (the kernel has its own tests).
TEST(PhysicsTerms, ArtificialViscosityBetaTermIsRepulsiveBetaMu2OverRho) {
  Simulation sim(parse_scene(pair_scene(0.0, 1.0), "av.toml"));
  State& st = sim.state();
  ASSERT_EQ(st.soil.size(), 2u);
  auto* av = sim.find_effect<ArtificialViscosity>();
  ASSERT_NE(av, nullptr);
  const double v = 0.3;  // m/s each, towards the other
  st.soil.v[0] = Vec2(v, 0.0);
  st.soil.v[1] = Vec2(-v, 0.0);
  for (auto& a : st.soil.a) a.setZero();
  av->forces(st);
  const Vec2 xab = st.soil.x[0] - st.soil.x[1];
  double dwr = 0;
  for_each_sph_pair(st, current_pairs(st), 0, [&](const SphNeighbour&, const Vec2&, double w, std::uint32_t) { dwr = w; });
  ASSERT_LT(dwr, 0.0);
  const double h = st.kernel->h();
  const double mu = h * (st.soil.v[0] - st.soil.v[1]).dot(xab) / (xab.squaredNorm() + 0.01 * h * h);
  const double pi = 1.0 * mu * mu / (0.5 * (st.soil.rho[0] + st.soil.rho[1]));
  const Vec2 expected = -st.soil.m[1] * pi * dwr * xab;
  EXPECT_GT(st.soil.a[0].dot(xab), 0.0);  // particle 0 pushed away from 1
  EXPECT_NEAR(st.soil.a[0].x(), expected.x(), 1e-12 * expected.norm());
  EXPECT_NEAR(st.soil.a[0].y(), 0.0, 1e-15);
  EXPECT_NEAR(st.soil.a[1].x(), -st.soil.a[0].x(), 1e-12 * expected.norm());  // equal masses: opposite
  // Receding: no term at all.
  st.soil.v[0] = Vec2(-v, 0.0);
  st.soil.v[1] = Vec2(v, 0.0);
  for (auto& a : st.soil.a) a.setZero();
  av->forces(st);
  EXPECT_EQ(st.soil.a[0].norm(), 0.0);
}

// While a contact sticks (|F_s| < mu F_n), eq. 23: F_s = -k_s s - c_s v_s, with the spring
// stretched by s = v_s dt in the step (eq. 25) and c_s = 2 zeta_s sqrt(m_eff k_s).
TEST(PhysicsTerms, TangentialDashpotWhileSticking) {
  PairLaw law;
  law.reach = 0.01;
  law.h_eq = 0.005;
  law.E_eq = 1e7;
  law.G_eq = 4e6;
  law.K = law.E_eq / (3 * std::sqrt(law.h_eq));
  law.m_eff = 0.2;
  ContactParameters p;
  p.damping_ratio = 0.3;
  p.tangential_damping_ratio = 0.7;
  p.friction = true;
  p.mu = 10.0;  // far from the cap: sticking
  const Vec2 n(0.0, 1.0);
  const double delta = 1e-4, vs = 0.02, dt = 1e-5;
  Vec2 shear = Vec2::Zero();
  const ContactForce f = contact_force_along(law, n, delta, Vec2(vs, 0.0), p, shear, dt, law.m_eff);
  ASSERT_TRUE(f.active);
  EXPECT_FALSE(f.sliding);
  const double ks = 4 * law.G_eq * std::sqrt(delta / law.h_eq);
  const double cs = 2 * 0.7 * std::sqrt(law.m_eff * ks);
  const double expected = -ks * vs * dt - cs * vs;
  EXPECT_NEAR(shear.x(), vs * dt, 1e-18);
  EXPECT_NEAR(f.on_a.x(), expected, 1e-12 * std::abs(expected));
  EXPECT_LT(std::abs(f.on_a.x()), p.mu * f.normal);  // indeed below the cap
  EXPECT_GT(std::abs(cs * vs), std::abs(ks * vs * dt));  // the dashpot dominates in one step: it is tested
}

// Simple shear v_x = gamma_dot y: the plain SPH sum gives m1 L inside a regular lattice (m1 the
// lattice first moment), so d_xy = m1 gamma_dot / 2, spin = m1 gamma_dot / 2, d_xx = d_yy = 0.
TEST(PhysicsTerms, StrainRateOfASimpleShear) {
  test::PrescribedFlowPatch patch("soil.elastic", "", 20);
  const double gamma = 2.5;  // 1/s
  patch.prescribe((Eigen::Matrix2d() << 0.0, gamma, 0.0, 0.0).finished(), Stress{});
  patch.step(1e-9, false);
  const double m1 = patch.m1();
  const auto inside = patch.interior(1);
  ASSERT_FALSE(inside.empty());
  for (std::size_t a : inside) {
    const StrainRate& d = patch.state().soil.d[a];
    EXPECT_NEAR(d.xy, 0.5 * m1 * gamma, 1e-12 * gamma);
    EXPECT_NEAR(d.spin, 0.5 * m1 * gamma, 1e-12 * gamma);
    EXPECT_NEAR(d.xx, 0.0, 1e-12 * gamma);
    EXPECT_NEAR(d.yy, 0.0, 1e-12 * gamma);
  }
}

// Eqs 16-17: a force F at r from the centre of mass adds F to the body's force and r x F to its
// torque, whether applied at a point or on a boundary particle; a couple adds no force.
TEST(PhysicsTerms, TorqueOfAnOffCentreForce) {
  Simulation sim(parse_scene(R"(
effects = ["rigid_bodies"]
[domain]
min = [-5.0, -5.0]
max = [5.0, 5.0]
[time]
end = 0.1
dt = 1e-4
[output]
vtk = false
[[materials]]
name = "alu"
density = 2700.0
young_modulus = 6.9e10
poisson_ratio = 0.3
[[bodies]]
material = "alu"
boundary_spacing = 0.01
rectangle = {centre = [1.0, 2.0], width = 0.4, height = 0.1, angle = 20.0}
)", "torque.toml"));
  RigidBodies& rigid = sim.state().rigid;
  RigidBody& b = rigid.bodies.at(0);
  b.force.setZero();
  b.torque = 0;
  const Vec2 r(0.15, -0.04), F(3.0, -7.0);
  rigid.add_force_at(0, b.com + r, F);
  EXPECT_NEAR(b.force.x(), 3.0, 1e-15);
  EXPECT_NEAR(b.force.y(), -7.0, 1e-15);
  EXPECT_NEAR(b.torque, 0.15 * -7.0 - (-0.04) * 3.0, 1e-14);  // r x F = -1.05 + 0.12 = -0.93
  // The same force on boundary particle 5: torque about the com from the particle's position.
  b.force.setZero();
  b.torque = 0;
  const Vec2 ri = rigid.particles.x[5] - b.com;
  rigid.add_force(5, F);
  EXPECT_NEAR(b.torque, ri.x() * F.y() - ri.y() * F.x(), 1e-14);
  // A couple: -F at the mirrored point: no force, twice the torque.
  b.force.setZero();
  b.torque = 0;
  rigid.add_force_at(0, b.com + r, F);
  rigid.add_force_at(0, b.com - r, -F);
  EXPECT_NEAR(b.force.norm(), 0.0, 1e-15);
  EXPECT_NEAR(b.torque, 2.0 * (r.x() * F.y() - r.y() * F.x()), 1e-14);
}

}  // namespace
