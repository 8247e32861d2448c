#include "body/body_spec.hpp"

#include "core/count_limits.hpp"
#include "core/error.hpp"
#include "body/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace sph {

static constexpr double deg = std::numbers::pi / 180.0;

// rectangle = {centre = [x, y], width, height, angle} or {min = [x, y], max = [x, y], angle}.
static void read_rectangle(Keys& r, BodySpec& b) {
  double w = 0, h = 0;
  if (r.has("centre")) {
    b.centroid = r.vec2("centre", "m");
    w = r.number("width", "m", Range::positive());
    h = r.number("height", "m", Range::positive());
  } else {
    const Vec2 lo = r.vec2("min", "m"), hi = r.vec2("max", "m");
    if (!(hi.x() > lo.x() && hi.y() > lo.y()))
      r.fail("max", "must exceed min in x and y (a block needs a positive width and height)");
    b.centroid = 0.5 * (lo + hi);
    w = hi.x() - lo.x();
    h = hi.y() - lo.y();
  }
  b.angle = r.number("angle", "deg", Range::any(), 0.0) * deg;
  r.finish();
  b.outline = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
}

static void read_polygon(Keys& k, BodySpec& b) {
  std::vector<Vec2> p = k.points("polygon", "m");
  if (p.size() >= 3 && mass_properties(p).area < 0) std::reverse(p.begin(), p.end());
  if (!convex_ccw(p))
    k.fail("polygon", "must list at least 3 distinct vertices of a convex polygon with non-zero area, in order");
  b.centroid = mass_properties(p).centroid;
  for (auto& q : p) q -= b.centroid;
  b.outline = p;
}

static void read_disc(Keys& d, BodySpec& b) {
  b.centroid = d.vec2("centre", "m");
  b.disc_diameter = d.number("diameter", "m", Range::positive());
  d.finish();
  constexpr int n = 24;  // outline for the VTK picture only: the mass properties are exact
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    b.outline.push_back(0.5 * b.disc_diameter * Vec2(std::cos(a), std::sin(a)));
  }
}

std::vector<BodySpec> read_bodies(const Scene& scene) {
  Keys top(*scene.root, scene.file, "");
  std::vector<BodySpec> out;
  double particles = 0;  // boundary particles of all bodies, bounded before rigid_bodies.cpp places them
  for (Keys& k : top.tables("bodies")) {
    BodySpec b;
    b.where = k.where();
    b.name = k.has("name") ? k.text("name") : "body" + std::to_string(out.size());
    for (const auto& o : out)
      if (o.name == b.name) k.fail("name", "body \"" + b.name + "\" is defined twice");
    const std::string mat = k.text("material");
    b.material = scene.material_index(mat);
    if (b.material < 0) k.fail("material", "names no [[materials]] entry: \"" + mat + "\"");
    const int shapes = int(k.has("rectangle")) + int(k.has("polygon")) + int(k.has("disc"));
    if (shapes != 1)
      throw InputError(k.where() + ": give exactly one shape: rectangle = {...}, polygon = [[x, y], ...] or disc = {...}");
    if (auto r = k.table("rectangle")) read_rectangle(*r, b);
    if (k.has("polygon")) read_polygon(k, b);
    if (auto d = k.table("disc")) read_disc(*d, b);
    if (b.disc_diameter > 0) {
      if (k.has("boundary_spacing"))
        k.fail("boundary_spacing", "is not used by a disc (its one contact particle has the disc's diameter)");
      b.spacing = b.disc_diameter;
    } else {
      b.spacing = k.number("boundary_spacing", "m", Range::positive());
      // Particles sit on the outline inset by s/2 (geometry.hpp); an edge shorter than 2 s would
      // leave the inset outline with an edge under one spacing, its two rows on top of each other.
      const double edge = shortest_edge(b.outline);
      if (b.spacing > 0.5 * edge) {
        std::ostringstream o;
        o << "value " << b.spacing << " m is larger than half the block's shortest side " << edge
          << " m: the outline (inset by half a spacing) cannot be resolved; use boundary_spacing <= "
          << 0.5 * edge << " m";
        k.fail("boundary_spacing", o.str());
      }
      // outline_points: lround(edge / s) per edge, at least one.
      for (std::size_t i = 0; i < b.outline.size(); ++i)
        particles += 1.0 + (b.outline[(i + 1) % b.outline.size()] - b.outline[i]).norm() / b.spacing;
      if (auto why = exceeds(b.spacing, "m", particles, count_limits().particles,
                             "boundary particles (all bodies' perimeters / boundary_spacing)"))
        k.fail("boundary_spacing", *why);
    }
    b.wall = k.boolean("fixed", false);
    if (k.has("release_time")) {
      if (b.wall) k.fail("release_time", "given for a fixed body: a wall is never released (drop fixed = true)");
      b.release_time = k.number("release_time", "s", Range::non_negative());
    }
    b.velocity = k.vec2("velocity", "m/s", Vec2::Zero());
    b.angular_velocity = k.number("angular_velocity", "rad/s", Range::any(), 0.0);
    if ((b.wall || b.release_time >= 0) && (b.velocity.norm() > 0 || b.angular_velocity != 0))
      k.fail(k.has("velocity") ? "velocity" : "angular_velocity",
             "a fixed or held body (fixed = true or release_time) starts at rest");
    const bool shaking = k.has("prescribed_acceleration");
    if (k.has("prescribed_velocity") || shaking) {
      const char* key = shaking ? "prescribed_acceleration" : "prescribed_velocity";
      if (shaking && k.has("prescribed_velocity"))
        k.fail("prescribed_acceleration", "given with prescribed_velocity: a body has one prescribed motion");
      if (b.wall) k.fail(key, "given for a fixed body: a wall never moves (drop fixed = true)");
      if (b.release_time >= 0)
        k.fail(key, "given with release_time: a prescribed body's motion is set, not released "
                    "(use prescribed_from for the time it starts)");
      if (k.has("velocity") || k.has("angular_velocity"))
        k.fail(k.has("velocity") ? "velocity" : "angular_velocity",
               "given with a prescribed motion: a prescribed body starts at rest and then moves as prescribed");
      b.prescribed = true;
      b.motion.from = k.number("prescribed_from", "s", Range::non_negative(), 0.0);
      if (shaking) {
        if (k.has("prescribed_ramp")) k.fail("prescribed_ramp", "given with prescribed_acceleration (a shaking starts from rest)");
        b.motion.acceleration = k.vec2("prescribed_acceleration", "m/s^2");
        b.motion.frequency = k.number("prescribed_frequency", "Hz", Range::positive());
        if (!k.has("prescribed_cycles"))
          k.fail("prescribed_cycles", "required with prescribed_acceleration: whole cycles, >= 1");
        b.motion.cycles = k.integer("prescribed_cycles", {1, 1000000}, 1);
      } else {
        for (const char* other : {"prescribed_frequency", "prescribed_cycles"})
          if (k.has(other)) k.fail(other, "given without prescribed_acceleration");
        b.motion.velocity = k.vec2("prescribed_velocity", "m/s");
        b.motion.ramp = k.number("prescribed_ramp", "s", Range::non_negative(), 0.0);
      }
    } else {
      for (const char* key : {"prescribed_from", "prescribed_ramp", "prescribed_frequency", "prescribed_cycles"})
        if (k.has(key)) k.fail(key, "given without prescribed_velocity or prescribed_acceleration");
    }
    k.finish();
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace sph
