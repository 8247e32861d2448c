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

const std::map<std::string, EffectMaker>& effect_makers() {
  static const std::map<std::string, EffectMaker> makers = {
      {"gravity", make<Gravity>},
      {"soil.elastic", make_elastic_soil},
      {"boundary.walls", make<MirrorWalls>},
      {"boundary.clamp", make<Clamp>},
      {"stabilisation.artificial_viscosity", make<ArtificialViscosity>},
      {"soil.drucker_prager", make_drucker_prager_soil},
      {"stabilisation.artificial_stress", make<ArtificialStress>},
      {"stabilisation.hourglass", make<HourglassControl>},
      {"damping", make<Damping>},
      {"rigid_bodies", make<RigidBodiesEffect>},
      {"contact.soil_block", make_contact<ContactKind::soil_block>},
      {"contact.block_block", make_contact<ContactKind::block_block>},
      {"contact.block_wall", make_contact<ContactKind::block_wall>},
      {"friction", make<Friction>},
      {"boundary.periodic", make<PeriodicBox>},
      {"forces.manufactured", make<ManufacturedForce>},
      {"forces.base_motion", make<BaseMotion>},
      {"forces.body_push", make<BodyPush>},
      {"forces.spring", make<Spring>},
  };
  return makers;
}

std::vector<std::unique_ptr<Effect>> make_effects(const Scene& scene) {
  std::vector<std::unique_ptr<Effect>> out;
  for (const auto& name : scene.effects) {
    const auto it = effect_makers().find(name);
    if (it == effect_makers().end()) throw InputError(scene.file + ": unknown effect '" + name + "'");
    out.push_back(it->second(scene));
  }
  return out;
}

}  // namespace sph
