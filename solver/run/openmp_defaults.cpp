#include "run/openmp_defaults.hpp"

#include <unistd.h>

#include <cstdlib>

namespace sph {

void apply_openmp_defaults(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;  // the user's choice, or done
  if (setenv("GOMP_SPINCOUNT", "1000", 0) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: then the default stays
}

}  // namespace sph
