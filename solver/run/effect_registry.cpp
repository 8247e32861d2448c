#include "run/effect_registry.hpp"

#include "boundary/clamp.hpp"
#include "boundary/mirror_walls.hpp"
#include "contact/friction.hpp"
#include "contact/particle_contact.hpp"
#include "contact/surface_contact.hpp"
#include "boundary/periodic.hpp"
#include "core/error.hpp"
#include "forces/base_motion.hpp"
#include "forces/body_push.hpp"
#include "forces/damping.hpp"
#include "forces/gravity.hpp"
#include "rigid/rigid_bodies.hpp"
#include "forces/manufactured_force.hpp"
#include "forces/spring.hpp"
#include "soil/artificial_stress.hpp"
#include "soil/artificial_viscosity.hpp"
#include "soil/continuum.hpp"
#include "soil/drucker_prager_law.hpp"
#include "soil/hourglass_control.hpp"

namespace sph {

template <class T>
static std::unique_ptr<Effect> make(const Scene& s) {
  return std::make_unique<T>(s);
}

// [contact] model picks the paper's particle-particle contact or the particle-outline one.
template <ContactKind K>
static std::unique_ptr<Effect> make_contact(const Scene& s) {
  if (contact_model(s, K) == ContactModel::surface) return std::make_unique<SurfaceContact>(s, K);
  return std::make_unique<ParticleContact>(s, K);
}

const std::map<std::string, EffectEntry>& effect_registry() {
  static const std::map<std::string, EffectEntry> registry = {
      {"gravity", {"body force g on soil and moving bodies ([gravity] vector)", {"gravity"}, make<Gravity>}},
      {"soil.elastic", {"SPH soil, hypo-elastic with Jaumann rate (eqs 2, 13)", {}, make_elastic_soil}},
      {"boundary.walls", {"fixed / free-slip soil walls by mirror particles ([[walls]])", {}, make<MirrorWalls>}},
      {"boundary.clamp", {"soil particles in a rectangle held fixed, in every SPH sum ([clamp])", {"clamp"}, make<Clamp>}},
      {"stabilisation.artificial_viscosity",
       {"Monaghan artificial viscosity, part of C_ab of eq. 2", {"artificial_viscosity"}, make<ArtificialViscosity>}},
      {"soil.drucker_prager",
       {"SPH soil, Drucker-Prager non-associated with the return of Bui et al. 2008 (eqs 2, 5-9, 13)", {},
        make_drucker_prager_soil}},
      {"stabilisation.artificial_stress",
       {"Monaghan / Gray et al. artificial stress against tensile instability, part of C_ab of eq. 2",
        {"artificial_stress"}, make<ArtificialStress>}},
      {"stabilisation.hourglass",
       {"hourglass control of Zhang et al. 2024: time-integrated penalty on the pair velocity the gradient "
        "does not explain (elastic soil, corrected gradient)",
        {"hourglass"}, make<HourglassControl>}},
      {"damping", {"viscous damping for settling phases", {"damping"}, make<Damping>}},
      {"rigid_bodies", {"rigid blocks and walls of boundary particles, eqs 14-18 ([[bodies]])", {"bodies"},
                        make<RigidBodiesEffect>}},
      {"contact.soil_block", {"soft contact soil - body, eqs 19-27, particle or surface model ([contact])", {"contact"},
                              make_contact<ContactKind::soil_block>}},
      {"contact.block_block", {"soft contact between blocks, eqs 19-27, particle or surface model ([contact])",
                               {"contact"}, make_contact<ContactKind::block_block>}},
      {"contact.block_wall", {"soft contact block - fixed body, eqs 19-27, particle or surface model ([contact])",
                              {"contact"}, make_contact<ContactKind::block_wall>}},
      {"friction", {"Coulomb friction per material pair for the contact effects, eqs 23-27 ([friction])",
                    {"friction"}, make<Friction>}},
      {"boundary.periodic", {"periodic soil box by shifted ghost particles ([periodic])", {"periodic"}, make<PeriodicBox>}},
      {"forces.manufactured",
       {"verification: body force of the V1 manufactured solution ([manufactured])", {"manufactured"},
        make<ManufacturedForce>}},
      {"forces.base_motion",
       {"base shaking: inertial force -m a_g(t) in the base's frame ([base_motion])", {"base_motion"},
        make<BaseMotion>}},
      {"forces.body_push",
       {"verification: a horizontal load growing linearly in time on named bodies ([body_push])", {"body_push"},
        make<BodyPush>}},
      {"forces.spring", {"verification: harmonic spring on each soil particle ([spring])", {"spring"}, make<Spring>}},
  };
  return registry;
}

std::vector<std::unique_ptr<Effect>> make_effects(const Scene& scene) {
  std::vector<std::unique_ptr<Effect>> out;
  for (const auto& name : scene.effects) {
    const auto it = effect_registry().find(name);
    if (it == effect_registry().end()) throw InputError(scene.file + ": unknown effect '" + name + "'");
    out.push_back(it->second.make(scene));
  }
  return out;
}

}  // namespace sph
