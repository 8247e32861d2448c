#pragma once
// Cubic B-spline kernel of Monaghan & Lattanzio (1985/2005), 2D normalisation 10 / (7 pi h^2),
// compact support 2h. Smoothing length h = (h/dx) * dx with h/dx a scene key (default 1.3).
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace sph {

class CubicSpline {
 public:
  explicit CubicSpline(double h) : h_(h), inv_h_(1.0 / h), sigma_(10.0 / (7.0 * std::numbers::pi * h * h)) {}

  double h() const { return h_; }
  double support() const { return 2.0 * h_; }

  double W(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return sigma_ * 0.25 * t * t * t;
    }
    return 0.0;
  }
  // dW/dr / r, so that grad_a W_ab = x_ab * dW_over_r(r) with x_ab = x_a - x_b. Written in q = r/h
  // without dividing by r inside q < 1, so it is finite (-3 sigma / h^2) at r = 0. Both pieces are
  // computed and one kept by multiplying with 0 or 1 (exact): it is evaluated once per pair and
  // step, and a branch on q would be mispredicted for about every other pair.
  double dW_over_r(double r) const {
    const double q = r * inv_h_;
    const double u = 2.0 - q, t = 0.5 * (u + std::abs(u));  // max(2 - q, 0), exactly
    const double inner = -3.0 + 2.25 * q;
    const double outer = -0.75 * t * t / (q + 1e-300);      // finite at q = 0, q itself for q > 1e-284
    // 1 for q < 1, else 0 (q = 1 gives q - 1 = +0): (q < 1) as a double without a conversion GCC
    // turns into a branch, so a loop over pairs vectorises.
    const double in = 0.5 * (1.0 - std::copysign(1.0, q - 1.0));
    return sigma_ * inv_h_ * inv_h_ * (in * inner + (1.0 - in) * outer);
  }
  Eigen::Vector2d gradW(const Eigen::Vector2d& x_ab) const { return dW_over_r(x_ab.norm()) * x_ab; }

 private:
  double h_, inv_h_, sigma_;
};

}  // namespace sph
