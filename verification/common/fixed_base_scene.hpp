#pragma once
// A block of cohesionless Drucker-Prager soil (rows x cols particles at spacing dx, lower left corner
// at the origin) on a fixed (rough) base wall y = 0, with gravity tilted by `tilt` (radians, towards
// +x): a base inclined by that angle, the slope running along +x; with Monaghan's artificial
// viscosity (alpha = beta = 0.5) unless `viscosity` is false. Used by the soil-on-wall friction case
// and the fixed-base unit tests.
#include "state/state.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sph {

inline std::string fixed_base_scene(int rows, int cols, double dx, double phi_deg, double tilt = 0.0,
                                    double g = 9.81, bool viscosity = true) {
  return R"(
effects = ["gravity", "soil.drucker_prager", "boundary.walls")" +
         std::string(viscosity ? R"(, "stabilisation.artificial_viscosity"])" : "]") + R"(
[domain]
min = [-0.05, -0.05]
max = [1.0, 0.2]
[time]
end = 1.0
cfl = 0.2
[output]
vtk = false
[gravity]
acceleration = [)" + std::to_string(g * std::sin(tilt)) + ", " + std::to_string(-g * std::cos(tilt)) + R"(]
[[materials]]
name = "rods"
density = 2650.0
young_modulus = 0.84e6
poisson_ratio = 0.3
friction_angle = )" + std::to_string(phi_deg) + R"(
dilatancy_angle = 0.0
cohesion = 0.0
[[soil]]
material = "rods"
spacing = )" + std::to_string(dx) + R"(
rectangle = { min = [0.0, 0.0], max = [)" + std::to_string(cols * dx) + ", " + std::to_string(rows * dx) + R"(] }
[[walls]]
name = "base"
point = [0.0, 0.0]
normal = [0.0, 1.0]
type = "fixed"
)" + (viscosity ? "[artificial_viscosity]\nalpha = 0.5\nbeta = 0.5\n" : "");
}

// The time from which every soil particle has stayed slower than `speed` (NaN while one is not):
// called after every step, it gives when the soil came to rest for good.
inline void update_rest_time(const State& st, double speed, double& t_rest) {
  double vmax = 0;
  for (const Vec2& v : st.soil.v) vmax = std::max(vmax, v.norm());
  if (vmax >= speed) t_rest = NAN;
  else if (std::isnan(t_rest)) t_rest = st.t;
}

}  // namespace sph
