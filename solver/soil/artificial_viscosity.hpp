#pragma once
// Monaghan artificial viscosity, part of the stabilisation term C_ab of eq. 2:
//   C_ab = -Pi_ab I,  Pi_ab = (-alpha c mu_ab + beta mu_ab^2) / rho_ab  when v_ab . x_ab < 0, else 0,
//   mu_ab = h v_ab . x_ab / (r_ab^2 + 0.01 h^2),  rho_ab = (rho_a + rho_b) / 2,
// with c the elastic wave speed of the soil. Scene section [artificial_viscosity]: alpha, beta.
#include "state/effect.hpp"
#include "scene/scene.hpp"

namespace sph {

class ArtificialViscosity : public Effect {
 public:
  explicit ArtificialViscosity(const Scene& scene);
  std::string name() const override { return "stabilisation.artificial_viscosity"; }
  void forces(State& s) override;

 private:
  double alpha_ = 0, beta_ = 0, c_ = 0;
};

}  // namespace sph
