// Stability cases with rigid blocks, contact and tension (README.md here):
//   stiff_stack          six aluminium blocks (69 GPa) on a fixed base against a fixed stopper, 1 s at rest
//   fast_impact          an aluminium block hits a Drucker-Prager soil layer at 4 m/s
//   tensile_instability  a free elastic plate stretched by its initial velocity, artificial stress off / on
// Geometry, bounds and their reasons: README.md here.
#include "../common/run_status.hpp"
#include "core/error.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

using namespace sph;

namespace {

// Depth of point p inside a body's outline (> 0 inside, < 0 outside: minus the distance to the
// nearest edge line); the outline is convex, relative to the com in the body frame, either orientation.
double depth_inside(const RigidBody& b, const Vec2& p) {
  const double c = std::cos(b.angle), s = std::sin(b.angle);
  const Vec2 d = p - b.com, q(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const auto& o = b.outline;
  double area2 = 0;
  for (std::size_t i = 0; i < o.size(); ++i) {
    const Vec2& u = o[i];
    const Vec2& w = o[(i + 1) % o.size()];
    area2 += u.x() * w.y() - u.y() * w.x();
  }
  const double orient = area2 > 0 ? 1.0 : -1.0;  // +1: counter-clockwise, interior on the left
  double depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < o.size(); ++i) {
    const Vec2 e = o[(i + 1) % o.size()] - o[i];
    const Vec2 r = q - o[i];
    depth = std::min(depth, orient * (e.x() * r.y() - e.y() * r.x()) / e.norm());
  }
  return depth;
}

std::string write_scene(CaseResults& res, const std::string& text) {
  std::ofstream(res.file("scene.toml")) << text;  // the exact scene, to rerun with ./vv run
  return text;
}

// ---- a. stiff-contact stack ---------------------------------------------------------------------
// The paper's wall (sect. 3): blocks 3.2 x 2.5 cm, each course overlapping the one below by 1.9 cm,
// i.e. shifted 1.3 cm. Without soil that battered stack is not self-supporting (the top two blocks'
// centre lies 1.95 cm from the centre of the block below, beyond its 1.6 cm half-width), so here it
// leans forward (+x) onto the stopper, whose face follows the batter and holds every block at its
// front-bottom corner: the role the backfill plays in the paper, without soil.
constexpr double kBw = 0.032, kBh = 0.025, kShift = 0.032 - 0.019, kS = 0.0025;  // m; kS boundary spacing
constexpr double kRhoAl = 26.5e3 / 9.81, kEAl = 69e9, kNuAl = 0.33;

std::string stack_scene(double end, double sp) {
  // Consecutive outlines touch: the particle rows, half a spacing inside them, are then the contact
  // reach (sp + sp)/2 apart, so contacts start unloaded.
  std::ostringstream o;
  o.precision(17);
  o << "name = \"stiff_stack\"\n"
    << "effects = [\"gravity\", \"rigid_bodies\", \"contact.block_block\", \"contact.block_wall\", \"friction\"]\n"
    << "[domain]\nmin = [-0.1, -0.1]\nmax = [0.3, 0.3]\n[time]\nend = " << end << "\n[output]\nvtk = false\n"
    << "[[materials]]\nname = \"aluminium\"\ndensity = " << kRhoAl << "\nyoung_modulus = " << kEAl
    << "\npoisson_ratio = " << kNuAl << "\n"
    << "[[materials]]\nname = \"base\"\ndensity = " << kRhoAl << "\nyoung_modulus = " << kEAl
    << "\npoisson_ratio = " << kNuAl << "\n"
    // 0.5: quasi-static rest (as the sliding block); mu 0.6 for aluminium on aluminium.
    << "[contact]\ndamping_ratio = 0.5\n"
    << "[friction]\npairs = [{a = \"aluminium\", b = \"aluminium\", mu = 0.6}, {a = \"aluminium\", b = \"base\", mu = 0.6}]\n"
    << "[[bodies]]\nname = \"base\"\nmaterial = \"base\"\nfixed = true\nboundary_spacing = " << sp
    << "\nrectangle = {min = [-0.05, -0.01], max = [0.2, 0.0]}\n";
  for (int k = 0; k < 6; ++k) {
    const double x0 = k * kShift, y0 = k * kBh;
    o << "[[bodies]]\nname = \"block" << k + 1 << "\"\nmaterial = \"aluminium\"\nboundary_spacing = " << sp
      << "\nrectangle = {min = [" << x0 << ", " << y0 << "], max = [" << x0 + kBw << ", " << y0 + kBh << "]}\n";
  }
  // Stopper face: the line through the blocks' front-bottom corners (outlines touching); a convex
  // quadrilateral from that face 2 cm into +x, from the base to above the top.
  const double slope = kShift / kBh;  // dx/dy of the corner line
  const Vec2 t = Vec2(slope, 1.0).normalized();
  const Vec2 p0(kBw, 0.0);  // the face at y = 0 (on the base)
  const double ytop = 6 * kBh + sp;
  const Vec2 p1 = p0 + ytop / t.y() * t;
  o << "[[bodies]]\nname = \"stopper\"\nmaterial = \"base\"\nfixed = true\nboundary_spacing = " << sp
    << "\npolygon = [[" << p0.x() << ", " << p0.y() << "], [" << p0.x() + 0.02 << ", " << p0.y() << "], ["
    << p1.x() + 0.02 << ", " << p1.y() << "], [" << p1.x() << ", " << p1.y() << "]]\n";
  return o.str();
}

void stiff_stack(CaseResults& res, bool full) {
  // Boundary spacing: the paper's half soil spacing, 2.5 mm (at 5 mm the corners slip down the
  // stopper face and the stack falls, README). dt is 0.55 us, so the full tier's 1 s of rest is
  // 2e6 steps (~5 min); the quick tier judges 0.2 s of rest with the same bounds.
  const double sp = kS;
  const double settle = 0.1, rest = full ? 1.0 : 0.2;  // s: settling into the particle valleys, then the rest judged
  Simulation sim(parse_scene(write_scene(res, stack_scene(settle + rest, sp)), "stiff_stack"));
  const auto& bodies = sim.state().rigid.bodies;
  double weight = 0;  // N/m, of the six blocks
  for (const auto& b : bodies)
    if (!b.fixed) weight += b.mass * 9.81;
  const double half_diag = 0.5 * std::hypot(kBw, kBh);
  // Displacement of a block from a reference pose: com plus the farthest corner's share of the rotation.
  auto pose_drift = [&](const std::vector<Vec2>& com, const std::vector<double>& ang) {
    double d = 0;
    for (std::size_t k = 0; k < bodies.size(); ++k)
      if (!bodies[k].fixed)
        d = std::max(d, (bodies[k].com - com[k]).norm() + half_diag * std::abs(bodies[k].angle - ang[k]));
    return d;
  };
  std::vector<Vec2> com0, com1;
  std::vector<double> ang0, ang1;
  for (const auto& b : bodies) {
    com0.push_back(b.com);
    ang0.push_back(b.angle);
  }
  double settle_drift = 0, ke_settle = 0, drift = 0, ke_max = 0;
  std::ofstream csv(res.file("stack.csv"));
  csv << "t,drift_from_start_m,kinetic_J_per_m\n";
  RunOptions opt;
  opt.probe = [&](const Simulation& s) {
    const double t = s.state().t, d0 = pose_drift(com0, ang0);
    if (t <= settle) {
      settle_drift = std::max(settle_drift, d0);
      ke_settle = std::max(ke_settle, s.kinetic_energy());
    } else {
      if (com1.empty())
        for (const auto& b : bodies) {
          com1.push_back(b.com);
          ang1.push_back(b.angle);
        }
      drift = std::max(drift, pose_drift(com1, ang1));
      ke_max = std::max(ke_max, s.kinetic_energy());
    }
    if (s.state().step % 2000 == 0) csv << t << ',' << d0 << ',' << s.kinetic_energy() << '\n';
  };
  const std::string status = vv::run_status(sim, opt);
  csv.close();
  res.series("stack", res.file("stack.csv"));
  std::printf("  stack (spacing %.4f m): %s, t = %.4f s, %zu steps; settling %.3e m (KE %.3e J/m); drift over the "
              "rest %.3e m, KE max %.3e J/m\n", sp, status.c_str(), sim.state().t, sim.state().step, settle_drift,
              ke_settle, drift, ke_max);
  const double bound = 1e-4;
  res.add({"run completed without a guard trip", status == "completed" ? 1.0 : 0.0, 1.0, 0, "-", "guard contract",
           Check::absolute});
  // Settling: the blocks start with unloaded contacts and sink into the valleys between the other
  // body's boundary particles. A particle between two at spacing sp sinks at most
  // sp (1 - sqrt(3)/2) (reach sp) below an aligned one; six courses and the stopper face add up to at
  // most 7 such valleys, plus the Hertz overlaps (~1e-7 m each, README).
  const double valley = 7 * sp * (1 - std::sqrt(3.0) / 2);
  res.add({"settling displacement, first 0.1 s", settle_drift, 0.0, valley, "m", "7 particle valleys, derived",
           Check::at_most});
  // 1e-4 m after settling: the Hertz overlaps under the stack's weight are ~1e-7 m, so a block can
  // reach 1e-4 m (2-4 % of the boundary spacing, 0.3 % of the block width) only by sliding, rocking
  // or being pumped by the stiff contacts - the failure looked for - yet far below a visible move.
  res.add({"max block drift at rest after settling (com + rotation x half-diagonal)", drift, 0.0, bound, "m",
           "derived bound", Check::at_most});
  // Energy: at rest no kinetic energy can exceed what gravity releases if every block sank by the
  // drift bound, W x 1e-4 m; more means the contacts pump energy into the stack.
  res.add({"max kinetic energy at rest after settling", ke_max, 0.0, weight * bound, "J/m", "W x drift bound",
           Check::at_most});
  res.add({"max kinetic energy while settling", ke_settle, NAN, 0, "J/m", "", Check::info});
  res.add({"boundary spacing", sp, NAN, 0, "m", "", Check::info});
  res.add({"time at rest judged", rest, NAN, 0, "s", "", Check::info});
  res.add({"steps", static_cast<double>(sim.state().step), NAN, 0, "-", "", Check::info});
  res.add({"time step", sim.state().dt, NAN, 0, "s", "", Check::info});
  res.effects(sim.effect_names(), sim.effect_seconds());
  res.extra()["hazard"] = "stiff (69 GPa) block contacts at rest blow up, chatter or pump energy into the stack";
  res.extra()["bound"] = "after 0.1 s settling, 1 s (full; 0.2 s quick) at rest: no guard trip, drift < 1e-4 m, kinetic energy < W x 1e-4 m";
  res.extra()["status"] = status;
}

// ---- b. fast impact -----------------------------------------------------------------------------
constexpr double kDxSoil = 0.005, kImpactV = 4.0;

std::string impact_scene() {
  // Particle rows sit half a spacing inside the outline (soil: the lattice's first row dx/2 below
  // the surface y = 0.1), so the block's outline starts 1 mm above the soil surface.
  const double ytop = 0.1, yc = ytop + 0.5 * kBh + 0.001;
  std::ostringstream o;
  o.precision(17);
  o << "name = \"fast_impact\"\n"
    << "effects = [\"gravity\", \"soil.drucker_prager\", \"boundary.walls\", \"stabilisation.artificial_viscosity\", "
       "\"rigid_bodies\", \"contact.soil_block\", \"friction\"]\n"
    << "[domain]\nmin = [-0.05, -0.05]\nmax = [0.35, 0.4]\n[time]\nend = 0.1\n[output]\nvtk = false\n"
    // Aluminium-rod model ground of the paper (23 kN/m3); E and phi typical of Bui et al. (2008).
    << "[[materials]]\nname = \"soil\"\ndensity = " << 23e3 / 9.81
    << "\nyoung_modulus = 5.84e6\npoisson_ratio = 0.3\nfriction_angle = 21.9\n"
    << "[[materials]]\nname = \"aluminium\"\ndensity = " << kRhoAl << "\nyoung_modulus = " << kEAl
    << "\npoisson_ratio = " << kNuAl << "\n"
    << "[artificial_viscosity]\nalpha = 1.0\nbeta = 0.0\n"  // 1.0 for impacts (data/scenes/README.md)
    << "[contact]\ndamping_ratio = 0.5\n"
    << "[friction]\npairs = [{a = \"soil\", b = \"aluminium\", mu = 0.4}]\n"
    << "[[soil]]\nmaterial = \"soil\"\nspacing = " << kDxSoil
    << "\nrectangle = {min = [0.0, 0.0], max = [0.3, " << ytop << "]}\ninitial_stress = \"k0\"\n"
    << "[[walls]]\nname = \"bottom\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\ntype = \"fixed\"\n"
    << "[[walls]]\nname = \"left\"\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\ntype = \"free_slip\"\n"
    << "[[walls]]\nname = \"right\"\npoint = [0.3, 0.0]\nnormal = [-1.0, 0.0]\ntype = \"free_slip\"\n"
    << "[[bodies]]\nname = \"block\"\nmaterial = \"aluminium\"\nboundary_spacing = " << kS
    << "\nrectangle = {centre = [0.15, " << yc << "], width = " << kBw << ", height = " << kBh << "}\n"
    << "velocity = [0.0, " << -kImpactV << "]\n";
  return o.str();
}

void fast_impact(CaseResults& res, bool) {
  Simulation sim(parse_scene(write_scene(res, impact_scene()), "fast_impact"));
  const RigidBody& b = sim.state().rigid.bodies[0];
  const double y0 = b.com.y();
  double worst_depth = -std::numeric_limits<double>::infinity(), t_worst = 0, sink = 0, v_min = 0;
  std::size_t inside_steps = 0;
  bool finite = true;
  std::ofstream csv(res.file("impact.csv"));
  csv << "t,block_y_m,block_vy,max_depth_m\n";
  RunOptions opt;
  opt.probe = [&](const Simulation& s) {
    const auto& soil = s.state().soil;
    double depth = -std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < soil.size(); ++a) depth = std::max(depth, depth_inside(b, soil.x[a]));
    if (depth > worst_depth) {
      worst_depth = depth;
      t_worst = s.state().t;
    }
    if (depth > 0) ++inside_steps;
    finite = finite && std::isfinite(b.com.y()) && std::isfinite(b.vel.y());
    sink = std::min(sink, b.com.y() - y0);
    v_min = std::max(v_min, -b.vel.y());
    if (s.state().step % 20 == 0) csv << s.state().t << ',' << b.com.y() << ',' << b.vel.y() << ',' << depth << '\n';
  };
  const std::string status = vv::run_status(sim, opt);
  csv.close();
  res.series("impact", res.file("impact.csv"));
  std::printf("  impact: %s; deepest soil particle %.3e m inside the block at t = %.4f s; steps inside %zu; "
              "block moved %.4e m, final vy %.3e\n", status.c_str(), worst_depth, t_worst, inside_steps, sink, b.vel.y());
  const bool ok_end = status == "completed" || status.find("guard") != std::string::npos;
  res.add({"run completed or stopped by a guard with a diagnosis", ok_end ? 1.0 : 0.0, 1.0, 0, "-", "guard contract",
           Check::absolute});
  res.add({"block state finite at every step", finite ? 1.0 : 0.0, 1.0, 0, "-", "no NaN", Check::absolute});
  // A soil particle inside the block outline has passed its row of boundary particles: its overlap
  // with them exceeds the contact reach (dx + s)/2 the normal force is built on. The bound is 0
  // (never inside); the reported depth is the largest over every particle and step (< 0: the
  // closest approach to the outline).
  res.add({"deepest soil particle inside the block outline", worst_depth, 0.0, 0.0, "m",
           "no particle through the block", Check::at_most});
  res.add({"contact reach (dx + s)/2", 0.5 * (kDxSoil + kS), NAN, 0, "m", "", Check::info});
  res.add({"block penetration into the layer (com drop)", -sink, NAN, 0, "m", "", Check::info});
  res.add({"impact speed", kImpactV, NAN, 0, "m/s", "", Check::info});
  res.add({"steps", static_cast<double>(sim.state().step), NAN, 0, "-", "", Check::info});
  res.effects(sim.effect_names(), sim.effect_seconds());
  res.extra()["hazard"] = "a fast block tunnels through the soil's contact layer, or the impact writes NaN";
  res.extra()["bound"] = "no soil particle inside the block outline at any step; finite state; completed or guarded stop";
  res.extra()["status"] = status;
}

