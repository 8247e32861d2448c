#pragma once
// Monaghan (2000) / Gray, Monaghan & Swift (2001) artificial stress, the tensile-instability part of
// the stabilisation term C_ab of eq. 2:
//   C_ab += (R_a + R_b) f_ab^n,   f_ab = W(r_ab) / W(dx),   dx the soil lattice spacing,
// with R_a built in the principal frame of the in-plane stress sigma_a (positive in tension):
//   R_i = -epsilon sigma_i / rho_a^2  if sigma_i > 0,  else 0   (i = 1, 2),
// rotated back to x, y. R is a compressive (repulsive) correction acting only where the soil is in
// tension, so a soil in compression everywhere feels nothing. The out-of-plane zz component does not
// enter: the 2D momentum equation has no zz term.
// Scene section [artificial_stress]: epsilon in [0, 1] (Gray et al. 2001: 0.3 for elastic solids;
// Bui et al. 2008 used 0.5 for soil), n >= 1 (Monaghan 2000 found n ~ 4 for h = 1.5 dx; Bui 2008: 2.55).
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace sph {

// The artificial stress tensor R of one particle (R.zz = 0); R = -(epsilon / rho^2) sigma on the
// tensile principal directions only. Exact in closed form (no angle is formed): with the in-plane
// principal stresses s1 >= s2, the projector on direction 1 is P1 = (sigma - s2 I) / (s1 - s2).
Stress artificial_stress(const Stress& sigma, double rho, double epsilon);

class ArtificialStress : public Effect {
 public:
  explicit ArtificialStress(const Scene& scene);
  std::string name() const override { return "stabilisation.artificial_stress"; }
  void initialise(State& s) override;
  void forces(State& s) override;
  double interaction_radius(const State& s) const override { return s.kernel->support(); }

  double epsilon() const { return epsilon_; }
  double exponent() const { return n_; }

 private:
  double epsilon_ = 0, n_ = 0, dx_ = 0, inv_w_dx_ = 0;
  std::vector<Stress> r_;  // per SPH point in neighbour indexing (soil, then ghosts); boundary slots unused
};

}  // namespace sph
