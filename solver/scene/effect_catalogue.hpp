#pragma once
// The effects a scene may name in its `effects` list, what each does, and the scene sections it
// reads: the input grammar the scene reader checks. Their constructors live above the effects
// (run/effect_registry.hpp), under the same names (a unit test holds the two lists equal).
#include <map>
#include <string>
#include <vector>

namespace sph {

struct EffectInfo {
  std::string description;
  std::vector<std::string> sections;  // scene sections this effect reads (its parameters)
};

const std::map<std::string, EffectInfo>& effect_catalogue();

}  // namespace sph