// ---- c. tensile instability ---------------------------------------------------------------------
// A free 0.1 x 0.1 m elastic plate (no gravity, no walls) given the uniform expansion v = A (x - x_c):
// it swings into biaxial tension and back (breathing mode, period ~0.85 ms). The peak strain is about
// A / omega, omega ~ 7400 1/s measured from the mean-stress swing: A = 200 1/s gives ~3 % strain
// (peak mean sigma_xx 5e5 Pa = 5 % of E), A = 40 1/s a fifth of it.
constexpr double kDxPlate = 0.0025, kL = 0.1;

struct TensileRun {
  double min_ratio = 0, t_min = 0, t_below_half = NAN;
  double tension_at_min = NAN;  // the larger principal stress of the closest pair then (> 0: tension)
  std::string status;
};

TensileRun tensile_run(CaseResults& res, bool artificial_stress, double A) {
  std::ostringstream o;
  o << "name = \"tensile_plate\"\neffects = [\"soil.elastic\", \"stabilisation.artificial_viscosity\""
    << (artificial_stress ? ", \"stabilisation.artificial_stress\"" : "") << "]\n"
    << "[domain]\nmin = [-0.1, -0.1]\nmax = [0.2, 0.2]\n[time]\nend = 0.01\n[output]\nvtk = false\n"
    << "[[materials]]\nname = \"plate\"\ndensity = 1000.0\nyoung_modulus = 1e7\npoisson_ratio = 0.3\n"
    // alpha 1 (Monaghan 1992): with 0.1 the rebound after the first stretch drives pairs together in
    // biaxial compression, where the artificial stress is zero by design (README "Tensile instability").
    << "[artificial_viscosity]\nalpha = 1.0\nbeta = 0.0\n"
    // Gray, Monaghan & Swift (2001) for elastic solids: epsilon 0.3, n 4.
    << (artificial_stress ? "[artificial_stress]\nepsilon = 0.3\nn = 4.0\n" : "")
    << "[[soil]]\nmaterial = \"plate\"\nspacing = " << kDxPlate << "\nrectangle = {min = [0.0, 0.0], max = [" << kL
    << ", " << kL << "]}\n";
  const std::string tag = std::string(artificial_stress ? "on" : "off") + "_A" + std::to_string(static_cast<int>(A));
  std::ofstream(res.file("scene_" + tag + ".toml")) << o.str();  // the initial velocity is set below
  Simulation sim(parse_scene(o.str(), "tensile_plate"));
  auto& soil = sim.state().soil;
  const Vec2 xc(0.5 * kL, 0.5 * kL);
  for (std::size_t a = 0; a < soil.size(); ++a) soil.v[a] = A * (soil.x[a] - xc);
  TensileRun r;
  r.min_ratio = std::numeric_limits<double>::infinity();
  std::ofstream csv(res.file("tensile_" + tag + ".csv"));
  csv << "t,min_pair_over_dx,mean_sigma_xx_Pa\n";
  RunOptions opt;
  opt.probe = [&](const Simulation& s) {
    const auto& st = s.state();
    double sxx = 0;
    for (const Stress& sig : st.soil.s) sxx += sig.xx;
    sxx /= static_cast<double>(st.soil.size());
    const State::Pair p = st.closest_soil_pair();
    const double ratio = p.distance / kDxPlate;
    if (ratio < r.min_ratio) {
      r.min_ratio = ratio;
      r.t_min = st.t;
      r.tension_at_min = std::max(st.soil.s[p.a].max_in_plane(), st.soil.s[p.b].max_in_plane());
    }
    if (ratio < 0.5 && std::isnan(r.t_below_half)) r.t_below_half = st.t;
    if (st.step % 10 == 0) csv << st.t << ',' << ratio << ',' << sxx << '\n';
  };
  r.status = vv::run_status(sim, opt);
  res.series("tensile_" + tag, res.file("tensile_" + tag + ".csv"));
  std::printf("  tensile A = %g 1/s, artificial stress %s: %s; min pair distance / dx %.4f at t = %.5f s "
              "(larger principal stress of the pair %.3g Pa); first below 0.5 dx at %.5f s\n", A,
              artificial_stress ? "on" : "off", r.status.c_str(), r.min_ratio, r.t_min, r.tension_at_min, r.t_below_half);
  return r;
}

