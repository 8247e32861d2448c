#pragma once
// Scenes of rectangular rigid blocks on a fixed base without soil, written as TOML for the contact
// cases (flat_stop, block_stack, newmark_sliding_block): effects gravity, rigid_bodies,
// contact.block_wall (and contact.block_block when there are several blocks), friction, and
// forces.base_motion when the base shakes.
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace vv {

struct BlockMaterial {
  double density = 2701.3, young = 69e9, poisson = 0.33;  // the paper's aluminium blocks (sect. 3)
};

struct BlockSpec {
  double x0 = 0, y0 = 0, width = 0.032, height = 0.025;  // outline min corner and size, m
  double spacing = 0.0025;                                // boundary spacing, m
  double vx = 0;                                          // initial velocity, m/s
};

struct BlockScene {
  std::string model = "surface";  // [contact] model
  double damping_ratio = 0.5;     // contact dashpots: quasi-static rest (verification/sliding_block)
  double mu_block = 0.6, mu_base = 0.6;
  double end = 1;                 // s
  double base_spacing = 0.0025;   // m
  double base_min_x = -0.2, base_max_x = 1.0;
  BlockMaterial block, base;
  std::vector<BlockSpec> blocks;
  // An inclined base as rotated gravity (the base stays horizontal, so x is the downhill direction
  // along the plane): g = 9.81 (sin slope, -cos slope).
  double slope_deg = 0;
  std::string base_motion;        // the [base_motion] table's keys; empty: the base does not shake
  // The base body's prescribed motion keys (prescribed_acceleration, ...) instead of fixed = true:
  // the base itself moves (the cross-check of base_motion's frame); its contact is then block-block.
  std::string base_prescribed;

  std::string toml() const {
    std::ostringstream o;
    o.precision(17);
    auto material = [&](const char* name, const BlockMaterial& m) {
      o << "[[materials]]\nname = \"" << name << "\"\ndensity = " << m.density << "\nyoung_modulus = " << m.young
        << "\npoisson_ratio = " << m.poisson << "\n";
    };
    const double slope = slope_deg * std::numbers::pi / 180;
    const bool moving_base = !base_prescribed.empty();
    const double margin = moving_base ? 0.5 : 0.1;  // m; a shaken base drifts (v = A (1 - cos w t) / w >= 0)
    o << "effects = [\"gravity\", \"rigid_bodies\", " << (moving_base ? "" : "\"contact.block_wall\", ")
      << (blocks.size() > 1 || moving_base ? "\"contact.block_block\", " : "") << "\"friction\""
      << (base_motion.empty() ? "" : ", \"forces.base_motion\"") << "]\n"
      << "[domain]\nmin = [" << base_min_x - margin << ", -0.1]\nmax = [" << base_max_x + margin << ", 0.5]\n"
      << "[time]\nend = " << end << "\n[output]\nvtk = false\n[gravity]\nacceleration = ["
      << 9.81 * std::sin(slope) << ", " << -9.81 * std::cos(slope) << "]\n";
    if (!base_motion.empty()) o << "[base_motion]\n" << base_motion;
    material("block", block);
    material("base", base);
    o << "[contact]\ndamping_ratio = " << damping_ratio << "\nmodel = \"" << model << "\"\n"
      << "[friction]\npairs = [{a = \"block\", b = \"base\", mu = " << mu_base << "}"
      << (blocks.size() > 1 ? ", {a = \"block\", b = \"block\", mu = " + std::to_string(mu_block) + "}" : std::string())
      << "]\n[[bodies]]\nname = \"base\"\nmaterial = \"base\"\n" << (moving_base ? base_prescribed : "fixed = true\n")
      << "boundary_spacing = " << base_spacing
      << "\nrectangle = {min = [" << base_min_x << ", -0.02], max = [" << base_max_x << ", 0.0]}\n";
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const BlockSpec& b = blocks[k];
      o << "[[bodies]]\nname = \"block" << k + 1 << "\"\nmaterial = \"block\"\nboundary_spacing = " << b.spacing
        << "\nvelocity = [" << b.vx << ", 0.0]\nrectangle = {min = [" << b.x0 << ", " << b.y0 << "], max = ["
        << b.x0 + b.width << ", " << b.y0 + b.height << "]}\n";
    }
    return o.str();
  }
};

}  // namespace vv
