#include "scene/scene.hpp"

#include "core/count_limits.hpp"
#include "core/error.hpp"
#include "scene/cfl_override.hpp"
#include "scene/effect_catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <limits>
#include <set>
#include <optional>
#include <sstream>

namespace sph {

bool Scene::has_effect(std::string_view e) const {
  return std::find(effects.begin(), effects.end(), e) != effects.end();
}

int Scene::material_index(const std::string& n) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == n) return static_cast<int>(i);
  return -1;
}

Keys Scene::section(std::string_view name) const {
  Keys top(*root, file, "");
  auto k = top.table(name);
  if (!k) {
    std::string needers;
    for (const auto& [effect, entry] : effect_catalogue())
      if (has_effect(effect) && std::count(entry.sections.begin(), entry.sections.end(), name))
        needers += (needers.empty() ? "" : ", ") + effect;
    throw InputError(file + ": missing section [" + std::string(name) + "], needed by effect '" + needers +
                     "' (see data/scenes/README.md for its keys)");
  }
  return *k;
}

static constexpr double deg = std::numbers::pi / 180.0;

static Material parse_material(Keys& k) {
  Material m;
  m.name = k.text("name");
  m.density = k.number("density", "kg/m^3", Range::positive());
  m.young = k.number("young_modulus", "Pa", Range::positive());
  m.poisson = k.number("poisson_ratio", "-", {-1.0, 0.5, true, true});
  if (k.has("friction_angle")) {
    m.has_strength = true;
    m.friction_angle = k.number("friction_angle", "deg", {0.0, 90.0, false, true}) * deg;
    m.dilatancy_angle = k.number("dilatancy_angle", "deg", {0.0, m.friction_angle / deg}, 0.0) * deg;
    m.cohesion = k.number("cohesion", "Pa", Range::non_negative(), 0.0);
  } else {
    for (const char* key : {"dilatancy_angle", "cohesion"})
      if (k.has(key)) k.fail(key, "given without friction_angle (the Drucker-Prager strength needs it)");
  }
  k.finish();
  return m;
}

static bool inside(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  return p.x() >= lo.x() && p.y() >= lo.y() && p.x() <= hi.x() && p.y() <= hi.y();
}

// Two edges of a polygon that are not neighbours and meet (cross or touch): the lattice fill
// (inside or not by crossings) would then be a different region than the one drawn. Edge k runs from
// vertex k to vertex k + 1 (the last back to the first).
static std::optional<std::string> crossing_edges(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      const Vec2 a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
      const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
      const bool straddle = ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0);
      // Collinear edges straddle by the signs alone: they meet only if their extents overlap.
      const bool collinear = d1 == 0 && d2 == 0;
      const Vec2 lo = a.cwiseMin(b).cwiseMax(c.cwiseMin(d)), hi = a.cwiseMax(b).cwiseMin(c.cwiseMax(d));
      if (!straddle || (collinear && (lo.x() > hi.x() || lo.y() > hi.y()))) continue;
      std::ostringstream o;
      o << "edges " << i + 1 << " ((" << a.x() << ", " << a.y() << ") to (" << b.x() << ", " << b.y() << ")) and " << j + 1
        << " ((" << c.x() << ", " << c.y() << ") to (" << d.x() << ", " << d.y()
        << ")) cross: list the vertices in order around the outline, without self-intersection";
      return o.str();
    }
  return std::nullopt;
}

