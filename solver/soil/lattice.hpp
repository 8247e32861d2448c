#pragma once
// Fills the scene's soil blocks with particles on a square lattice (cell-centred, spacing dx) and
// sets mass, density and the initial stress (zero, or geostatic with K0).
#include "state/state.hpp"
#include "scene/scene.hpp"

namespace sph {

bool point_in_polygon(const Vec2& p, const std::vector<Vec2>& polygon);
void fill_soil(const Scene& scene, SoilParticles& soil);

}  // namespace sph
