#pragma once
// Everything that evolves in a run. Soil arrays stay empty when the scene has no soil; bodies stay
// empty when it names no rigid_bodies effect.
#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/kernel_pairs.hpp"
#include "body/rigid_body.hpp"

#include <limits>
#include <optional>

namespace sph {

struct State {
  double t = 0, dt = 0;
  std::size_t step = 0;
  SoilParticles soil;
  GhostParticles ghosts;
  RigidBodies rigid;
  std::optional<CubicSpline> kernel;  // set when the scene has soil

  // Neighbour search over soil [0, ns), boundary particles [ns, ns + nb) and ghosts after them;
  // lists exist for soil and boundary particles (the query points). The list may be padded by a
  // Verlet skin and kept for several steps (run/simulation.cpp): users test distances themselves.
  std::vector<Vec2> points;
  NeighbourList neighbours;
  KernelPairs pairs;               // SPH pairs within the support at this step's positions
  bool rebuild_neighbours = true;  // set before Effect::prepare: the list is rebuilt this step
  double neighbour_skin = 0;       // padding (m) of the list in use: image layers must reach support + skin

  std::size_t boundary_offset() const { return soil.size(); }
  std::size_t ghost_offset() const { return soil.size() + rigid.particles.size(); }
  void gather_points();
  // Builds the list over the current points and refreshes the kernel pairs.
  void build_neighbours(double cutoff);
  // The kernel pairs of the current positions from the current list.
  void refresh_kernel_pairs();

  // The two closest soil particles in the neighbour list (the clumping measure of the stability
  // cases); distance infinite when no soil particle has a soil neighbour.
  struct Pair {
    double distance = std::numeric_limits<double>::infinity();
    std::size_t a = 0, b = 0;
  };
  Pair closest_soil_pair() const;
};

}  // namespace sph