static std::vector<Vec2> rectangle_polygon(Keys& k) {
  const Vec2 lo = k.vec2("min", "m"), hi = k.vec2("max", "m");
  if (!(hi.x() > lo.x() && hi.y() > lo.y())) k.fail("max", "must exceed min in x and y (the rectangle is empty)");
  k.finish();
  return {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
}

// `particles`: the running total of lattice points the blocks' bounding boxes hold at this spacing
// (fill_soil visits exactly those), bounded before any is allocated.
static SoilBlock parse_soil(Keys& k, Scene& s, double& spacing, double& particles) {
  SoilBlock b;
  const std::string mat = k.text("material");
  b.material = s.material_index(mat);
  if (b.material < 0) k.fail("material", "names no [[materials]] entry: \"" + mat + "\"");
  const double dx = k.number("spacing", "m", Range::positive());
  if (spacing > 0 && std::abs(dx - spacing) > 1e-12 * spacing)
    k.fail("spacing", "differs from the first soil block's " + std::to_string(spacing) +
                          " m: all soil shares one lattice spacing (one smoothing length)");
  spacing = dx;
  if (auto r = k.table("rectangle")) b.polygon = rectangle_polygon(*r);
  if (k.has("polygon")) {
    if (!b.polygon.empty()) k.fail("polygon", "give either rectangle or polygon, not both");
    b.polygon = k.points("polygon", "m");
    if (b.polygon.size() < 3) k.fail("polygon", "needs at least 3 vertices");
    if (auto why = crossing_edges(b.polygon)) k.fail("polygon", *why);
  }
  if (b.polygon.empty()) throw InputError(k.where() + ": needs a rectangle = {min, max} or a polygon");
  for (const auto& p : b.polygon)
    if (!inside(p, s.domain_min, s.domain_max)) {
      std::ostringstream o;
      o << "vertex (" << p.x() << ", " << p.y() << ") m lies outside the domain [" << s.domain_min.x() << ", "
        << s.domain_max.x() << "] x [" << s.domain_min.y() << ", " << s.domain_max.y() << "] m";
      k.fail(k.has("polygon") ? "polygon" : "rectangle", o.str());
    }
  Vec2 lo = b.polygon[0], hi = b.polygon[0];
  for (const auto& p : b.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec2 far = (hi - s.domain_min) / dx;
  if (auto why = exceeds(dx, "m", far.maxCoeff(), count_limits().lattice,
                         "lattice spacings from domain.min (the lattice origin) to the block"))
    k.fail("spacing", *why);
  particles += (hi.x() - lo.x()) * (hi.y() - lo.y()) / (dx * dx);
  if (auto why = exceeds(dx, "m", particles, count_limits().particles,
                         "soil particles (all blocks' bounding boxes / spacing^2)"))
    k.fail("spacing", *why);
  b.initial_stress = k.text("initial_stress", {"zero", "k0"}, "zero");
  double top = b.polygon[0].y();
  for (const auto& p : b.polygon) top = std::max(top, p.y());
  b.surface_y = k.number("surface_y", "m", Range::any(), top);
  b.k0 = k.number("k0", "-", Range::positive(), -1.0);
  k.finish();
  return b;
}

static Wall parse_wall(Keys& k, std::size_t index) {
  Wall w;
  w.name = k.has("name") ? k.text("name") : "wall" + std::to_string(index);
  w.point = k.vec2("point", "m");
  const Vec2 n = k.vec2("normal", "-");
  if (n.norm() < 1e-12) k.fail("normal", "must be a non-zero vector pointing into the soil");
  w.normal = n.normalized();
  w.free_slip = k.text("type", {"fixed", "free_slip"}) == "free_slip";
  k.finish();
  return w;
}

Scene parse_scene(std::shared_ptr<toml::table> root, const std::string& file) {
  Scene s;
  s.file = file;
  s.root = root;
  Keys top(*root, file, "");
  s.name = top.has("name") ? top.text("name") : std::filesystem::path(file).stem().string();
  s.effects = top.texts("effects");
  {
    std::set<std::string> seen;
    for (const auto& e : s.effects) {
      if (!effect_catalogue().count(e)) {
        std::string allowed;
        for (const auto& [name, entry] : effect_catalogue()) allowed += (allowed.empty() ? "" : ", ") + name;
        top.fail("effects", "unknown effect \"" + e + "\"; known effects: " + allowed);
      }
      if (!seen.insert(e).second) top.fail("effects", "effect \"" + e + "\" is listed twice");
    }
  }

  if (!top.has("domain")) throw InputError(file + ": missing required table [domain] (keys min, max in m)");
  Keys domain = *top.table("domain");
  s.domain_min = domain.vec2("min", "m");
  s.domain_max = domain.vec2("max", "m");
  if (!(s.domain_max.x() > s.domain_min.x() && s.domain_max.y() > s.domain_min.y()))
    domain.fail("max", "must exceed domain.min in x and y");
  domain.finish();

  if (auto r = top.table("run")) {
    s.threads = r->integer("threads", {0, 1024}, 0);
    s.neighbour_skin = r->number("neighbour_skin", "-", {0.0, 1.0}, 0.1);
    s.stop_at_rest = r->boolean("stop_at_rest", false);
    if (s.stop_at_rest) {
      // (0, 1): a fraction of the peak; 1e-4 leaves velocities of 1 % of the peak's (KE ~ v^2).
      s.rest_fraction = r->number("rest_fraction", "-", {0.0, 1.0, true, true}, 1e-4);
      s.rest_after = r->number("rest_after", "s", Range::non_negative(), 0.0);
      // 0.02 s: an oscillation's kinetic energy dips below 1e-4 of its amplitude's for 0.02 / (2 pi f)
      // at each turning point, so a mode faster than ~0.2 Hz (and a bounce's apex) never reads as rest.
      s.rest_window = r->number("rest_window", "s", Range::non_negative(), 0.02);
    } else {
      for (const char* k : {"rest_fraction", "rest_after", "rest_window"})
        if (r->has(k)) r->fail(k, "is read only with run.stop_at_rest = true");
    }
    s.remove_escaped = r->boolean("remove_escaped", false);
    r->finish();
  }

  // With stop_at_rest the end time is only a cap: unlimited unless given, and [time] may be left out.
  if (!top.has("time")) {
    if (!s.stop_at_rest)
      throw InputError(file + ": missing required table [time] (key end in s; optional with run.stop_at_rest = true)");
    s.end_time = std::numeric_limits<double>::infinity();
  } else {
    Keys time = *top.table("time");
    s.end_time = s.stop_at_rest && !time.has("end") ? std::numeric_limits<double>::infinity()
                                                    : time.number("end", "s", Range::positive());
    s.cfl = time.number("cfl", "-", {0.0, 2.0, true, false}, 0.2);  // stable limit measured by stability_cfl_sweep
    s.fixed_dt = time.number("dt", "s", Range::positive(), 0.0);
    if (s.fixed_dt > 0 && std::isfinite(s.end_time))  // stop_at_rest without end: the rest test ends it
      if (auto why = exceeds(s.fixed_dt, "s", s.end_time / s.fixed_dt, count_limits().steps,
                             "time steps (time.end / time.dt)"))
        time.fail("dt", *why);
    time.finish();
  }
  if (cfl_override() > 0) s.cfl = cfl_override();

  if (auto out = top.table("output")) {
    s.output_every = out->number("every", "s", Range::non_negative(), 0.0);
    s.write_vtk = out->boolean("vtk", true);
    if (s.output_every > 0 && std::isfinite(s.end_time))
      if (auto why = exceeds(s.output_every, "s", s.end_time / s.output_every, count_limits().frames,
                             "frames (time.end / output.every)"))
        out->fail("every", *why);
    out->finish();
  }
  if (auto k = top.table("kernel")) {
    s.h_over_dx = k->number("h_over_dx", "-", {1.2, 1.5}, 1.3);  // 1.2-1.5: see data/scenes/README.md
    s.corrected_velocity_gradient = k->text("velocity_gradient", {"standard", "corrected"}, "standard") == "corrected";
    k->finish();
  }
  for (auto& mk : top.tables("materials")) {
    s.materials.push_back(parse_material(mk));
    if (std::count_if(s.materials.begin(), s.materials.end(),
                      [&](const Material& m) { return m.name == s.materials.back().name; }) > 1)
      mk.fail("name", "material \"" + s.materials.back().name + "\" is defined twice");
  }
  double soil_particles = 0;
  for (auto& sk : top.tables("soil")) s.soil.push_back(parse_soil(sk, s, s.soil_spacing, soil_particles));
  {
    std::size_t i = 0;
    for (auto& wk : top.tables("walls")) s.walls.push_back(parse_wall(wk, i++));
  }

  s.gravity = Vec2::Zero();
  if (s.has_effect("gravity")) {
    if (auto g = top.table("gravity")) {
      s.gravity = g->vec2("acceleration", "m/s^2", Vec2(0, -9.81));
      g->finish();
    } else {
      s.gravity = Vec2(0, -9.81);
    }
  }

  // Sections that belong to effects: accepted only when their effect is named.
  for (const auto& [effect, entry] : effect_catalogue())
    for (const auto& sec : entry.sections) {
      if (s.has_effect(effect)) top.accept(sec);
      else if (top.has(sec) && std::none_of(s.effects.begin(), s.effects.end(), [&](const std::string& e) {
                 const auto& secs = effect_catalogue().at(e).sections;
                 return std::count(secs.begin(), secs.end(), sec) > 0;
               }))
        top.fail(sec, "section [" + sec + "] belongs to effect '" + effect +
                          "', which the scene's effects list does not name");
    }
  top.finish();

  // Effects and scene content must agree: no soil loops without soil, no soil left without physics.
  const bool soil_effect = s.has_effect("soil.elastic") || s.has_effect("soil.drucker_prager");
  if (!s.soil.empty() && !soil_effect)
    throw InputError(file + ": [[soil]] blocks given, but effects names no soil model "
                            "(\"soil.elastic\" or \"soil.drucker_prager\")");
  if (soil_effect && s.soil.empty())
    throw InputError(file + ": a soil effect is named but the scene has no [[soil]] block");
  if (!s.walls.empty() && !s.has_effect("boundary.walls") && !s.soil.empty())
    throw InputError(file + ": [[walls]] given for the soil, but effects does not name \"boundary.walls\"");
  return s;
}

Scene parse_scene(std::string_view text, const std::string& file) {
  try {
    return parse_scene(std::make_shared<toml::table>(toml::parse(text, file)), file);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << file << ':' << e.source().begin.line << ':' << e.source().begin.column << ": malformed TOML: "
      << e.description();
    throw InputError(o.str());
  }
}

Scene load_scene(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": scene file not found");
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": not a regular file");
  try {
    return parse_scene(std::make_shared<toml::table>(toml::parse_file(path)), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << path << ':' << e.source().begin.line << ':' << e.source().begin.column << ": malformed TOML: "
      << e.description();
    throw InputError(o.str());
  }
}

}  // namespace sph
