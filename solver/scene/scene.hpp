#pragma once
// A validated scene: what the TOML file says, checked, in SI units (angles in radians).
// Sections that belong to one effect (e.g. [artificial_viscosity]) are read by that effect's
// factory from `root`, so the core parser never needs to know every effect's parameters.
#include "core/particles.hpp"
#include "scene/keys.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sph {

struct Material {
  std::string name;
  double density = 0;        // kg/m^3
  double young = 0;          // Pa
  double poisson = 0;        // -
  double friction_angle = 0; // rad (Drucker-Prager soil only)
  double dilatancy_angle = 0;
  double cohesion = 0;       // Pa
  bool has_strength = false; // friction_angle given
};

struct SoilBlock {
  int material = 0;
  std::vector<Vec2> polygon;  // filled on a square lattice at the scene's soil spacing
  std::string initial_stress = "zero";  // "zero" | "k0" (geostatic)
  double k0 = -1;                       // lateral earth pressure ratio; < 0: from the material
  double surface_y = 0;                 // free surface height for the geostatic profile
};

struct Wall {
  std::string name;
  Vec2 point = Vec2::Zero();
  Vec2 normal = Vec2::UnitY();  // unit, pointing into the soil
  bool free_slip = false;       // else fixed (no-slip)
};

struct Scene {
  std::string file;       // where it came from (for messages)
  std::string name;
  Vec2 domain_min = Vec2::Zero(), domain_max = Vec2::Zero();
  double end_time = 0;    // s
  double cfl = 0.2;       // dt = cfl * h / (c_p + |v|_max)
  double fixed_dt = 0;    // s; 0 = adaptive
  double output_every = 0;// s; 0 = first and last frame only
  bool write_vtk = true;
  int threads = 0;        // 0 = OpenMP default
  double neighbour_skin = 0.1;  // Verlet skin, fraction of the interaction radius (0: rebuild every step)
  // [run] stop_at_rest: stop once t >= rest_after and the kinetic energy has stayed below
  // rest_fraction of its peak since the last release for rest_window; time.end is then optional (a
  // cap; infinite without it).
  bool stop_at_rest = false;
  double rest_fraction = 1e-4, rest_after = 0, rest_window = 0.02;
  // [run] remove_escaped: a soil particle that leaves the domain is removed and counted instead of
  // stopping the run.
  bool remove_escaped = false;
  Vec2 gravity = Vec2(0, -9.81);
  double h_over_dx = 1.3;
  // [kernel] velocity_gradient = "corrected": the soil's velocity gradient with the kernel-gradient
  // correction of Bonet & Lok (1999), exact for a linear velocity field also where the support is cut
  // by a free surface; "standard" (default): the plain SPH sum of eqs 10, 12.
  bool corrected_velocity_gradient = false;
  double soil_spacing = 0; // m
  std::vector<std::string> effects;
  std::vector<Material> materials;
  std::vector<SoilBlock> soil;
  std::vector<Wall> walls;

  std::shared_ptr<toml::table> root;  // the parsed document, for effect sections

  bool has_effect(std::string_view e) const;
  int material_index(const std::string& name) const;
  Keys section(std::string_view name) const;  // throws if missing
};

// Parses and validates a scene file; throws InputError with file:line:col on any problem.
Scene load_scene(const std::string& path);
// Same for a scene already in memory (tests, cases that vary a parameter); `file` names it in messages.
Scene parse_scene(std::string_view toml_text, const std::string& file);
Scene parse_scene(std::shared_ptr<toml::table> root, const std::string& file);

}  // namespace sph
