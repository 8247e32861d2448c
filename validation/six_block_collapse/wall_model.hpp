#pragma once
// The six-block wall collapse (README.md here) as one function: scene file + uncertain inputs in,
// block positions, soil surface, failure zone and cost out. Shared by the validation case
// (six_block_collapse) and the input-uncertainty sample (six_block_uncertainty).
#include "analysis/limit_equilibrium.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace wall {

constexpr int kCourses = 6;  // the paper's wall
constexpr double kG = 9.81;  // m/s^2, the scene's gravity (unit weight -> density)
// The window of the studies near the limit state (input sample, strength bisection): 6 s after the
// release, since walls there come to rest later than the nominal one (the scene stops at 2.1 s).
constexpr double kStudyEndTime = 6.1;  // s

// The inputs the uncertainty study varies; the defaults are the paper's values (sect. 3-4).
struct Inputs {
  double mu_block_block = 0.62, mu_block_base = 0.60, mu_block_soil = 0.56;
  double friction_angle_deg = 19.8;
  double unit_weight = 23e3;  // N/m^3
  double young_modulus = 1.5e6;  // Pa
  // mu_kinetic / mu of the three block coefficients (static and kinetic friction,
  // data/scenes/README.md [friction]); 1: one coefficient, the paper's model.
  double kinetic_ratio = 1.0;
  double stick_speed = NAN;  // m/s, [friction] stick_speed; NaN: the scene's (default 0.01)
};

struct Options {
  std::string vtk_dir;                 // empty: no VTK frames
  std::string series_csv;              // empty: no block time series
  std::vector<double> snapshot_after;  // s after the release: soil/block snapshots to keep
  double end_time = 0;                 // s; 0: the scene's time.end
  double spacing_scale = 1;            // multiplies the soil spacing and every body's boundary spacing
  std::string contact_model;           // "particles" or "surface" for every contact kind; empty: the scene's
  // Courses of the wall: 0 = the scene's six. Otherwise the scene's regular wall with n courses
  // (blocks 3.2 x 2.5 cm, set back 1.3 cm a course toward the soil) and the soil filled to the top
  // of course n (H = 2.5 n cm), stepped behind the wall as in the scene.
  int courses = 0;
  // Base shaking: the body of a [base_motion] table (effect forces.base_motion, data/scenes/README.md)
  // as TOML text; empty: none.
  std::string base_motion;
  bool stop_at_rest = true;  // false: run to end_time even when the wall is at rest (a shaking to come)
};

// A block's physical outline (the particle polygon grown by half its boundary spacing).
using Corners = std::array<std::array<double, 2>, 4>;

struct Block {
  double front = 0;      // x of the farthest point of the outline (the front face), m
  double com_x = 0, com_y = 0, angle_deg = 0;
  Corners corners{};
};

struct Snapshot {
  double t = 0;  // s after the release
  std::vector<std::array<double, 3>> soil;  // x, y, accumulated plastic strain
  std::vector<Block> blocks;
};

struct Result {
  bool completed = false, at_rest = false;
  std::string diagnosis;
  double dx = 0, wall_s = 0, t_end = 0, t_release = 0;
  std::size_t soil_particles = 0, boundary_particles = 0, steps = 0;
  double ke_release_ratio = 0;  // KE at release / (M_soil g H): the geostatic criterion
  double ke_peak = 0;           // J/m, after the release
  std::vector<Block> initial, final;  // bottom course first
  int farthest = 0;             // index (0 = bottom course) of the block with the largest front
  // Stand or collapse, from the blocks' motion: collapsed when some block ends more than half a
  // block height (1.25 cm) from where it started or turned by more than kCollapseAngleDeg. A wall
  // that stands moves by millimetres and a few degrees (the blocks settle onto the soil); one that
  // collapses travels ~15 cm (the experiment's Block No. 1 ends 15 cm beyond the wall's toe).
  bool collapsed = false;
  double largest_move = 0, largest_turn_deg = 0;  // the measures behind it
  // The studies' verdict (strength, height): a wall stands when it is at rest before the end time
  // and has not collapsed; one still moving has not stood, whatever it has moved so far.
  bool stood() const { return at_rest && !collapsed; }
  const char* verdict() const { return collapsed ? "collapses" : (at_rest ? "stands" : "does not stand (still moving)"); }
  double toe = 0;               // m, farthest soil particle + dx/2
  std::vector<std::array<double, 2>> surface;  // (x, height) of the final free surface
  double failure_area = 0;      // m^2/m, soil with plastic strain above kFailureStrain (current volume)
  double failure_x0_min = 0, failure_x0_max = 0, failure_y0_max = 0;  // its extent before the collapse
  std::vector<std::array<double, 3>> final_soil;  // x, y, accumulated plastic strain
  std::vector<Snapshot> snapshots;
  std::vector<std::string> effects;
  nlohmann::json effect_seconds;
};

// Accumulated equivalent plastic strain that marks "failed" soil: 5 %, far above the strain at first
// yield (sigma/E ~ 3.5 kPa / 1.5 MPa = 0.2 % at the base) and far below the flow's O(1) strains.
constexpr double kFailureStrain = 0.05;
constexpr double kCollapseMove = 0.0125;     // m, half a block height
constexpr double kCollapseAngleDeg = 15.0;   // deg: beyond the few degrees a standing wall settles by

Result run(const std::string& scene_path, const Inputs& inputs, const Options& options);

// The limit-equilibrium model of the same wall with the same inputs (the scene's regular wall:
// the geometry defaults of analysis::SegmentalWall are the scene's), n courses.
sph::analysis::SegmentalWall reference_wall(const Inputs& inputs, int courses = kCourses);

}  // namespace wall
