#include "analysis/timoshenko_beam.hpp"

#include "core/error.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

namespace sph::analysis {
namespace {

void check(const Beam& b) {
  const auto positive = [](double v, const char* what, bool infinite_ok) {
    if (!(v > 0) || (!infinite_ok && std::isinf(v)) || std::isnan(v))
      throw InputError(std::string("beam: ") + what + " must be positive" + (infinite_ok ? "" : " and finite") + ", got " +
                       std::to_string(v));
  };
  positive(b.length, "length", false);
  positive(b.thickness, "thickness", false);
  positive(b.density, "density", false);
  positive(b.bending_modulus, "bending modulus", false);
  positive(b.shear_modulus, "shear modulus (infinity: no shear deformation)", true);
  positive(b.shear_coefficient, "shear coefficient", false);
}

struct Model {
  double EI, kGA, rhoA, rhoI, omega2 = 0;
  bool rigid_shear() const { return std::isinf(kGA); }
};

// With shear deformation y = (w, w', psi, psi') and TB-1 solved for w'' and psi''. Without it
// (kGA infinite) psi = w', y = (w, w', w'', w''') and TB-1 reduces to Rayleigh's beam,
// E I w'''' = rho A omega^2 w - rho I omega^2 w''.
int rhs(double, const double y[], double dy[], void* p) {
  const Model& q = *static_cast<const Model*>(p);
  dy[0] = y[1];
  if (q.rigid_shear()) {
    dy[1] = y[2];
    dy[2] = y[3];
    dy[3] = q.omega2 * (q.rhoA * y[0] - q.rhoI * y[2]) / q.EI;
  } else {
    dy[1] = y[3] - q.rhoA * q.omega2 * y[0] / q.kGA;
    dy[2] = y[3];
    dy[3] = -(q.kGA * (y[1] - y[2]) + q.rhoI * q.omega2 * y[2]) / q.EI;
  }
  return GSL_SUCCESS;
}

struct Shooting {
  Model model;
  double length;
  bool failed = false;  // an integration failed (reported after GSL returns: no throw through its C code)
};

// The free-end conditions at x = L of the two solutions that start clamped: (moment, shear) of the
// start with unit w' (shear: unit w'') and of the start with unit psi' (unit w'''). Their
// determinant vanishes at a natural frequency.
double free_end_determinant(double omega, void* p) {
  Shooting& s = *static_cast<Shooting*>(p);
  s.model.omega2 = omega * omega;
  gsl_odeiv2_system sys{rhs, nullptr, 4, &s.model};
  std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> d(
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4 * s.length, 1e-13, 1e-13), &gsl_odeiv2_driver_free);
  std::array<std::array<double, 2>, 2> end{};
  for (int start = 0; start < 2; ++start) {
    std::array<double, 4> y{};
    y[start == 0 ? (s.model.rigid_shear() ? 2 : 1) : 3] = 1.0;
    double x = 0;
    gsl_odeiv2_driver_reset(d.get());
    if (gsl_odeiv2_driver_apply(d.get(), &x, s.length, y.data()) != GSL_SUCCESS) {
      s.failed = true;
      return std::nan("");
    }
    if (s.model.rigid_shear()) {
      end[start] = {y[2], s.model.EI * y[3] + s.model.rhoI * s.model.omega2 * y[1]};  // moment, shear force
    } else {
      end[start] = {y[3], y[1] - y[2]};  // psi' (moment), w' - psi (shear)
    }
  }
  return end[0][0] * end[1][1] - end[1][0] * end[0][1];
}

}  // namespace

double cowper_rectangle(double nu) { return 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu); }

double euler_bernoulli_omega(const Beam& b) {
  check(b);
  const double I = std::pow(b.thickness, 3) / 12.0, A = b.thickness;
  return kClampedFreeRoot * kClampedFreeRoot * std::sqrt(b.bending_modulus * I / (b.density * A)) / (b.length * b.length);
}

double timoshenko_omega(const Beam& b, bool rotary_inertia) {
  const double omega_eb = euler_bernoulli_omega(b);
  const double I = std::pow(b.thickness, 3) / 12.0, A = b.thickness;
  Shooting s{{b.bending_modulus * I, b.shear_coefficient * b.shear_modulus * A, b.density * A,
              rotary_inertia ? b.density * I : 0.0},
             b.length};
  // Shear and rotary inertia only lower the frequency: scan up from 0.05 omega_EB to the first sign
  // change (the second mode lies near 5.9 omega_EB; the scan may pass omega_EB by a step, where
  // the limit case has its root), then refine with Brent to 1e-13 relative. GSL's error handler
  // is off: a failure comes back as a status and is thrown here.
  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  struct Restore {
    gsl_error_handler_t* h;
    ~Restore() { gsl_set_error_handler(h); }
  } restore{old_handler};
  const auto fail = [&](const std::string& why) { throw InputError("timoshenko_omega: " + why); };
  gsl_function f{free_end_determinant, &s};
  double lo = 0.05 * omega_eb, f_lo = free_end_determinant(lo, &s), hi = lo;
  for (;;) {
    if (s.failed) fail("the ODE integration failed at omega = " + std::to_string(lo));
    if (f_lo == 0.0) return lo;
    hi = lo + 0.01 * omega_eb;
    if (hi > 1.05 * omega_eb) fail("no root below the Euler-Bernoulli frequency");
    const double f_hi = free_end_determinant(hi, &s);
    if (s.failed) fail("the ODE integration failed at omega = " + std::to_string(hi));
    if ((f_lo > 0) != (f_hi > 0)) break;
    lo = hi;
    f_lo = f_hi;
  }
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent),
                                                                              &gsl_root_fsolver_free);
  gsl_root_fsolver_set(solver.get(), &f, lo, hi);
  for (int i = 0; i < 200; ++i) {
    const int status = gsl_root_fsolver_iterate(solver.get());
    if (status != GSL_SUCCESS || s.failed) fail(std::string("Brent's iteration failed: ") + gsl_strerror(status));
    lo = gsl_root_fsolver_x_lower(solver.get());
    hi = gsl_root_fsolver_x_upper(solver.get());
    if (gsl_root_test_interval(lo, hi, 0.0, 1e-13) == GSL_SUCCESS) return gsl_root_fsolver_root(solver.get());
  }
  throw InputError("timoshenko_omega: Brent's iteration did not converge to 1e-13 in 200 steps");
}

}  // namespace sph::analysis
