#pragma once
// Hourglass control for updated-Lagrangian SPH solids (Zhang, Wu, Lourenco & Hu 2024, "A generalized
// non-hourglass updated Lagrangian formulation for SPH solid dynamics", arXiv:2409.11474): a penalty
// against the part of each pair's relative velocity the particles' velocity gradients do not explain,
//   e_ab = v_ab - (L_a + L_b) x_ab / 2          (v_ab = v_a - v_b, x_ab = x_a - x_b),
// integrated in time, so that it acts as a stiffness, not a viscosity:
//   a_a^hg(t) = int_0^t  xi G / rho_a  sum_b V_b (dW/dr / r)_ab e_ab  dt.
// Why: the SPH gradient has zero-energy modes (alternate columns moving alike: their differences
// cancel in sum_b V_b (v_b - v_a) grad W_ab), so the stress never resists them; under compression
// the pair forces' geometric stiffness is negative for them and they grow. e_ab sees them: for a
// field the gradient reproduces, e_ab is the trapezoid rule's error along the pair, zero for a linear
// field and third order in |x_ab| for a smooth one, so the penalty leaves the resolved motion alone.
// The accumulated vector turns with the particle's spin (the exact rotation, so a rigid spin carries
// it and changes nothing else). Pairs are soil-soil only: wall and periodic images have no velocity
// gradient of their own; each pair term is antisymmetric (V_a V_b), so linear momentum is conserved.
// Scene section [hourglass]: coefficient xi in (0, 20] (SPHinXsys' default: 4). It needs the
// kernel-gradient-corrected velocity gradient ([kernel] velocity_gradient = "corrected"; the plain
// sum misreads a linear field near a free surface, which the penalty would then fight) and the
// elastic soil (a penalty with the elastic G would stiffen plastic flow).
#include "run/effect.hpp"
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
  // The penalty's own stiffness: a_a = -K sum_b w_ab (u_a - u_b) has omega^2 <= 2 K max_a sum_b w_ab
  // (Gershgorin); the leapfrog needs omega dt < 2, this keeps half of that.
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
  double max_stiffness_ = 0;   // max_a xi G_a / rho_a sum_b V_b |dW/dr / r| at the last integration
};

}  // namespace sph
