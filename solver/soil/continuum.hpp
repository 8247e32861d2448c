#pragma once
// The soil as an SPH continuum: momentum (eq. 2, stress part), continuity, and the stress update
// (eq. 13) through a constitutive law chosen by the effect name:
//   soil.elastic          hypo-elastic with the Jaumann rate (eq. 13 without the plastic term)
//   soil.drucker_prager   eqs 5-9, 13 with the return of Bui et al. (2008)
// Density evolves by continuity, d rho/dt = -rho div v (summation density would under-estimate it
// at the free surface, which is most of a collapsing slope). The velocity gradient is the plain SPH
// sum, or with [kernel] velocity_gradient = "corrected" the kernel-gradient-corrected one.
#include "state/effect.hpp"
#include "scene/scene.hpp"
#include "soil/linear_elastic.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sph {

// The constitutive law of one soil material: advances a stress over dt for a velocity gradient.
class SoilLaw {
 public:
  virtual ~SoilLaw() = default;
  virtual ElasticModuli moduli() const = 0;
  // Updates stresses [begin, end) of the particles listed in `which` (all of one material).
  virtual void update(std::vector<Stress>& s, const std::vector<StrainRate>& d, std::vector<double>& plastic,
                      const std::vector<std::size_t>& which, double dt) const = 0;
};

class SoilContinuum : public Effect {
 public:
  SoilContinuum(const Scene& scene, std::string name, std::vector<std::unique_ptr<SoilLaw>> laws);
  std::string name() const override { return name_; }
  void initialise(State& s) override;
  void soil_removed(State& s, const std::vector<std::size_t>&, std::size_t) override { initialise(s); }
  void advance(State& s, double dt) override;
  void forces(State& s) override;
  double interaction_radius(const State& s) const override { return s.kernel->support(); }
  double stable_dt(const State& s) const override;
  double potential_energy(const State& s) const override;  // elastic strain energy

  double wave_speed() const { return c_max_; }

 private:
  void velocity_gradient(State& s);
  void update_correction(const State& s);
  std::vector<double> volume_;                 // m / rho per SPH point (State::points numbering)
  std::vector<Eigen::Matrix2d> correction_;    // A^-1 per soil particle (corrected gradient only)
  std::vector<Eigen::Matrix2d> traction_rho2_; // sigma A^-T / rho^2 per SPH point (A^-1 = I: plain gradient, wall images)
  std::uint64_t correction_generation_ = 0;    // the KernelPairs::generation correction_ belongs to
  std::string name_;
  std::vector<std::unique_ptr<SoilLaw>> laws_;  // by scene material index (null: not soil)
  std::vector<std::vector<std::size_t>> members_;  // soil particles of each material
  double cfl_ = 0.2, c_max_ = 0;
  bool corrected_ = false;  // [kernel] velocity_gradient = "corrected"
};

std::unique_ptr<Effect> make_elastic_soil(const Scene& scene);

}  // namespace sph
