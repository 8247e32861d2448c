#pragma once
// What the two contact models (contact/particle_contact.hpp, contact/surface_contact.hpp) share:
// the [contact] table, the checks of a contact effect against the scene (the bodies it needs, a
// friction coefficient for every pair of materials it can bring together), a body's contact side,
// the per-pair parameters and which pairs of bodies a kind of contact covers.
#include "contact/contact_law.hpp"
#include "contact/friction.hpp"
#include "body/rigid_body.hpp"
#include "state/state.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace sph {

enum class ContactKind { soil_block, block_block, block_wall };
// particles: the paper's model, boundary particle against particle (eqs 19-27);
// surface: a particle against the other body's outline, with the same law.
enum class ContactModel { particles, surface };

std::string contact_effect_name(ContactKind kind);
// The model a scene asks for one kind: [contact] <kind>_model (e.g. block_block_model), else
// [contact] model, else surface (the default: verification/sliding_block, flat_stop and
// block_stack measure the friction the scene sets only with it; README there).
ContactModel contact_model(const Scene& scene, ContactKind kind);

class ContactSetup {
 public:
  ContactSetup(const Scene& scene, ContactKind kind);  // reads [contact] and checks the scene

  ContactKind kind;
  ContactModel model = ContactModel::particles;
  double zeta_n = 0, zeta_s = 0, dt_factor = 0.2, reference_overlap = 0.01;
  std::vector<Material> materials;
  std::optional<FrictionTable> friction;
  double soil_spacing = 0;

  std::string name() const { return contact_effect_name(kind); }
  // Material, spacing and per-particle mass of one body's boundary particles (kinematics zero).
  ContactSide body_side(const State& s, std::size_t body) const;
  // The same for a soil particle.
  ContactSide soil_side(const State& s, std::size_t particle) const;
  // One side per soil material present, with its lightest particle's mass: what bounds the step.
  std::vector<ContactSide> lightest_soil_sides(const State& s) const;
  ContactParameters parameters(int material_a, int material_b) const;
  // True when this kind of contact acts between bodies a and b (two blocks; a block and a wall;
  // never two kinematic bodies, walls or prescribed).
  bool covers(const RigidBody& a, const RigidBody& b) const;
  // For soil_block: the bodies soil can touch through it (not walls: soil meets those through
  // boundary.walls, which a second, contact, support would double; prescribed bodies are covered).
  bool covers_soil(const RigidBody& b) const { return kind == ContactKind::soil_block && !b.wall(); }
};

// Checkpoint of a contact effect's history: its tangential springs keyed by pair, the largest
// overlap of the last step (it sets the stable step) and the stored energy.
using Springs = std::unordered_map<std::uint64_t, Vec2>;
void save_springs(std::ostream& o, const Springs& springs, double max_overlap, double energy);
void restore_springs(std::istream& i, Springs& springs, double& max_overlap, double& energy);

}  // namespace sph
