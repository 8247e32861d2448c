#include "scene/effect_catalogue.hpp"

namespace sph {

const std::map<std::string, EffectInfo>& effect_catalogue() {
  static const std::map<std::string, EffectInfo> catalogue = {
      {"gravity", {"body force g on soil and moving bodies ([gravity] vector)", {"gravity"}}},
      {"soil.elastic", {"SPH soil, hypo-elastic with Jaumann rate (eqs 2, 13)", {}}},
      {"boundary.walls", {"fixed / free-slip soil walls by mirror particles ([[walls]])", {}}},
      {"boundary.clamp", {"soil particles in a rectangle held fixed, in every SPH sum ([clamp])", {"clamp"}}},
      {"stabilisation.artificial_viscosity",
       {"Monaghan artificial viscosity, part of C_ab of eq. 2", {"artificial_viscosity"}}},
      {"soil.drucker_prager",
       {"SPH soil, Drucker-Prager non-associated with the return of Bui et al. 2008 (eqs 2, 5-9, 13)", {}}},
      {"stabilisation.artificial_stress",
       {"Monaghan / Gray et al. artificial stress against tensile instability, part of C_ab of eq. 2",
        {"artificial_stress"}}},
      {"stabilisation.hourglass",
       {"hourglass control of Zhang et al. 2024: time-integrated penalty on the pair velocity the gradient "
        "does not explain (elastic soil, corrected gradient)",
        {"hourglass"}}},
      {"damping", {"viscous damping for settling phases", {"damping"}}},
      {"rigid_bodies", {"rigid blocks and walls of boundary particles, eqs 14-18 ([[bodies]])", {"bodies"}}},
      {"contact.soil_block", {"soft contact soil - body, eqs 19-27, particle or surface model ([contact])", {"contact"}}},
      {"contact.block_block", {"soft contact between blocks, eqs 19-27, particle or surface model ([contact])",
                               {"contact"}}},
      {"contact.block_wall", {"soft contact block - fixed body, eqs 19-27, particle or surface model ([contact])",
                              {"contact"}}},
      {"friction", {"Coulomb friction per material pair for the contact effects, eqs 23-27 ([friction])",
                    {"friction"}}},
      {"boundary.periodic", {"periodic soil box by shifted ghost particles ([periodic])", {"periodic"}}},
      {"forces.manufactured",
       {"verification: body force of the V1 manufactured solution ([manufactured])", {"manufactured"}}},
      {"forces.base_motion",
       {"base shaking: inertial force -m a_g(t) in the base's frame ([base_motion])", {"base_motion"}}},
      {"forces.body_push",
       {"verification: a horizontal load growing linearly in time on named bodies ([body_push])", {"body_push"}}},
      {"forces.spring", {"verification: harmonic spring on each soil particle ([spring])", {"spring"}}},
  };
  return catalogue;
}

}  // namespace sph
