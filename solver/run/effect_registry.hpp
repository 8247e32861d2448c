#pragma once
// The factory: a map from effect name (as written in a scene's `effects` list) to its constructor.
// The only place that knows every effect's type; what each reads is scene/effect_catalogue.hpp.
#include "scene/scene.hpp"
#include "state/effect.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sph {

using EffectMaker = std::function<std::unique_ptr<Effect>(const Scene&)>;

const std::map<std::string, EffectMaker>& effect_makers();
// Builds the named effects in the scene's order; throws InputError for an unknown name.
std::vector<std::unique_ptr<Effect>> make_effects(const Scene& scene);

}  // namespace sph
