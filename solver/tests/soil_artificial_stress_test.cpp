// Artificial stress (soil/artificial_stress.hpp): the per-particle tensor R from the principal
// stresses, the pair term of eq. 2's C_ab, and the [artificial_stress] input checks.
#include "soil/artificial_stress.hpp"

#include "core/error.hpp"
#include "state/state.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace sph {
namespace {

// sigma = s1 n n^T + s2 t t^T with n = (cos th, sin th), t = (-sin th, cos th).
Stress principal(double s1, double s2, double th) {
  const double c = std::cos(th), s = std::sin(th);
  return {s1 * c * c + s2 * s * s, s1 * s * s + s2 * c * c, (s1 - s2) * s * c, 0.0};
}

// The closed form forms differences of stress-sized numbers: round-off ~ a few eps of |R|.
constexpr double kRel = 1e-13;

TEST(ArtificialStress, UniaxialTensionValueAndRotation) {
  const double rho = 2000, eps = 0.3, s1 = 5e4, th = 30.0 * std::numbers::pi / 180.0;
  const Stress r = artificial_stress(principal(s1, 0.0, th), rho, eps);
  const Stress want = principal(-eps * s1 / (rho * rho), 0.0, th);  // R_1 along n, nothing along t
  const double tol = kRel * eps * s1 / (rho * rho);
  EXPECT_NEAR(r.xx, want.xx, tol);
  EXPECT_NEAR(r.yy, want.yy, tol);
  EXPECT_NEAR(r.xy, want.xy, tol);
  EXPECT_EQ(r.zz, 0.0);
  // Hand values at 30 deg: cos^2 = 3/4, sin^2 = 1/4, sin cos = sqrt(3)/4.
  const double r1 = -eps * s1 / (rho * rho);
  EXPECT_NEAR(r.xx, 0.75 * r1, tol);
  EXPECT_NEAR(r.yy, 0.25 * r1, tol);
  EXPECT_NEAR(r.xy, std::sqrt(3.0) / 4.0 * r1, tol);
}

TEST(ArtificialStress, OnlyTheTensileDirectionCounts) {
  const double rho = 2300, eps = 0.5, th = -0.7;
  const Stress r = artificial_stress(principal(2e3, -8e3, th), rho, eps);
  const Stress want = principal(-eps * 2e3 / (rho * rho), 0.0, th);
  const double tol = kRel * 8e3 / (rho * rho);
  EXPECT_NEAR(r.xx, want.xx, tol);
  EXPECT_NEAR(r.yy, want.yy, tol);
  EXPECT_NEAR(r.xy, want.xy, tol);
}

TEST(ArtificialStress, BiaxialTensionIsMinusEpsilonSigma) {
  const double rho = 1800, eps = 0.3;
  const Stress s = principal(3e3, 1e3, 0.4);
  const Stress r = artificial_stress(s, rho, eps);
  const double tol = kRel * 3e3 / (rho * rho);
  EXPECT_NEAR(r.xx, -eps * s.xx / (rho * rho), tol);
  EXPECT_NEAR(r.yy, -eps * s.yy / (rho * rho), tol);
  EXPECT_NEAR(r.xy, -eps * s.xy / (rho * rho), tol);
}

TEST(ArtificialStress, ZeroInCompression) {
  for (double th : {0.0, 0.3, 1.2}) {
    const Stress r = artificial_stress(principal(-1e3, -5e3, th), 2000, 0.3);
    EXPECT_EQ(r.xx, 0.0);
    EXPECT_EQ(r.yy, 0.0);
    EXPECT_EQ(r.xy, 0.0);
  }
  const Stress r = artificial_stress(Stress{}, 2000, 0.3);  // stress-free
  EXPECT_EQ(r.xx, 0.0);
}

std::string scene_text(const std::string& as_section) {
  return R"(
effects = ["soil.elastic", "stabilisation.artificial_stress"]
[domain]
min = [-1.0, -1.0]
max = [1.0, 1.0]
[time]
end = 0.1
[[materials]]
name = "m"
density = 2000.0
young_modulus = 1.0e6
poisson_ratio = 0.3
[[soil]]
material = "m"
spacing = 0.01
rectangle = { min = [0.0, 0.0], max = [0.02, 0.01] }
)" + as_section;
}

// Two particles one spacing apart along x, both in uniaxial x tension: f_ab = W(dx)/W(dx) = 1, so
// a_a = m (R_a + R_b) . grad_a W_ab with R = -eps sigma / rho^2 on xx only; by hand
// a_a,x = 2 m R_xx dW/dr(dx) (x_ab = +dx) and a_b = -a_a.
TEST(ArtificialStress, PairTermOfTwoParticles) {
  const Scene scene = parse_scene(scene_text("[artificial_stress]\nepsilon = 0.3\nn = 2.55\n"), "as.toml");
  ArtificialStress as(scene);
  State st;
  st.soil.resize(2);
  const double dx = 0.01, rho = 2000, m = rho * dx * dx, sxx = 4e3;
  st.soil.x[0] = Vec2(dx, 0);
  st.soil.x[1] = Vec2(0, 0);
  for (int a = 0; a < 2; ++a) {
    st.soil.m[a] = m;
    st.soil.rho[a] = rho;
    st.soil.s[a] = {sxx, 0, 0, 0};
  }
  st.kernel.emplace(1.3 * dx);
  st.build_neighbours(st.kernel->support());
  as.initialise(st);
  as.forces(st);
  const double rxx = -0.3 * sxx / (rho * rho);
  const double want = m * 2 * rxx * st.kernel->dW_over_r(dx) * dx;
  EXPECT_GT(want, 0.0);  // repulsive: particle 0 (at +dx) is pushed further to +x
  EXPECT_NEAR(st.soil.a[0].x(), want, 1e-13 * std::abs(want));
  EXPECT_NEAR(st.soil.a[1].x(), -want, 1e-13 * std::abs(want));
  EXPECT_NEAR(st.soil.a[0].y(), 0.0, 1e-13 * std::abs(want));
}

void expect_rejected(const std::string& section, const std::string& key, const std::string& value) {
  try {
    ArtificialStress as(parse_scene(scene_text(section), "as.toml"));
    ADD_FAILURE() << "accepted: " << section;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
    EXPECT_NE(msg.find(value), std::string::npos) << msg;
    EXPECT_NE(msg.find("must be"), std::string::npos) << msg;  // states the allowed range
  }
}

TEST(ArtificialStress, RejectsOutOfRangeInput) {
  expect_rejected("[artificial_stress]\nepsilon = 1.5\nn = 2.55\n", "epsilon", "1.5");
  expect_rejected("[artificial_stress]\nepsilon = -0.1\nn = 2.55\n", "epsilon", "-0.1");
  expect_rejected("[artificial_stress]\nepsilon = 0.3\nn = 0.5\n", "'artificial_stress.n'", "0.5");
}

TEST(ArtificialStress, MissingSectionIsNamed) {
  try {
    ArtificialStress as(parse_scene(scene_text(""), "as.toml"));
    ADD_FAILURE() << "accepted a scene without [artificial_stress]";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[artificial_stress]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sph
