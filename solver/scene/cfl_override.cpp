#include "scene/cfl_override.hpp"

namespace sph {

double& cfl_override() {
  static double cfl = 0;
  return cfl;
}

}  // namespace sph