void tensile_instability(CaseResults& res, bool) {
  // Judged at the strong stretch, A = 200 1/s: only there does the plain run clump, so only there
  // is the stabilisation under test. The weak stretch is reported for contrast.
  const double bound = 0.5;  // fraction of dx (README): a pair closer than dx/2 has clumped
  nlohmann::json table = nlohmann::json::array();
  for (double A : {200.0, 40.0}) {
    const TensileRun off = tensile_run(res, false, A), on = tensile_run(res, true, A);
    const std::string a = " (A = " + std::to_string(static_cast<int>(A)) + " 1/s)";
    const bool judged = A == 200.0;
    res.add({"with artificial stress: min pair distance / dx" + a, on.min_ratio, 0.0, judged ? bound : 0.0, "-",
             judged ? "no clumping: >= 0.5 dx (README)" : "reported", judged ? Check::at_least : Check::info});
    res.add({"without artificial stress: min pair distance / dx" + a, off.min_ratio, NAN, 0, "-", "reported", Check::info});
    res.add({"with artificial stress: first time below 0.5 dx" + a, on.t_below_half, NAN, 0, "s", "NaN: never", Check::info});
    res.add({"without artificial stress: first time below 0.5 dx" + a, off.t_below_half, NAN, 0, "s", "NaN: never",
             Check::info});
    res.add({"with artificial stress: larger principal stress of the closest pair" + a, on.tension_at_min, NAN, 0, "Pa",
             "> 0: in tension", Check::info});
    res.add({"without artificial stress: larger principal stress of the closest pair" + a, off.tension_at_min, NAN, 0,
             "Pa", "> 0: in tension", Check::info});
    res.add({"with artificial stress: run completed" + a, on.status == "completed" ? 1.0 : 0.0, 1.0, 0, "-", "",
             judged ? Check::absolute : Check::info});
    table.push_back({{"A_per_s", A}, {"min_ratio_on", on.min_ratio}, {"min_ratio_off", off.min_ratio},
                     {"t_below_half_on", on.t_below_half}, {"t_below_half_off", off.t_below_half},
                     {"status_on", on.status}, {"status_off", off.status}});
  }
  res.extra()["runs"] = table;
  res.extra()["hazard"] = "SPH tensile instability: particles in tension pair up and clump";
  res.extra()["bound"] = "at ~3 % biaxial stretch with artificial stress the minimum pair distance stays >= 0.5 dx over "
                         "12 periods; without it, and at a fifth of the stretch, reported";
  res.extra()["plots"] = nlohmann::json::array(
      {{{"title", "tensile plate, A = 200 1/s: minimum pair distance, artificial stress off"}, {"series", "tensile_off_A200"},
        {"x", "t"}, {"y", {"min_pair_over_dx"}}, {"xlabel", "t [s]"}, {"ylabel", "min pair distance / dx"},
        {"logx", false}, {"logy", false}},
       {{"title", "tensile plate, A = 200 1/s: minimum pair distance, artificial stress on"}, {"series", "tensile_on_A200"},
        {"x", "t"}, {"y", {"min_pair_over_dx"}}, {"xlabel", "t [s]"}, {"ylabel", "min pair distance / dx"},
        {"logx", false}, {"logy", false}}});
}

}  // namespace

