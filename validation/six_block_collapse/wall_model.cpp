#include "wall_model.hpp"

#include "core/error.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>

namespace wall {

namespace {

using sph::RigidBody;
using sph::State;

// The scene's regular wall (data/scenes/six_block_collapse.toml header), as the limit-equilibrium
// module describes it: course k (0 = bottom) spans x in [heel - setback k, heel + width - setback k],
// y in [height k, height (k + 1)].
const sph::analysis::SegmentalWall kWall{};
// The scene rewritten for a wall of n courses: blocks above n dropped, blocks up to n made as
// copies of the top one moved course by course, the soil's stepped polygon rebuilt to the top of
// course n.
void set_courses(toml::table& t, int n) {
  auto& bodies = *t["bodies"].as_array();
  toml::table top;
  toml::array kept;
  for (auto& b : bodies) {
    const std::string name = *(*b.as_table())["name"].value<std::string>();
    if (name == "block" + std::to_string(kCourses)) top = *b.as_table();
    if (name.rfind("block", 0) != 0) kept.push_back(*b.as_table());
  }
  for (int k = 0; k < n; ++k) {
    toml::table b = top;
    b.insert_or_assign("name", "block" + std::to_string(k + 1));
    const double x0 = kWall.heel_x - kWall.setback * k, y0 = kWall.block_height * k;
    b.insert_or_assign("rectangle", toml::table{{"min", toml::array{x0, y0}},
                                                {"max", toml::array{x0 + kWall.block_width, y0 + kWall.block_height}}});
    kept.push_back(b);
  }
  bodies = kept;
  toml::array poly;  // (not poly{toml::array{...}}: that would copy the inner array)
  poly.push_back(toml::array{0.0, 0.0});
  for (int k = 0; k < n; ++k) {
    const double x = kWall.heel_x - kWall.setback * k;
    poly.push_back(toml::array{x, kWall.block_height * k});
    poly.push_back(toml::array{x, kWall.block_height * (k + 1)});
  }
  poly.push_back(toml::array{0.0, kWall.block_height * n});
  auto& soil = *(*t["soil"].as_array()).get(0)->as_table();
  soil.insert_or_assign("polygon", poly);
  soil.insert_or_assign("surface_y", kWall.block_height * n);
}

// The scene with the uncertain inputs written in: the soil material (the first [[materials]]) and
// the three block friction coefficients of [friction] pairs.
std::shared_ptr<toml::table> scene_table(const std::string& path, const Inputs& in) {
  auto t = std::make_shared<toml::table>(toml::parse_file(path));
  auto* soil = (*t)["materials"].as_array()->get(0)->as_table();
  soil->insert_or_assign("friction_angle", in.friction_angle_deg);
  soil->insert_or_assign("density", in.unit_weight / kG);
  soil->insert_or_assign("young_modulus", in.young_modulus);
  const std::string soil_name = *(*soil)["name"].value<std::string>();
  int set = 0;
  for (auto& p : *(*t)["friction"]["pairs"].as_array()) {
    auto& q = *p.as_table();
    const std::string a = *q["a"].value<std::string>(), b = *q["b"].value<std::string>();
    const auto is = [&](const std::string& x, const std::string& y) { return (a == x && b == y) || (a == y && b == x); };
    double mu = NAN;
    if (is("block", "block")) mu = in.mu_block_block;
    else if (is("block", "base")) mu = in.mu_block_base;
    else if (is("block", soil_name)) mu = in.mu_block_soil;
    if (std::isnan(mu)) continue;
    q.insert_or_assign("mu", mu);
    if (in.kinetic_ratio != 1.0) q.insert_or_assign("mu_kinetic", in.kinetic_ratio * mu);
    ++set;
  }
  if (!std::isnan(in.stick_speed)) (*t)["friction"].as_table()->insert_or_assign("stick_speed", in.stick_speed);
  if (set != 3)
    throw sph::InputError(path + ": [friction] pairs must hold block-block, block-base and block-" + soil_name +
                          " (the wall case varies them); found " + std::to_string(set) + " of the three");
  return t;
}

// The body's outline is its physical outline (the solver insets the particle row, not the shape).
Block block_of(const State& s, std::size_t body) {
  const RigidBody& b = s.rigid.bodies[body];
  const double c = std::cos(b.angle), sn = std::sin(b.angle);
  Block k;
  k.com_x = b.com.x();
  k.com_y = b.com.y();
  k.angle_deg = b.angle * 180.0 / std::numbers::pi;
  k.front = -std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < 4; ++v) {
    const sph::Vec2& q = b.outline[v];
    const double lx = q.x(), ly = q.y();
    k.corners[v] = {b.com.x() + c * lx - sn * ly, b.com.y() + sn * lx + c * ly};
    k.front = std::max(k.front, k.corners[v][0]);
  }
  return k;
}

std::vector<Block> blocks_of(const State& s, const std::vector<std::size_t>& ids) {
  std::vector<Block> out;
  for (const std::size_t id : ids) out.push_back(block_of(s, id));
  return out;
}

}  // namespace

