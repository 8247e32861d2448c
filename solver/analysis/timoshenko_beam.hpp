#pragma once
// The first bending frequency of a clamped-free beam: Euler-Bernoulli (closed form) and Timoshenko
// (shear deformation and rotary inertia), the reference of the oscillating plate
// (verification/oscillating_plate). Per unit width; plane strain enters through the bending
// modulus the caller passes. Timoshenko's equations for a harmonic motion w(x), psi(x) e^{i omega t},
//     kappa G A (w'' - psi') + rho A omega^2 w = 0,
//     E I psi'' + kappa G A (w' - psi) + rho I omega^2 psi = 0,                       (TB-1)
// clamped at x = 0 (w = psi = 0), free at x = L (moment E I psi' = 0, shear w' - psi = 0), are
// integrated by GSL rk8pd for the two independent starts (w', psi') = (1, 0) and (0, 1); omega is
// the lowest root of the 2 x 2 determinant of the free-end conditions (GSL Brent), README here.
namespace sph::analysis {

// k L of the first clamped-free mode: the lowest root of cos(k L) cosh(k L) = -1.
inline constexpr double kClampedFreeRoot = 1.8751040687119611;

struct Beam {
  double length = 0;          // L, m
  double thickness = 0;       // H, m (rectangular section, A = H, I = H^3 / 12 per unit width)
  double density = 0;         // rho, kg/m^3
  double bending_modulus = 0; // E, or E / (1 - nu^2) in plane strain, Pa
  double shear_modulus = 0;   // G, Pa
  double shear_coefficient = 5.0 / 6.0;  // kappa
};

// omega_1 of Euler-Bernoulli: (k L)^2 sqrt(E I / (rho A L^4)), k L = 1.8751 (cos kL cosh kL = -1).
double euler_bernoulli_omega(const Beam& b);

// omega_1 of Timoshenko (TB-1). rotary_inertia = false drops rho I omega^2 psi (shear only); with an
// infinite shear modulus and no rotary inertia TB-1 is Euler-Bernoulli's equation.
double timoshenko_omega(const Beam& b, bool rotary_inertia = true);

// Cowper's (1966) shear coefficient of a rectangle: 10 (1 + nu) / (12 + 11 nu).
double cowper_rectangle(double nu);

}  // namespace sph::analysis