int main(int argc, char** argv) {
  const std::map<std::string, std::pair<std::string, void (*)(CaseResults&, bool)>> cases = {
      {"stiff_stack", {"Six aluminium blocks (69 GPa) stacked on a fixed base against a fixed stopper shall rest (1 s full, 0.2 s quick) "
                       "under gravity without blow-up, with block drift under 1e-4 m and bounded energy.", stiff_stack}},
      {"fast_impact", {"A block hitting a soil layer at 4 m/s shall not let any soil particle through it, shall write no "
                       "NaN, and shall complete or stop with a guard diagnosis.", fast_impact}},
      {"tensile_instability", {"An elastic plate in tension with the artificial stress on shall keep its minimum pair "
                               "distance above 0.5 dx; the run without it is reported.", tensile_instability}},
  };
  std::vector<std::string> names;
  for (const auto& [name, c] : cases) names.push_back(name);
  const auto it = cases.find(option_text(argc, argv, "--which", names, ""));
  if (it == cases.end()) {
    std::fprintf(stderr, "usage: case_stability_contact --which stiff_stack|fast_impact|tensile_instability [--full] --case N --results D\n");
    return 2;
  }
  CaseResults res(argc, argv, "stability", it->second.first);
  const bool full = res.full();
  it->second.second(res, full);
  return res.write();
}
