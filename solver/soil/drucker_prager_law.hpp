#pragma once
// Effect `soil.drucker_prager`: the SPH soil continuum (soil/continuum.hpp) with the non-associated
// Drucker-Prager law of soil/drucker_prager.hpp (eqs 5-9, 13; stress return of Bui et al. 2008) as
// the per-material SoilLaw. Every soil material must carry friction_angle (its strength); the
// equivalent deviatoric plastic strain accumulates in State::soil.plastic_strain.
#include "state/effect.hpp"
#include "scene/scene.hpp"
#include "soil/drucker_prager.hpp"

#include <memory>

namespace sph {

// The stress-point parameters of a scene material (angles already in radians).
DruckerPragerParams drucker_prager_params(const Material& m);

// Throws InputError naming the material and the missing key when a soil material has no friction_angle.
std::unique_ptr<Effect> make_drucker_prager_soil(const Scene& scene);

}  // namespace sph