sph::analysis::SegmentalWall reference_wall(const Inputs& in, int courses) {
  sph::analysis::SegmentalWall w;
  w.courses = courses;
  w.phi = in.friction_angle_deg * std::numbers::pi / 180;
  w.soil_unit_weight = in.unit_weight;
  w.mu_block_block = in.mu_block_block;
  w.mu_block_base = in.mu_block_base;
  w.mu_block_soil = in.mu_block_soil;
  return w;
}

Result run(const std::string& scene_path, const Inputs& inputs, const Options& opt) {
  auto table = scene_table(scene_path, inputs);
  if (opt.end_time > 0) (*table)["time"].as_table()->insert_or_assign("end", opt.end_time);
  if (!opt.contact_model.empty()) (*table)["contact"].as_table()->insert_or_assign("model", opt.contact_model);
  if (!opt.base_motion.empty()) {
    table->insert_or_assign("base_motion", toml::parse(std::string_view(opt.base_motion), std::string_view("base_motion")));
    (*table)["effects"].as_array()->push_back("forces.base_motion");
  }
  const int courses = opt.courses > 0 ? opt.courses : kCourses;
  if (courses != kCourses) set_courses(*table, courses);
  if (opt.spacing_scale != 1) {  // a refined level: every spacing scaled, the geometry unchanged
    for (auto& soil : *(*table)["soil"].as_array()) {
      auto& t = *soil.as_table();
      t.insert_or_assign("spacing", *t["spacing"].value<double>() * opt.spacing_scale);
    }
    for (auto& body : *(*table)["bodies"].as_array()) {
      auto& t = *body.as_table();
      t.insert_or_assign("boundary_spacing", *t["boundary_spacing"].value<double>() * opt.spacing_scale);
    }
  }
  const sph::Scene scene = sph::parse_scene(table, scene_path);
  sph::Simulation sim(scene);
  const State& st = sim.state();
  Result r;
  r.dx = scene.soil_spacing;
  r.soil_particles = st.soil.size();
  r.boundary_particles = st.rigid.particles.size();
  // The six blocks: the bodies named block1 ... block6 (bottom course first), all held until the
  // same release time.
  std::vector<std::size_t> ids;
  for (int i = 1; i <= courses; ++i) {
    const std::string want = "block" + std::to_string(i);
    const auto it = std::find_if(st.rigid.bodies.begin(), st.rigid.bodies.end(), [&](const RigidBody& b) { return b.name == want; });
    if (it == st.rigid.bodies.end() || it->outline.size() != 4)
      throw sph::InputError(scene_path + ": needs a rectangular body named \"" + want + "\" (bottom course = block1)");
    ids.push_back(static_cast<std::size_t>(it - st.rigid.bodies.begin()));
  }
  r.t_release = st.rigid.bodies[ids[0]].release_time;
  if (!std::isfinite(r.t_release))
    throw sph::InputError(scene_path + ": block1 needs a release_time (the end of the geostatic phase)");
  r.initial = blocks_of(st, ids);
  double soil_mass = 0;
  for (double m : st.soil.m) soil_mass += m;
  const double energy_scale = soil_mass * kG * kWall.block_height * courses;  // M g H, H the soil's height

  std::ofstream ts;
  if (!opt.series_csv.empty()) {
    ts.open(opt.series_csv);
    ts << "t_after_release_s,kinetic_J_per_m";
    for (int i = 1; i <= courses; ++i) ts << ",front" << i << "_m,y" << i << "_m,angle" << i << "_deg";
    ts << '\n';
  }
  constexpr double kSampleEvery = 2e-3;  // s of the time series
  double next_sample = r.t_release;
  std::size_t next_snap = 0;
  bool released = false;
  sph::RunOptions ro;
  ro.out_dir = opt.vtk_dir;
  ro.progress = false;
  ro.probe = [&](const sph::Simulation& s) {
    const double t = s.state().t, ke = s.kinetic_energy();
    if (!released && t >= r.t_release) {
      released = true;
      r.ke_release_ratio = ke / energy_scale;
    }
    if (!released) return;
    r.ke_peak = std::max(r.ke_peak, ke);
    if (ts.is_open() && t >= next_sample) {
      next_sample += kSampleEvery;
      ts << t - r.t_release << ',' << ke;
      for (const Block& b : blocks_of(s.state(), ids)) ts << ',' << b.front << ',' << b.com_y << ',' << b.angle_deg;
      ts << '\n';
    }
    if (next_snap < opt.snapshot_after.size() && t - r.t_release >= opt.snapshot_after[next_snap]) {
      Snapshot sn;
      sn.t = t - r.t_release;
      for (std::size_t a = 0; a < s.state().soil.size(); ++a)
        sn.soil.push_back({s.state().soil.x[a].x(), s.state().soil.x[a].y(), s.state().soil.plastic_strain[a]});
      sn.blocks = blocks_of(s.state(), ids);
      r.snapshots.push_back(std::move(sn));
      ++next_snap;
    }
  };
  // At rest: at least 0.2 s after the release (the wall takes ~sqrt(2 H / g) = 0.17 s to fall its
  // height) and the kinetic energy of soil and blocks below 1e-4 of its peak since the release.
  ro.stop_when = [&](const sph::Simulation& s) {
    r.at_rest = released && s.state().t > r.t_release + 0.2 && s.kinetic_energy() < 1e-4 * r.ke_peak;
    return r.at_rest && opt.stop_at_rest;
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    sim.run(ro);
    r.completed = true;
  } catch (const sph::RunAborted& e) {
    r.diagnosis = e.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.steps = st.step;
  r.t_end = st.t;
  r.final = blocks_of(st, ids);
  for (int i = 1; i < courses; ++i)
    if (r.final[static_cast<std::size_t>(i)].front > r.final[static_cast<std::size_t>(r.farthest)].front) r.farthest = i;
  for (std::size_t i = 0; i < r.final.size(); ++i) {
    r.largest_move = std::max(r.largest_move, std::hypot(r.final[i].com_x - r.initial[i].com_x, r.final[i].com_y - r.initial[i].com_y));
    r.largest_turn_deg = std::max(r.largest_turn_deg, std::abs(r.final[i].angle_deg - r.initial[i].angle_deg));
  }
  r.collapsed = r.largest_move > kCollapseMove || r.largest_turn_deg > kCollapseAngleDeg;

  // Soil: toe, free surface (highest particle + dx/2 in columns 2 dx wide), failure zone.
  const double dx = r.dx, w = 2 * dx;
  r.toe = 0;
  r.failure_x0_min = std::numeric_limits<double>::infinity();
  r.failure_x0_max = r.failure_y0_max = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < st.soil.size(); ++a) {
    r.final_soil.push_back({st.soil.x[a].x(), st.soil.x[a].y(), st.soil.plastic_strain[a]});
    r.toe = std::max(r.toe, st.soil.x[a].x() + 0.5 * dx);
    if (st.soil.plastic_strain[a] > kFailureStrain) {
      r.failure_area += st.soil.m[a] / st.soil.rho[a];
      r.failure_x0_min = std::min(r.failure_x0_min, st.soil.x0[a].x());
      r.failure_x0_max = std::max(r.failure_x0_max, st.soil.x0[a].x());
      r.failure_y0_max = std::max(r.failure_y0_max, st.soil.x0[a].y());
    }
  }
  const auto nb = static_cast<std::size_t>(std::ceil(r.toe / w));
  std::vector<double> top(nb, 0.0);
  for (std::size_t a = 0; a < st.soil.size(); ++a) {
    const auto b = std::min(nb - 1, static_cast<std::size_t>(std::max(0.0, st.soil.x[a].x()) / w));
    top[b] = std::max(top[b], st.soil.x[a].y() + 0.5 * dx);
  }
  for (std::size_t b = 0; b < nb; ++b) r.surface.push_back({(static_cast<double>(b) + 0.5) * w, top[b]});
  r.effects = sim.effect_names();
  r.effect_seconds = sim.effect_seconds();
  return r;
}

}  // namespace wall
