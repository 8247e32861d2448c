#pragma once
// Plane geometry of a rigid block (sect. 2.2): mass properties of a convex polygon per unit
// thickness from its shape and density (not from its particles), and its boundary particles.
#include "core/particles.hpp"

#include <algorithm>
#include <vector>

namespace sph {

struct MassProperties {
  double area = 0;            // m^2 (per unit thickness: kg/m after * density)
  Vec2 centroid = Vec2::Zero();
  double polar_moment = 0;    // second moment of area about the centroid, m^4
};

// Shoelace formulas over the vertices in counter-clockwise order.
MassProperties mass_properties(const std::vector<Vec2>& polygon);
// True when the polygon is counter-clockwise, convex and without repeated vertices.
bool convex_ccw(const std::vector<Vec2>& polygon);
// Equi-spaced points on the outline: every vertex, and each edge of length L split into
// round(L / spacing) >= 1 equal parts, so corners always carry a particle and the spacing
// along each edge is within a factor (1 +- 1/(2n)) of the requested one.
std::vector<Vec2> outline_points(const std::vector<Vec2>& polygon, double spacing);
// The convex counter-clockwise polygon moved inward by d on every edge. Boundary particles sit on
// the outline inset by half their spacing: a particle stands for a surface layer one spacing thick,
// so two bodies touching along their true outlines have particle rows one contact reach apart,
// and a soil lattice (first row dx/2 from a surface) meets a block at the reach (dx + s)/2.
std::vector<Vec2> inset(const std::vector<Vec2>& polygon, double d);
// The shortest edge: a spacing above it cannot resolve the outline.
double shortest_edge(const std::vector<Vec2>& polygon);

// The nearest point of a convex counter-clockwise outline to q (same frame). distance is signed:
// positive outside, negative inside; normal is the outward unit normal there (q - point over the
// distance outside, where the nearest feature may be a vertex; the nearest edge's normal inside).
struct OutlinePoint {
  double distance = 0;
  Vec2 point = Vec2::Zero(), normal = Vec2::Zero();
};
OutlinePoint nearest_on_outline(const std::vector<Vec2>& polygon, const Vec2& q);
// The outline's axis-aligned bounding box (same frame), for skipping outline queries that cannot
// find a contact: most candidates of a contact come from the neighbour list's radius, far beyond
// the contact's reach.
struct OutlineBox {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  double size = 0;  // the largest |coordinate| of the box: the scale of the round-off below
};
OutlineBox outline_box(const std::vector<Vec2>& polygon);
// True only when q is farther than reach from every point of the box, hence of the outline, by a
// margin (1e-9 of the reach and the box's size) far above the round-off of either distance (a few
// 1e-16 of them): nearest_on_outline would then find a distance of at least reach as well, so a
// contact that skips the query where this holds computes the same overlaps, bit for bit.
// Inline: it runs for every candidate of every sub-step.
inline bool out_of_reach(const OutlineBox& box, const Vec2& q, double reach) {
  const double dx = std::max({box.lo.x() - q.x(), 0.0, q.x() - box.hi.x()});
  const double dy = std::max({box.lo.y() - q.y(), 0.0, q.y() - box.hi.y()});
  const double r = reach + 1e-9 * (reach + box.size);
  return dx * dx + dy * dy > r * r;
}
// The largest distance from a point of the outline to the nearest of the points (a body's
// boundary particles): a particle within r of the outline is within r + this of one of them.
double outline_cover(const std::vector<Vec2>& polygon, const std::vector<Vec2>& points);
// Depth of the overlap of two convex counter-clockwise polygons (same frame) by separating axes:
// the smallest overlap of their projections on every edge normal; <= 0 when they are apart.
double penetration_depth(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace sph
