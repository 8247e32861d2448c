// The clamped-free beam's first frequency (analysis/timoshenko_beam.hpp): the shooting solution of
// Timoshenko's equations against the closed-form frequency equation of Huang (1961), and its
// limits (no shear deformation, no rotary inertia) against Euler-Bernoulli and Rayleigh.
#include "analysis/timoshenko_beam.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace sph::analysis;

namespace {

// Huang's (1961) frequency equation of the clamped-free Timoshenko beam, with b^2 = rho A L^4
// omega^2 / (E I), r^2 = I / (A L^2), s^2 = E I / (kappa A G L^2):
//   2 + [b^2 (r^2 - s^2)^2 + 2] cosh(b alpha) cos(b beta)
//     - b (r^2 + s^2) / sqrt(1 - b^2 r^2 s^2) sinh(b alpha) sin(b beta) = 0,
//   alpha, beta = sqrt(-+(r^2 + s^2) + sqrt((r^2 - s^2)^2 + 4 / b^2)) / sqrt 2.
// Written out here independently of the shooting method it checks.
double huang_residual(const Beam& beam, double omega) {
  const double I = std::pow(beam.thickness, 3) / 12, A = beam.thickness, L = beam.length;
  const double b = std::sqrt(beam.density * A * std::pow(L, 4) * omega * omega / (beam.bending_modulus * I));
  const double r2 = I / (A * L * L), s2 = beam.bending_modulus * I / (beam.shear_coefficient * A * beam.shear_modulus * L * L);
  const double root = std::sqrt((r2 - s2) * (r2 - s2) + 4 / (b * b));
  const double alpha = std::sqrt(-(r2 + s2) + root) / std::sqrt(2.0), beta = std::sqrt(r2 + s2 + root) / std::sqrt(2.0);
  return 2 + (b * b * (r2 - s2) * (r2 - s2) + 2) * std::cosh(b * alpha) * std::cos(b * beta) -
         b * (r2 + s2) / std::sqrt(1 - b * b * r2 * s2) * std::sinh(b * alpha) * std::sin(b * beta);
}

// The oscillating plate (plane strain, verification/oscillating_plate) and a stubby steel beam.
Beam plate() {
  const double E = 2e6, nu = 0.3975;
  return {0.2, 0.02, 1000, E / (1 - nu * nu), E / (2 * (1 + nu)), 5.0 / 6.0};
}
Beam stubby() { return {1.0, 0.2, 7850, 210e9, 80.8e9, 5.0 / 6.0}; }

// The root is found to 1e-13 relative (Brent) on an ODE integrated to 1e-13: the residual's slope in
// omega is O(1) per unit relative change (it moves by 0.08 for 1 %), so 1e-9 is far above round-off
// and far below any physical difference.
constexpr double kResidualTol = 1e-9;

TEST(TimoshenkoBeam, SatisfiesHuangsFrequencyEquation) {
  for (Beam b : {plate(), stubby()}) {
    const double omega = timoshenko_omega(b);
    EXPECT_NEAR(huang_residual(b, omega), 0.0, kResidualTol);
    EXPECT_GT(std::abs(huang_residual(b, 0.99 * omega)), 1e3 * kResidualTol);  // the check has teeth
    b.shear_coefficient = cowper_rectangle(0.3);
    EXPECT_NEAR(huang_residual(b, timoshenko_omega(b)), 0.0, kResidualTol);
  }
}

TEST(TimoshenkoBeam, LimitsAreEulerBernoulliAndRayleigh) {
  Beam b = plate();
  b.shear_modulus = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(timoshenko_omega(b, false) / euler_bernoulli_omega(b), 1.0, 1e-12);
  // Rayleigh's beam (rotary inertia only) lies between Euler-Bernoulli and Timoshenko.
  const double rayleigh = timoshenko_omega(b, true), full = timoshenko_omega(plate());
  EXPECT_LT(rayleigh, euler_bernoulli_omega(b));
  EXPECT_GT(rayleigh, full);
}

TEST(TimoshenkoBeam, ShearMattersMoreForStubbyBeams) {
  // Slender plate (L/H = 10): ~1 % lower than Euler-Bernoulli; stubby beam (L/H = 5): ~3 %.
  const double slender = timoshenko_omega(plate()) / euler_bernoulli_omega(plate());
  const double stubby_ratio = timoshenko_omega(stubby()) / euler_bernoulli_omega(stubby());
  EXPECT_LT(slender, 1.0);
  EXPECT_LT(stubby_ratio, slender);
  // The constant is the clamped-free root, and the closed form uses it.
  EXPECT_NEAR(std::cos(kClampedFreeRoot) * std::cosh(kClampedFreeRoot), -1.0, 1e-13);
  EXPECT_NEAR(euler_bernoulli_omega(plate()), kClampedFreeRoot * kClampedFreeRoot *
                                                  std::sqrt(plate().bending_modulus * 0.02 * 0.02 / (12 * 1000)) / 0.04,
              1e-12);
}

TEST(TimoshenkoBeam, CowperCoefficient) {
  EXPECT_NEAR(cowper_rectangle(0.0), 10.0 / 12.0, 1e-15);
  EXPECT_NEAR(cowper_rectangle(0.3), 13.0 / 15.3, 1e-15);
}

TEST(TimoshenkoBeam, RejectsImpossibleBeams) {
  Beam b = plate();
  b.length = 0;
  EXPECT_THROW(timoshenko_omega(b), sph::InputError);
  b = plate();
  b.density = -1;
  EXPECT_THROW(euler_bernoulli_omega(b), sph::InputError);
  b = plate();
  b.shear_modulus = std::nan("");
  EXPECT_THROW(timoshenko_omega(b), sph::InputError);
}

}  // namespace
