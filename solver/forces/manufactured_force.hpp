#pragma once
// Manufactured solution of case V1 (verification/mms/README.md) and the body force that makes it exact for linear
// elasticity; derivation in verification/mms/README.md. Plane strain, small strain:
//   u(x, t) = A (sin kx sin ky, cos kx cos ky) sin(w t),   k = 2 pi / wavelength.
// div u = 0, so sigma = 2 G eps (no volumetric part, sigma_zz = 0) and div sigma = G lap u = -2 k^2 G u;
// eps_xy = 0, eps_xx = -eps_yy = A k cos kx sin ky sin wt. From rho u_tt = div sigma + rho b:
//   b = u_tt - div sigma / rho = (w_s^2 - w^2) u,   w_s^2 = 2 k^2 G / rho
// (w_s: the frequency of the free shear wave of this shape). Effect `forces.manufactured`, section
// [manufactured]: amplitude (m), wavelength (m), angular_frequency (rad/s); it sets the initial
// state u, v, sigma of the solution at t = 0 and adds b at every step.
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <cmath>
#include <numbers>

namespace sph {

struct ShearWaveSolution {
  double A = 0, k = 0, w = 0;  // amplitude (m), wavenumber (1/m), angular frequency (rad/s)
  double G = 0, rho = 0;       // shear modulus (Pa), density (kg/m^3)

  static ShearWaveSolution make(double amplitude, double wavelength, double w, double G, double rho) {
    return {amplitude, 2.0 * std::numbers::pi / wavelength, w, G, rho};
  }
  double shear_frequency() const { return std::sqrt(2.0 * k * k * G / rho); }  // w_s
  // The spatial shape phi(x) = (sin kx sin ky, cos kx cos ky): u = A phi sin wt.
  Vec2 shape(const Vec2& x) const {
    return {std::sin(k * x.x()) * std::sin(k * x.y()), std::cos(k * x.x()) * std::cos(k * x.y())};
  }
  Vec2 u(const Vec2& x, double t) const { return A * std::sin(w * t) * shape(x); }
  Vec2 v(const Vec2& x, double t) const { return A * w * std::cos(w * t) * shape(x); }
  Stress stress(const Vec2& x, double t) const {
    const double sxx = 2.0 * G * A * k * std::cos(k * x.x()) * std::sin(k * x.y()) * std::sin(w * t);
    return {sxx, -sxx, 0.0, 0.0};
  }
  Vec2 body_force(const Vec2& x, double t) const {
    const double ws = shear_frequency();
    return (ws * ws - w * w) * u(x, t);
  }
  // Amplitude scales that normalise the errors: |v| <= A w, |sigma_xx| <= 2 G A k.
  double velocity_scale() const { return A * w; }
  double stress_scale() const { return 2.0 * G * A * k; }
};

class ManufacturedForce : public Effect {
 public:
  explicit ManufacturedForce(const Scene& scene);
  std::string name() const override { return "forces.manufactured"; }
  void initialise(State& s) override;  // the solution at t = 0: positions, velocities, stresses
  void forces(State& s) override;      // b at the material point x0 (|u| <= A: |x - x0| k ~ 1e-6)
  bool adds_energy() const override { return true; }  // b does work: the energy guard must not judge it
  const ShearWaveSolution& solution() const { return sol_; }

 private:
  ShearWaveSolution sol_;
};

}  // namespace sph
