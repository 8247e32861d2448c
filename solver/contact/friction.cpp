#include "contact/friction.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

FrictionTable::FrictionTable(const Scene& scene) {
  Keys k = scene.section("friction");
  auto pairs = k.tables("pairs");
  if (pairs.empty()) k.fail("pairs", "must list at least one {a = material, b = material, mu = coefficient}");
  for (Keys& p : pairs) {
    int m[2];
    const char* side[2] = {"a", "b"};
    for (int i = 0; i < 2; ++i) {
      const std::string name = p.text(side[i]);
      m[i] = scene.material_index(name);
      if (m[i] < 0) p.fail(side[i], "names no [[materials]] entry: \"" + name + "\"");
    }
    const double mu = p.number("mu", "-", Range::non_negative());  // Coulomb coefficient, eq. 27
    // Kinetic never above static: a contact that slid would otherwise hold more than one at rest.
    const double mu_k = p.number("mu_kinetic", "-", Range{0.0, mu}, mu);
    p.finish();
    const auto key = std::minmax(m[0], m[1]);
    if (!mu_.emplace(key, std::pair{mu, mu_k}).second)
      p.fail("mu", "a coefficient for this pair of materials is already given");
  }
  stick_speed_ = k.number("stick_speed", "m/s", Range::positive(), kDefaultStickSpeed);
  k.finish();
}

double FrictionTable::mu(int a, int b) const {
  const auto it = mu_.find(std::minmax(a, b));
  return it == mu_.end() ? NAN : it->second.first;
}

double FrictionTable::mu_kinetic(int a, int b) const {
  const auto it = mu_.find(std::minmax(a, b));
  return it == mu_.end() ? NAN : it->second.second;
}

Friction::Friction(const Scene& scene) {
  FrictionTable{scene};
  if (!scene.has_effect("contact.soil_block") && !scene.has_effect("contact.block_block") &&
      !scene.has_effect("contact.block_wall"))
    throw InputError(scene.file + ": effect 'friction' needs a contact effect to act through "
                                  "(contact.soil_block, contact.block_block or contact.block_wall)");
}

}  // namespace sph
