#pragma once
// Effect `friction` ([friction] pairs = [{a = "block", b = "base", mu = 0.6}, ...]): switches on
// the tangential part of every contact effect named (eqs 23-27) with a Coulomb coefficient per
// pair of materials. The effect itself has no hooks: the contact effects read the same table and
// refuse to run when a pair of materials that can touch has no coefficient.
// A pair may also give a kinetic coefficient, mu_kinetic in [0, mu] (mu is then the static one):
// a contact slipping at [friction] stick_speed or faster is capped at mu_kinetic, a slower one at
// mu (contact/contact_law.hpp). Without it kinetic = static, the paper's one coefficient.
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <map>
#include <utility>

namespace sph {

// [friction] stick_speed when not given: above the elastic slip of a contact taking its load (a few
// mm/s), below the slides the suite measures (0.1-2 m/s); data/scenes/README.md [friction].
inline constexpr double kDefaultStickSpeed = 1e-2;  // m/s

class FrictionTable {
 public:
  explicit FrictionTable(const Scene& scene);  // reads and checks [friction]
  // NaN when the pair has no coefficient.
  double mu(int material_a, int material_b) const;
  double mu_kinetic(int material_a, int material_b) const;  // = mu when the pair gives none
  double stick_speed() const { return stick_speed_; }       // m/s

 private:
  std::map<std::pair<int, int>, std::pair<double, double>> mu_;  // static, kinetic
  double stick_speed_ = 0;
};

class Friction : public Effect {
 public:
  explicit Friction(const Scene& scene);
  std::string name() const override { return "friction"; }
};

}  // namespace sph
