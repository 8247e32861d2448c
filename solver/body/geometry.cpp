#include "body/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

static double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

MassProperties mass_properties(const std::vector<Vec2>& p) {
  // Area, first and second moments from the triangle fan about the origin (shoelace); the polar
  // moment about the origin is moved to the centroid by the parallel-axis theorem.
  double a2 = 0, jo = 0;
  Vec2 c = Vec2::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& u = p[k];
    const Vec2& w = p[(k + 1) % p.size()];
    const double cr = cross(u, w);
    a2 += cr;
    c += cr * (u + w);
    jo += cr * (u.squaredNorm() + u.dot(w) + w.squaredNorm());
  }
  MassProperties m;
  m.area = 0.5 * a2;
  m.centroid = c / (3.0 * a2);
  m.polar_moment = jo / 12.0 - m.area * m.centroid.squaredNorm();
  return m;
}

bool convex_ccw(const std::vector<Vec2>& p) {
  if (p.size() < 3) return false;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& a = p[k];
    const Vec2& b = p[(k + 1) % p.size()];
    const Vec2& c = p[(k + 2) % p.size()];
    if ((b - a).norm() == 0.0 || cross(b - a, c - b) <= 0.0) return false;
  }
  return true;
}

std::vector<Vec2> outline_points(const std::vector<Vec2>& p, double spacing) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& a = p[k];
    const Vec2& b = p[(k + 1) % p.size()];
    const int n = std::max(1, static_cast<int>(std::lround((b - a).norm() / spacing)));
    for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  return out;
}

std::vector<Vec2> inset(const std::vector<Vec2>& p, double d) {
  // Each edge's line moves by d along its inward (left, for counter-clockwise) normal; the new
  // vertices are where consecutive moved lines meet.
  const std::size_t n = p.size();
  std::vector<Vec2> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = p[(k + n - 1) % n];
    const Vec2& b = p[k];
    const Vec2& c = p[(k + 1) % n];
    const Vec2 e1 = (b - a).normalized(), e2 = (c - b).normalized();
    const Vec2 n1(-e1.y(), e1.x()), n2(-e2.y(), e2.x());
    // b + d n1 + s e1 = b + d n2 + u e2  ->  solve for s along the first moved line.
    const double den = cross(e1, e2);
    const double s1 = cross(d * (n2 - n1), e2) / den;
    out[k] = b + d * n1 + s1 * e1;
  }
  return out;
}

double shortest_edge(const std::vector<Vec2>& p) {
  double s = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < p.size(); ++k) s = std::min(s, (p[(k + 1) % p.size()] - p[k]).norm());
  return s;
}

OutlinePoint nearest_on_outline(const std::vector<Vec2>& p, const Vec2& q) {
  const std::size_t n = p.size();
  OutlinePoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t edge = 0;
  bool inside = true;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = p[k];
    const Vec2 e = p[(k + 1) % n] - a, r = q - a;
    if (cross(e, r) <= 0.0) inside = false;  // on or right of a counter-clockwise edge: outside
    const double t = std::clamp(r.dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Vec2 c = a + t * e;
    if (const double d2 = (q - c).squaredNorm(); d2 < best_d2) {
      best_d2 = d2;
      best.point = c;
      edge = k;
    }
  }
  // The normal of the nearest edge only: normalising every closer edge on the way costs a square
  // root each and gives the same bits for the one kept.
  const Vec2 e = p[(edge + 1) % n] - p[edge];
  best.normal = Vec2(e.y(), -e.x()).normalized();  // outward for counter-clockwise
  const double d = std::sqrt(best_d2);
  if (inside) {
    best.distance = -d;
  } else {
    best.distance = d;
    if (d > 0) best.normal = (q - best.point) / d;  // a vertex's normal where the nearest feature is one
  }
  return best;
}

OutlineBox outline_box(const std::vector<Vec2>& p) {
  OutlineBox b;
  b.lo = b.hi = p.front();
  for (const auto& v : p) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  b.size = std::max(b.lo.cwiseAbs().maxCoeff(), b.hi.cwiseAbs().maxCoeff());
  return b;
}

double outline_cover(const std::vector<Vec2>& p, const std::vector<Vec2>& points) {
  // Sampled finely enough (64 points an edge) that the maximum is found to well under 1 % of a
  // spacing for the edges a body's spacing can resolve; vertices are sampled exactly.
  double worst = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& a = p[k];
    const Vec2 e = p[(k + 1) % p.size()] - a;
    for (int i = 0; i < 64; ++i) {
      const Vec2 x = a + e * (i / 64.0);
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& y : points) nearest = std::min(nearest, (x - y).norm());
      worst = std::max(worst, nearest);
    }
  }
  return worst;
}

double penetration_depth(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double depth = std::numeric_limits<double>::infinity();
  for (const auto* poly : {&a, &b})
    for (std::size_t k = 0; k < poly->size(); ++k) {
      const Vec2 e = (*poly)[(k + 1) % poly->size()] - (*poly)[k];
      const Vec2 axis = Vec2(e.y(), -e.x()).normalized();
      double alo = std::numeric_limits<double>::infinity(), ahi = -alo, blo = alo, bhi = -alo;
      for (const auto& x : a) alo = std::min(alo, x.dot(axis)), ahi = std::max(ahi, x.dot(axis));
      for (const auto& x : b) blo = std::min(blo, x.dot(axis)), bhi = std::max(bhi, x.dot(axis));
      depth = std::min(depth, std::min(ahi, bhi) - std::max(alo, blo));
    }
  return depth;
}

}  // namespace sph
