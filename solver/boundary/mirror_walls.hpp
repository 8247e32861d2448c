#pragma once
// Soil walls as mirror (ghost) particles. Each wall is a straight line (point, inward normal); every
// soil particle within the kernel support of a wall gets an image reflected across it (and across
// both walls near a corner). The image carries:
//   free-slip:  v_g = v - 2 (v.n) n, sigma_g = R sigma R (R = I - 2 n n): the tangential shear is odd,
//               so the wall transmits no shear - an exact symmetry plane;
//   fixed:      v_g = -v, sigma_g = sigma: velocity vanishes on the wall and the shear traction is
//               transmitted (displacement odd, its gradient even). The tangential velocity then
//               jumps by 2 v_t across the wall, and the velocity gradient takes that jump's
//               derivative normal to the wall only (the no-slip shear dv_t/dn), not its derivative
//               along the wall: over images that are not symmetric along the wall (a disordered
//               front) the latter is of order v_t/dx with no physical meaning, and as a volumetric
//               strain rate it drove the density of soil sliding fast on a fixed base to zero and
//               below (FixedBase.SlidingPlugOnTheBaseHasNoVolumetricStrainRate). The image keeps
//               v_g = -v everywhere else (the artificial viscosity).
// In both, the normal stress is extended linearly with the hydrostatic gradient,
// sigma_g,nn = sigma_nn - rho g.(x_g - x) (after Adami et al. 2012, for a solid), so a soil at rest
// under gravity is in equilibrium right up to the wall instead of sagging by ~h. The extension is
// bounded by twice the particle's own normal compression (hydrostatic_extension): soil resting on
// the wall never needs more, and a stress-free grain must not be held up by its image's pressure.
//
// Mirror images alone cannot stop a stress-free particle thrown at a wall (cohesionless soil at a
// toe): the kernel gradient vanishes as a particle meets its own image. So a particle closer than
// r0 = dx/2 (where the lattice puts the first row) also feels a no-penetration acceleration
//   a_n = (c_p^2 / dx) ((r0 - d) / r0)^2,
// zero at rest on the wall, c_p^2/dx at contact; its stiffness 4 c_p^2/dx^2 keeps omega dt < 2 for
// any cfl <= 1 (dt = cfl h / c_p, h <= 1.5 dx). A fixed wall is fully rough: its tangential
// resistance against sliding reaches the Coulomb limit tan(phi) N of the soil's own friction angle
// on the wall's whole normal reaction N (the images' stress term and the push, per unit mass). The
// images' stress term alone transmits only the particle's own shear stress, which the yield surface
// bounds by the particle's pressure, not by the wall's normal stress: a lone grain on a fixed base
// slid with an apparent friction of 0.2 instead of tan(19.8 deg) = 0.36 (solver/tests/
// fixed_base_test.cpp), since the push carried only ~1 % of its weight. So the wall adds what the
// images' shear leaves short of tan(phi) N, as an impulse on each half kick that stops the particle
// along the wall when the limit allows and never reverses it (phi = 0 for elastic soil): static
// friction holds a steady load without creep. A free-slip wall is frictionless. A particle found
// behind a wall still stops the run.
#include "state/effect.hpp"
#include "scene/scene.hpp"

namespace sph {

// The hydrostatic extension of an image's normal stress, bounded by twice the particle's own normal
// compression sigma_nn (tension positive), so that a stress-free particle gets no push from its image.
double hydrostatic_extension(double extension, double sigma_nn);

class MirrorWalls : public Effect {
 public:
  explicit MirrorWalls(const Scene& scene);
  std::string name() const override { return "boundary.walls"; }
  void initialise(State& s) override;  // every soil particle must start in front of every wall
  void kick(State& s, double half_dt) override;  // Coulomb friction of the fixed walls
  void after_kick(State& s) override;  // images take the half-step velocities
  void prepare(State& s) override;     // images of the new positions and stresses
  void forces(State& s) override;      // no-penetration force; a particle behind a wall stops the run
  void save(std::ostream& o) const override;  // the walls of each image (the set outlives a step with a skin)
  void restore(std::istream& i) override;

 private:
  struct Image {
    Vec2 point, normal;
    bool free_slip;
    double distance(const Vec2& x) const { return (x - point).dot(normal); }  // signed, > 0 on the soil's side
  };
  Vec2 mirror_velocity(const Image& w, const Vec2& v) const;
  struct Reaction { double normal; Vec2 tangential; };  // per unit mass, normal along the wall normal
  Reaction image_reaction(const State& s, std::size_t a, std::size_t wall) const;
  void build(State& s, bool positions);
  double push(double d) const;  // no-penetration acceleration at distance d from a wall (m/s^2)
  std::vector<Image> walls_;
  std::vector<std::string> names_;
  std::string file_;
  Vec2 g_ = Vec2::Zero();
  double r0_ = 0, stiffness_ = 0;  // no-penetration reach (m) and c_p^2 / dx (m/s^2)
  std::vector<double> friction_;    // tan(phi) per material
  std::vector<std::vector<int>> chain_;  // per ghost: the walls it was reflected across
  struct Stamped { std::size_t step = ~std::size_t(0); Reaction reaction{}; };
  std::vector<Stamped> reactions_;  // per (particle, wall): the last reaction the friction computed, and its step
};

}  // namespace sph
