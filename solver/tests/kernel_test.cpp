#include "kernel/cubic_spline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using sph::CubicSpline;

// Sum_b W_ab dx^2 over a lattice = 1 up to the lattice quadrature error of the cubic spline, which
// is not monotone in h/dx: -2.4e-4 at 1.2, -5e-5 at 1.3, 3.4e-3 at 1.5 (Quinlan et al. 2006 trace the
// limiting SPH error to it). 5e-3 bounds it over 1.2-1.5; a mis-normalised kernel is off by >10 %.
TEST(Kernel, NormalisedOnLattice) {
  for (double ratio : {1.2, 1.3, 1.5}) {
    const double dx = 0.01;
    const CubicSpline W(ratio * dx);
    double sum = 0;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) sum += W.W(dx * std::hypot(i, j)) * dx * dx;
    EXPECT_NEAR(sum, 1.0, 5e-3) << "h/dx = " << ratio;
  }
}

// Continuous normalisation: integral of W over the plane is 1 (radial quadrature, exact to 1e-9).
TEST(Kernel, IntegratesToOne) {
  const CubicSpline W(0.7);
  const int n = 200000;
  const double rmax = W.support(), dr = rmax / n;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * dr;
    sum += 2 * M_PI * r * W.W(r) * dr;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

TEST(Kernel, GradientIsAntisymmetricAndMatchesDerivative) {
  const CubicSpline W(0.013);
  const Eigen::Vector2d xab(0.007, -0.004);
  const Eigen::Vector2d g_ab = W.gradW(xab), g_ba = W.gradW(-xab);
  EXPECT_NEAR((g_ab + g_ba).norm(), 0.0, 1e-12 * g_ab.norm());
  // Central difference of W along x: O(e^2) truncation, e = 1e-7 h gives ~1e-6 relative.
  const double e = 1e-9;
  const double fd = (W.W(Eigen::Vector2d(xab.x() + e, xab.y()).norm()) - W.W(Eigen::Vector2d(xab.x() - e, xab.y()).norm())) / (2 * e);
  EXPECT_NEAR(g_ab.x(), fd, 1e-6 * std::abs(fd));
  EXPECT_EQ(W.W(W.support() * 1.0001), 0.0);
}

// dW/dr / r picks its piece by q < 1 without a branch: to the bit the piecewise formula on both
// sides of q = 1 (ulps apart), at q = 1 itself (where the pieces meet), at 0 and up to and beyond the
// support.
TEST(Kernel, GradientFactorIsThePiecewiseFormulaToTheBit) {
  const double h = 0.013;
  const CubicSpline W(h);
  const double inv_h = 1.0 / h, sigma = 10.0 / (7.0 * M_PI * h * h);
  auto piecewise = [&](double r) {
    const double q = r * inv_h;
    const double f = q < 1.0 ? -3.0 + 2.25 * q : -0.75 * std::max(2.0 - q, 0.0) * std::max(2.0 - q, 0.0) / q;
    return sigma * inv_h * inv_h * f;
  };
  std::vector<double> rs{0.0, 0.25 * h, 0.999 * h, 1.5 * h, 1.999 * h, 2.0 * h, 2.5 * h};
  bool one = false;  // some r gives q = 1 exactly
  for (const double q : {1.0, 2.0}) {
    double r = std::nextafter(std::nextafter(q * h, 0.0), 0.0);
    for (int k = 0; k < 5; ++k, r = std::nextafter(r, 1.0)) {
      rs.push_back(r);
      one = one || r * inv_h == 1.0;
    }
  }
  EXPECT_TRUE(one);
  for (const double r : rs) EXPECT_EQ(W.dW_over_r(r), piecewise(r)) << "r / h = " << r / h;
}

// Sum_b (m_b/rho_b) grad W_ab = 0 on a full lattice (symmetry), to round-off.
TEST(Kernel, GradientSumVanishesInLatticeInterior) {
  const double dx = 0.02;
  const CubicSpline W(1.3 * dx);
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) s += W.gradW(Eigen::Vector2d(-i * dx, -j * dx)) * dx * dx;
  EXPECT_NEAR(s.norm(), 0.0, 1e-12);
}
