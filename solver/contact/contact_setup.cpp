#include "contact/contact_setup.hpp"

#include "core/error.hpp"
#include "io/binary.hpp"
#include "body/body_spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace sph {

std::string contact_effect_name(ContactKind kind) {
  switch (kind) {
    case ContactKind::soil_block: return "contact.soil_block";
    case ContactKind::block_block: return "contact.block_block";
    case ContactKind::block_wall: return "contact.block_wall";
  }
  return "";
}

static std::string model_key(ContactKind kind) { return contact_effect_name(kind).substr(8) + "_model"; }

static const std::vector<std::string> kModels = {"particles", "surface"};

static ContactModel read_model(Keys& k, ContactKind kind) {
  const std::string all = k.text("model", kModels, "surface");
  return k.text(model_key(kind), kModels, all) == "surface" ? ContactModel::surface : ContactModel::particles;
}

ContactModel contact_model(const Scene& scene, ContactKind kind) {
  Keys k = scene.section("contact");
  return read_model(k, kind);
}

ContactSetup::ContactSetup(const Scene& scene, ContactKind kind_)
    : kind(kind_), materials(scene.materials), soil_spacing(scene.soil_spacing) {
  const std::string me = name();
  if (!scene.has_effect("rigid_bodies"))
    throw InputError(scene.file + ": effect '" + me + "' needs the effect 'rigid_bodies' (and its [[bodies]])");
  const auto order = [&](const std::string& e) {
    return std::find(scene.effects.begin(), scene.effects.end(), e) - scene.effects.begin();
  };
  if (order("rigid_bodies") > order(me))
    throw InputError(scene.file + ": effects lists '" + me + "' before 'rigid_bodies'; list rigid_bodies first "
                                  "(the contact effect is set up from the bodies it builds)");
  const std::vector<BodySpec> bodies = read_bodies(scene);
  const auto blocks = static_cast<std::size_t>(std::count_if(bodies.begin(), bodies.end(), [](const BodySpec& b) { return b.block(); }));
  const std::size_t walls = bodies.size() - blocks;
  const std::string counts = "; the scene has " + std::to_string(blocks) + " block(s) and " + std::to_string(walls) +
                             " fixed body(ies) in [[bodies]]";
  if (kind == ContactKind::soil_block && (scene.soil.empty() || blocks < 1))
    throw InputError(scene.file + ": effect '" + me + "' needs [[soil]] and at least one block (not fixed)" + counts +
                     (scene.soil.empty() ? " and no soil" : ""));
  if (kind == ContactKind::block_block && blocks < 2)
    throw InputError(scene.file + ": effect '" + me + "' needs at least two bodies that are not fixed" + counts);
  if (kind == ContactKind::block_wall && (blocks < 1 || walls < 1))
    throw InputError(scene.file + ": effect '" + me + "' needs at least one block and one fixed body" + counts);

  Keys k = scene.section("contact");
  model = read_model(k, kind);
  for (ContactKind other : {ContactKind::soil_block, ContactKind::block_block, ContactKind::block_wall})
    k.text(model_key(other), kModels, "surface");  // the other kinds' overrides: checked here too
  zeta_n = k.number("damping_ratio", "-", Range::non_negative());
  zeta_s = k.number("tangential_damping_ratio", "-", Range::non_negative(), zeta_n);
  dt_factor = k.number("dt_factor", "-", {0.0, 1.0, true, false}, 0.2);
  reference_overlap = k.number("reference_overlap", "-", {0.0, 0.5, true, false}, 0.01);
  k.finish();

  if (!scene.has_effect("friction")) return;
  friction.emplace(scene);
  // Every pair of materials this effect can bring into contact needs a coefficient.
  std::set<std::pair<int, int>> touching;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (kind == ContactKind::soil_block && bodies[i].block())
      for (const auto& sb : scene.soil) touching.insert(std::minmax(sb.material, bodies[i].material));
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      const bool both_blocks = bodies[i].block() && bodies[j].block();
      const bool one_wall = bodies[i].block() != bodies[j].block();
      if ((kind == ContactKind::block_block && both_blocks) || (kind == ContactKind::block_wall && one_wall))
        touching.insert(std::minmax(bodies[i].material, bodies[j].material));
    }
  }
  for (const auto& [a, b] : touching)
    if (std::isnan(friction->mu(a, b)))
      throw InputError(scene.file + ": [friction] has no coefficient for materials \"" + materials[a].name + "\" and \"" +
                       materials[b].name + "\", which can touch through '" + me + "'; add {a = \"" +
                       materials[a].name + "\", b = \"" + materials[b].name + "\", mu = ...} to [friction] pairs");
}

ContactSide ContactSetup::body_side(const State& s, std::size_t body) const {
  const RigidBody& b = s.rigid.bodies[body];
  ContactSide side = material_side(materials[static_cast<std::size_t>(b.material)]);
  side.spacing = s.rigid.particles.spacing[b.first];
  side.mass = b.particle_mass();
  return side;
}

ContactSide ContactSetup::soil_side(const State& s, std::size_t a) const {
  ContactSide side = material_side(materials[static_cast<std::size_t>(s.soil.material[a])]);
  side.spacing = soil_spacing;
  side.mass = s.soil.m[a];
  return side;
}

std::vector<ContactSide> ContactSetup::lightest_soil_sides(const State& s) const {
  std::vector<double> lightest(materials.size(), std::numeric_limits<double>::infinity());
  for (std::size_t a = 0; a < s.soil.size(); ++a) {
    auto& m = lightest[static_cast<std::size_t>(s.soil.material[a])];
    m = std::min(m, s.soil.m[a]);
  }
  std::vector<ContactSide> out;
  for (std::size_t m = 0; m < materials.size(); ++m)
    if (std::isfinite(lightest[m])) {
      ContactSide side = material_side(materials[m]);
      side.spacing = soil_spacing;
      side.mass = lightest[m];
      out.push_back(side);
    }
  return out;
}

ContactParameters ContactSetup::parameters(int ma, int mb) const {
  ContactParameters p;
  p.damping_ratio = zeta_n;
  p.tangential_damping_ratio = zeta_s;
  if (friction) {
    p.friction = true;
    p.mu = friction->mu(ma, mb);
    p.mu_kinetic = friction->mu_kinetic(ma, mb);
    p.stick_speed = friction->stick_speed();
  }
  return p;
}

bool ContactSetup::covers(const RigidBody& a, const RigidBody& b) const {
  if (a.kinematic() && b.kinematic()) return false;  // neither can respond: no finite effective mass
  if (kind == ContactKind::block_block) return !a.wall() && !b.wall();
  if (kind == ContactKind::block_wall) return a.wall() != b.wall();
  return false;
}

void save_springs(std::ostream& o, const Springs& springs, double max_overlap, double energy) {
  std::vector<std::uint64_t> keys;
  std::vector<Vec2> values;
  for (const auto& [k, v] : springs) {
    keys.push_back(k);
    values.push_back(v);
  }
  binary::put(o, keys);
  binary::put(o, values);
  binary::put(o, max_overlap);
  binary::put(o, energy);
}

void restore_springs(std::istream& i, Springs& springs, double& max_overlap, double& energy) {
  std::vector<std::uint64_t> keys;
  std::vector<Vec2> values;
  binary::get(i, keys);
  binary::get(i, values);
  binary::get(i, max_overlap);
  binary::get(i, energy);
  if (keys.size() != values.size()) throw std::runtime_error("checkpoint is corrupt (contact history)");
  springs.clear();
  for (std::size_t k = 0; k < keys.size(); ++k) springs.emplace(keys[k], values[k]);
}

}  // namespace sph
