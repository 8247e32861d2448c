#pragma once
// Hourglass control for updated-Lagrangian SPH solids (Zhang, Wu, Lourenco & Hu 2024, "A generalized
// non-hourglass updated Lagrangian formulation for SPH solid dynamics", arXiv:2409.11474): a penalty
// against the part of each pair's relative velocity the particles' velocity gradients do not explain,
//   e_ab = v_ab - (L_a + L_b) x_ab / 2          (v_ab = v_a - v_b, x_ab = x_a - x_b at the step's start),
// integrated in time, so that it acts as a stiffness, not a viscosity:
//   a_a^hg(t) = int_0^t  xi / rho_a  sum_b G_ab V_b (dW/dr / r)_ab e_ab  dt,   G_ab = (G_a + G_b) / 2.
// Why: the SPH gradient has zero-energy modes (alternate columns moving alike: their differences
// cancel in sum_b V_b (v_b - v_a) grad W_ab), so the stress never resists them; under compression
// the pair forces' geometric stiffness is negative for them and they grow. e_ab sees them. For a
// linear field e_ab = 0 (the corrected gradient reproduces it at every particle); for a smooth one
// it is the trapezoid rule's error along the pair plus the gradient's own error, third order in
// |x_ab| inside the body and second order at a free surface, where the corrected gradient is exact
// for linear fields only. So the penalty also stiffens resolved bending a little, an error that
// falls with the spacing (verification/oscillating_plate measures it).
// The stored vector turns with its particle's spin (the exact rotation, so a rigid spin carries it
// and changes nothing else). Each step's increment conserves linear momentum (pair terms
// xi G_ab V_a V_b antisymmetric); turning each particle's vector by its own spin does not, exactly,
// where the spin varies (second order in the step). Pairs are soil-soil only: near wall and
// periodic images the penalty acts on the soil pairs alone, weaker there. The energy it stores is
// not a function of the positions and is left out of the energy sums: the energy guard sees it as a
// loss.
// Scene section [hourglass]: coefficient xi in (0, 20] (4 is the default of the authors' code,
// SPHinXsys). It needs the kernel-gradient-corrected velocity gradient ([kernel] velocity_gradient =
// "corrected"; the plain sum misreads a linear field near a free surface, which the penalty would
// then fight) and the elastic soil (a penalty with the elastic G would stiffen plastic flow).
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace sph {

class HourglassControl : public Effect {
 public:
  explicit HourglassControl(const Scene& scene);
  std::string name() const override { return "stabilisation.hourglass"; }
  void initialise(State& s) override;
  void forces(State& s) override;
  double interaction_radius(const State& s) const override { return s.kernel->support(); }
  // The penalty's own stiffness: a_a = -sum_b K_ab (u_a - u_b) has omega^2 <= 2 max_a sum_b K_ab
  // (Gershgorin); the leapfrog needs omega dt < 2, this keeps half of that (omega dt <= 1).
  double stable_dt(const State& s) const override;
  void soil_removed(State& s, const std::vector<std::size_t>& new_index, std::size_t old_count) override;
  void save(std::ostream& o) const override;
  void restore(std::istream& i) override;

  double coefficient() const { return xi_; }
  const std::vector<Vec2>& acceleration() const { return acc_; }

 private:
  double xi_ = 0;
  std::vector<double> shear_;  // G by scene material index
  std::vector<Vec2> acc_;      // a^hg per soil particle
  std::size_t last_step_ = 0;  // the step acc_ was last integrated to
  double max_stiffness_ = 0;   // max_a xi / rho_a sum_b G_ab V_b |dW/dr / r| at the last force evaluation
};

}  // namespace sph
