// Case: active earth pressure on a rigid wall translated away from the soil (README.md here). The
// paper's ground, 15 cm high, geostatic (K0) and settled, behind a rigid wall whose motion is
// prescribed; the horizontal thrust the soil puts on the wall and its height of application are
// measured as the wall moves out, against Rankine (smooth wall) and Coulomb (rough wall), for both
// contact models; then the same for the six-block wall's stepped inner face against the
// limit-equilibrium module's stepped-face idealisation.
#include "analysis/limit_equilibrium.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kG = 9.81;
constexpr double kUnitWeight = 23e3;        // N/m^3 (paper)
constexpr double kPhi = 19.8 * kDeg;        // (paper)
constexpr double kMuBlockSoil = 0.56;       // (paper) block-soil friction
constexpr double kH = 0.15;                 // m, soil height (the six-block scene's)
constexpr double kSoilLength = 0.30;        // m: 2.9 x the Rankine wedge's width H tan(45 - phi/2) = 0.105 m
constexpr double kGeostatic = 0.1;          // s, settling with the wall held (the six-block scene's phase 1)
constexpr double kRamp = 0.05;              // s, the wall's speed rises linearly over this time
// The six-block wall: course k spans x in [0.500 - 0.013 k, 0.532 - 0.013 k], y in [0.025 k, 0.025 (k + 1)].
constexpr double kHeel = 0.500, kSetback = 0.013, kBlockW = 0.032, kBlockH = 0.025;
constexpr int kCourses = 6;

struct Config {
  std::string model = "particles";
  bool rough = false;
  bool stepped = false;  // the six-block wall's stepped face (six prescribed blocks) instead of a vertical wall
  double dx = 0.005;     // m, soil spacing
  double speed = 0.002;  // m/s, the wall's speed away from the soil
  // The base: free-slip for the smooth wall (Rankine's uniform active state is then an exact
  // solution of the whole layer), no-slip for the rough wall and the stepped face, as in the
  // six-block scene (Coulomb's wedge passes its slip plane's horizontal reaction to the base).
  bool fixed_base = true;
  double travel = 0.0012; // m, the wall's displacement at the end (active by ~0.2 mm: README)
};

double wall_mu() { return std::tan(std::min(std::atan(kMuBlockSoil), kPhi)); }

// The scene: the six-block scene's ground, walls and settling, with the wall(s) prescribed.
std::string scene_text(const Config& c) {
  std::ostringstream o;
  o.precision(17);
  const double x0 = c.stepped ? kHeel - kSoilLength : 0.0;  // the soil's far (free-slip) side
  const double face = c.stepped ? kHeel : kSoilLength;
  o << "effects = [\"gravity\", \"soil.drucker_prager\", \"boundary.walls\", \"stabilisation.artificial_viscosity\", "
       "\"damping\", \"rigid_bodies\", \"contact.soil_block\""
    << (c.rough ? ", \"friction\"" : "") << "]\n"
    << "[domain]\nmin = [" << x0 - 0.05 << ", -0.05]\nmax = [" << face + 0.1 << ", 0.25]\n"
    << "[time]\nend = " << kGeostatic + kRamp / 2 + c.travel / c.speed << "\ncfl = 0.2\n"
    << "[output]\nvtk = false\n[kernel]\nh_over_dx = 1.3\n[gravity]\nacceleration = [0.0, " << -kG << "]\n"
    << "[[materials]]\nname = \"model_ground\"\ndensity = " << kUnitWeight / kG
    << "\nyoung_modulus = 1.5e6\npoisson_ratio = 0.3\nfriction_angle = 19.8\ndilatancy_angle = 0.0\ncohesion = 0.0\n"
    << "[[materials]]\nname = \"block\"\ndensity = 2701.3\nyoung_modulus = 69e9\npoisson_ratio = 0.33\n"
    << "[[soil]]\nmaterial = \"model_ground\"\nspacing = " << c.dx << "\ninitial_stress = \"k0\"\nsurface_y = " << kH
    << "\n";
  if (c.stepped) {
    o << "polygon = [[" << x0 << ", 0.0]";
    for (int k = 0; k < kCourses; ++k) {
      const double x = kHeel - kSetback * k;
      o << ", [" << x << ", " << kBlockH * k << "], [" << x << ", " << kBlockH * (k + 1) << "]";
    }
    o << ", [" << x0 << ", " << kH << "]]\n";
  } else {
    o << "rectangle = {min = [0.0, 0.0], max = [" << kSoilLength << ", " << kH << "]}\n";
  }
  // The far side free-slip (a symmetry plane, as the six-block scene's). A free-slip base carries no
  // shear, so the soil's horizontal equilibrium puts on the wall exactly the horizontal force on the
  // far side, at least Rankine's whatever the wall friction: Coulomb's wedge needs a base that
  // takes the slip plane's horizontal reaction (README).
  o << "[[walls]]\nname = \"far\"\npoint = [" << x0 << ", 0.0]\nnormal = [1.0, 0.0]\ntype = \"free_slip\"\n"
    << "[[walls]]\nname = \"base\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\ntype = \"" << (c.fixed_base ? "fixed" : "free_slip") << "\"\n"
    << "[artificial_viscosity]\nalpha = 0.5\nbeta = 0.5\n"
    << "[damping]\ncoefficient = 330.0\nuntil = " << kGeostatic << "\nbodies = false\n"
    << "[contact]\ndamping_ratio = 0.5\nmodel = \"" << c.model << "\"\n";
  if (c.rough) o << "[friction]\npairs = [{a = \"block\", b = \"model_ground\", mu = " << wall_mu() << "}]\n";
  auto body = [&](const std::string& name, double xmin, double ymin, double xmax, double ymax) {
    o << "[[bodies]]\nname = \"" << name << "\"\nmaterial = \"block\"\nboundary_spacing = " << c.dx / 2
      << "\nprescribed_velocity = [" << c.speed << ", 0.0]\nprescribed_from = " << kGeostatic
      << "\nprescribed_ramp = " << kRamp << "\nrectangle = {min = [" << xmin << ", " << ymin << "], max = [" << xmax
      << ", " << ymax << "]}\n";
  };
  if (c.stepped)
    for (int k = 0; k < kCourses; ++k)
      body("block" + std::to_string(k + 1), kHeel - kSetback * k, kBlockH * k, kHeel - kSetback * k + kBlockW,
           kBlockH * (k + 1));
  else
    body("wall", kSoilLength, 0.0, kSoilLength + 0.02, kH + 0.02);  // 2 cm above the surface: no soil passes over it
  return o.str();
}

struct Sample {
  double d = 0, thrust = 0, fy = 0, height = 0;
};

struct Outcome {
  std::vector<Sample> curve;  // window averages against the wall displacement
  double thrust_k0 = 0, height_k0 = 0;  // at the end of settling
  double plateau = 0, height = 0, fy = 0;  // mean over the last 30 % of the travel
  double d_active = 0;        // displacement where the thrust first comes within 2 % of the plateau
  double plateau_drift = 0;   // relative change of the thrust across the plateau window
  double ke_ratio = 0;        // largest soil KE / elastic energy while the wall moves
  double wall_s = 0;
  std::size_t steps = 0, particles = 0;
};

Outcome run(const Config& c, const std::string& csv_path) {
  Simulation sim(parse_scene(scene_text(c), "active_earth_pressure"));
  const auto& st = sim.state();
  const Effect* soil_effect = nullptr;
  for (const auto& e : sim.effects())
    if (e->name() == "soil.drucker_prager") soil_effect = e.get();
  std::vector<Vec2> com0;
  for (const auto& b : st.rigid.bodies) com0.push_back(b.com);
  // The contact line on which the soil's forces act: the outline (surface model) or the wall's
  // particle row, half a boundary spacing inside it (particle model); for the stepped face each
  // block's inner face.
  const double inset = c.model == "particles" ? c.dx / 4 : 0.0;
  Outcome out;
  out.particles = st.soil.size();
  // Window averages of the per-step forces: a window is 1/50 of the travel (and the settling's end).
  const double window = c.travel / 50;
  Sample acc;
  int n = 0;
  double next = window;
  double k0_sum = 0, k0_m = 0;
  int k0_n = 0;
  std::ofstream csv(csv_path);
  csv << "displacement_m,thrust_N_per_m,vertical_N_per_m,height_m\n";
  RunOptions opt;
  opt.progress = false;
  opt.probe = [&](const Simulation& s) {
    double fx = 0, fy = 0, m = 0;  // m: sum of y f_x over the contacts (from each body's torque)
    for (std::size_t k = 0; k < st.rigid.bodies.size(); ++k) {
      const RigidBody& b = st.rigid.bodies[k];
      const double xc = b.com.x() + b.outline[0].x() + inset;  // outline[0]: the lower-left corner (rectangle)
      // torque about com = sum (x - cx) f_y - (y - cy) f_x with x = xc on the contact line.
      fx += b.force.x();
      fy += b.force.y();
      m += (xc - b.com.x()) * b.force.y() + b.com.y() * b.force.x() - b.torque;
    }
    const double t = s.state().t;
    if (t > kGeostatic - 0.02 && t <= kGeostatic) {  // the last 20 ms of settling: the K0 thrust
      k0_sum += fx;
      k0_m += m;
      ++k0_n;
    }
    if (t <= kGeostatic) return;
    const double d = st.rigid.bodies[0].com.x() - com0[0].x();
    double ke = 0;
    for (std::size_t a = 0; a < st.soil.size(); ++a) ke += 0.5 * st.soil.m[a] * st.soil.v[a].squaredNorm();
    if (soil_effect) out.ke_ratio = std::max(out.ke_ratio, ke / soil_effect->potential_energy(st));
    acc.thrust += fx;
    acc.fy += fy;
    acc.height += m;
    ++n;
    if (d >= next) {
      Sample w{d, acc.thrust / n, acc.fy / n, acc.height / acc.thrust};
      out.curve.push_back(w);
      csv << w.d << ',' << w.thrust << ',' << w.fy << ',' << w.height << '\n';
      acc = Sample{};
      n = 0;
      next += window;
    }
  };
  const auto sum = sim.run(opt);
  out.wall_s = sum["wall_time_s"];
  out.steps = st.step;
  out.thrust_k0 = k0_sum / std::max(k0_n, 1);
  out.height_k0 = k0_m / k0_sum;
  double p = 0, fy = 0, mm = 0;
  int np = 0;
  double lo = 1e300, hi = -1e300;
  for (const auto& w : out.curve)
    if (w.d >= 0.7 * c.travel) {
      p += w.thrust;
      fy += w.fy;
      mm += w.height * w.thrust;
      ++np;
      lo = std::min(lo, w.thrust);
      hi = std::max(hi, w.thrust);
    }
  out.plateau = p / std::max(np, 1);
  out.fy = fy / std::max(np, 1);
  out.height = mm / p;
  out.plateau_drift = (hi - lo) / out.plateau;
  for (const auto& w : out.curve)
    if (w.thrust <= 1.02 * out.plateau) {
      out.d_active = w.d;
      break;
    }
  return out;
}


}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // --explore MODEL ROUGH(0/1) STEPPED(0/1) DX SPEED TRAVEL [free]: one run, printed (not a case run).
    if (a == "--explore" && i + 6 < argc) {
      Config c;
      c.fixed_base = !(i + 7 < argc && std::string(argv[i + 7]) == "free");
      c.model = argv[i + 1];
      c.rough = std::string(argv[i + 2]) == "1";
      c.stepped = std::string(argv[i + 3]) == "1";
      c.dx = std::stod(argv[i + 4]);
      c.speed = std::stod(argv[i + 5]);
      c.travel = std::stod(argv[i + 6]);
      const Outcome o = run(c, "explore.csv");
      std::printf("K0 %.3f (h/H %.4f), plateau %.3f, fy %.3f, h/H %.4f, d_active %.3e, drift %.4f, KE/E %.2e, %zu particles, "
                  "%zu steps, %.1f s\n",
                  o.thrust_k0, o.height_k0 / kH, o.plateau, o.fy, o.height / kH, o.d_active, o.plateau_drift, o.ke_ratio,
                  o.particles, o.steps, o.wall_s);
      return 0;
    }
  }
  CaseResults res(argc, argv, "verification",
                  "A rigid wall translated slowly away from the paper's ground (15 cm, K0, settled) shall carry, once "
                  "the soil is active, a horizontal thrust within 5 % of Rankine's Ka gamma H^2 / 2 (smooth wall) and "
                  "of Coulomb's (rough wall, delta = min(atan 0.56, phi)), applied within 5 % of H / 3, with each "
                  "contact model (smooth: free-slip base; rough: no-slip base), quasi-statically (the thrust changes by at most 1 % when the wall's speed is "
                  "halved); the six-block wall's stepped face, translated the same way, within 5 % of the "
                  "limit-equilibrium stepped-face idealisation.");
  const bool full = res.full();
  const double dx = full ? 0.0025 : 0.005;
  const std::string tag = full ? "0.25 cm" : "0.5 cm";
  const double gamma = kUnitWeight;
  const double p_rankine = analysis::rankine_ka(kPhi) * gamma * kH * kH / 2;
  const double delta = std::atan(wall_mu());
  // Coulomb's thrust acts at delta to the wall's normal: its horizontal part is P cos(delta).
  auto coulomb_h = [&](double d) { return analysis::coulomb_ka(kPhi, d, std::numbers::pi / 2) * std::cos(d) * gamma * kH * kH / 2; };
  const double p_coulomb = coulomb_h(delta);
  const double p_k0 = (1 - std::sin(kPhi)) * gamma * kH * kH / 2;
  analysis::SegmentalWall sw;
  sw.courses = kCourses;
  sw.phi = kPhi;
  sw.soil_unit_weight = gamma;
  sw.mu_block_soil = kMuBlockSoil;
  const double p_stepped = analysis::analyse_wall(sw, analysis::Idealisation::stepped_face).interfaces.at(0).force_out;
  std::printf("references: K0 %.2f N/m, Rankine %.2f N/m, Coulomb (delta %.2f deg) horizontal %.2f N/m, stepped face "
              "(limit equilibrium) %.2f N/m\n", p_k0, p_rankine, delta / kDeg, p_coulomb, p_stepped);
  std::fflush(stdout);

  nlohmann::json rows = nlohmann::json::array();
  std::ofstream table(res.file("active_earth_pressure.csv"));
  table << "model,wall,dx_m,speed_m_s,thrust_k0,thrust,reference,height_m,vertical,d_active_m,plateau_drift,ke_ratio,"
           "steps,wall_s\n";
  auto record = [&](const Config& c, const std::string& wall, const Outcome& o, double ref) {
    table << c.model << ',' << wall << ',' << c.dx << ',' << c.speed << ',' << o.thrust_k0 << ',' << o.plateau << ','
          << ref << ',' << o.height << ',' << o.fy << ',' << o.d_active << ',' << o.plateau_drift << ',' << o.ke_ratio
          << ',' << o.steps << ',' << o.wall_s << '\n';
    std::printf("  %-9s %-7s v %.4f m/s: K0 %.2f, active %.2f N/m (ref %.2f, %+.2f %%), vertical %.2f N/m, h/H %.4f, "
                "d_active %.3f mm, plateau drift %.4f, KE/E %.1e (%zu steps, %.0f s)\n",
                c.model.c_str(), wall.c_str(), c.speed, o.thrust_k0, o.plateau, ref, 100 * (o.plateau / ref - 1), o.fy,
                o.height / kH, 1e3 * o.d_active, o.plateau_drift, o.ke_ratio, o.steps, o.wall_s);
    std::fflush(stdout);
  };
  for (const std::string model : {"particles", "surface"})
    for (const bool rough : {false, true}) {
      Config c;
      c.model = model;
      c.rough = rough;
      c.dx = dx;
      c.fixed_base = rough;
      // Smooth: active within 0.2 mm on the free-slip base; rough: within 0.4 mm on the fixed one.
      c.travel = rough ? 0.0012 : 0.0006;
      const std::string wall = rough ? "rough" : "smooth";
      const std::string label = wall + ", " + model + ", " + tag;
      const std::string series = "thrust_" + wall + "_" + model;
      const double ref = rough ? p_coulomb : p_rankine;
      const Outcome o = run(c, res.file(series + ".csv"));
      res.series(series, res.file(series + ".csv"));
      record(c, wall, o, ref);
      // 5 %: the requirement. The SPH soil's own errors at this resolution (the lattice moment,
      // 1 % of a gradient; the free surface's truncated support over the top row) lie well inside it.
      res.add({"active thrust [" + label + "]", o.plateau, ref, 0.05, "N/m",
               rough ? "Coulomb (1776), delta = min(atan 0.56, phi) = 19.8 deg, horizontal part"
                     : "Rankine (1857), Ka = tan^2(45 - phi/2)",
               Check::relative});
      res.add({"height of application / H [" + label + "]", o.height / kH, 1.0 / 3.0, 0.05, "-",
               "linear active pressure: H / 3 above the heel", Check::relative});
      res.add({"wall movement to active (thrust within 2 % of its plateau) [" + label + "]", o.d_active, NAN, 0, "m",
               "", Check::info});
      res.add({"thrust at the end of settling, wall held [" + label + "]", o.thrust_k0, p_k0, 0, "N/m",
               "K0 gamma H^2 / 2, K0 = 1 - sin phi (the initial stress)", Check::info});
      // The wall friction the soil actually mobilises, and Coulomb's thrust for that delta: tells a
      // friction not mobilised from a thrust wrong for the friction mobilised.
      const double d_mob = std::atan(std::abs(o.fy) / o.plateau);
      res.add({"mobilised wall friction angle atan(|V| / P) [" + label + "]", d_mob / kDeg, NAN, 0, "deg",
               rough ? "set: 19.8" : "set: 0 (smooth)", Check::info});
      res.add({"Coulomb thrust for the mobilised friction [" + label + "]", coulomb_h(d_mob), NAN, 0, "N/m",
               "Coulomb (1776) at delta = atan(|V| / P)", Check::info});
      res.add({"plateau drift (max - min over the last 30 % of travel) / thrust [" + label + "]", o.plateau_drift, NAN, 0,
               "-", "", Check::info});
      res.add({"soil KE / elastic energy, largest while moving [" + label + "]", o.ke_ratio, NAN, 0, "-", "",
               Check::info});
      std::string qs = "-";
      if (!full) {
        // Quasi-static: the same run at half the speed. 1 %: a fifth of the requirement, three
        // times the thrust's own scatter over the plateau (0.3 %).
        Config slow = c;
        slow.speed = c.speed / 2;
        const Outcome h = run(slow, res.file(series + "_half_speed.csv"));
        record(slow, wall, h, ref);
        res.add({"thrust change when the speed is halved [" + label + "]", o.plateau / h.plateau - 1, 0.0, 0.01, "-",
                 "quasi-static: independent of the speed", Check::absolute});
        qs = format_number(100 * (o.plateau / h.plateau - 1), "%+.2f %%");
      }
      rows.push_back({{"cells", {label, format_number(o.thrust_k0, "%.1f"), format_number(o.plateau, "%.2f"), format_number(ref, "%.2f"),
                                 format_number(100 * (o.plateau / ref - 1), "%+.1f %%"), format_number(o.height / kH, "%.3f"),
                                 format_number(d_mob / kDeg, "%.1f deg"), format_number(o.d_active * 1e3, "%.3f mm"), qs}},
                      {"passed", std::abs(o.plateau / ref - 1) <= 0.05 && std::abs(o.height / kH * 3 - 1) <= 0.05}});
    }
  // The stepped face: the six blocks of the six-block wall, each prescribed at the same velocity
  // (held together), rough (delta as above); against the module's stepped-face idealisation.
  for (const std::string model : {"particles", "surface"}) {
    Config c;
    c.model = model;
    c.rough = true;
    c.stepped = true;
    c.dx = dx;
    const std::string label = "stepped face, rough, " + model + ", " + tag;
    const std::string series = "thrust_stepped_" + model;
    const Outcome o = run(c, res.file(series + ".csv"));
    res.series(series, res.file(series + ".csv"));
    record(c, "stepped", o, p_stepped);
    // 5 %: as for the vertical wall.
    res.add({"active thrust, horizontal [" + label + "]", o.plateau, p_stepped, 0.05, "N/m",
             "limit equilibrium, stepped-face idealisation (analysis/limit_equilibrium.hpp)", Check::relative});
    res.add({"wall movement to active [" + label + "]", o.d_active, NAN, 0, "m", "", Check::info});
    res.add({"vertical force on the blocks [" + label + "]", o.fy, NAN, 0, "N/m", "", Check::info});
    // The module's other idealisations of the same back, for the reader to place the measured thrust.
    for (const auto i : analysis::kIdealisations)
      if (i != analysis::Idealisation::stepped_face)
        res.add({std::string("limit-equilibrium horizontal thrust, idealisation ") + analysis::to_string(i) + " [" + label + "]",
                 analysis::analyse_wall(sw, i).interfaces.at(0).force_out, NAN, 0, "N/m",
                 "analysis/limit_equilibrium.hpp", Check::info});
    rows.push_back({{"cells", {label, format_number(o.thrust_k0, "%.1f"), format_number(o.plateau, "%.2f"), format_number(p_stepped, "%.2f"),
                               format_number(100 * (o.plateau / p_stepped - 1), "%+.1f %%"), "-", "-",
                               format_number(o.d_active * 1e3, "%.3f mm"), "-"}},
                    {"passed", std::abs(o.plateau / p_stepped - 1) <= 0.05}});
  }
  table.close();
  res.series("active_earth_pressure", res.file("active_earth_pressure.csv"));
  res.extra()["review"] = nlohmann::json::array(
      {{{"title", "Active thrust on a wall translated away from the soil (" + tag + ")"},
        {"columns", {"wall, model, dx", "thrust, wall held (N/m)", "active thrust (N/m)", "reference (N/m)", "error",
                     "height / H", "mobilised delta", "movement to active", "change at half speed"}},
        {"rows", rows}}});
  res.extra()["parameters"] = {{"soil_spacing_m", dx}, {"height_m", kH}, {"soil_length_m", kSoilLength},
                               {"wall_speed_m_s", Config{}.speed}, {"travel_m", {{"smooth", 0.0006}, {"rough", 0.0012}, {"stepped", 0.0012}}},
                               {"base", {{"smooth", "free_slip"}, {"rough", "fixed"}, {"stepped", "fixed"}}},
                               {"ramp_s", kRamp}, {"settling_s", kGeostatic}, {"wall_mu_rough", wall_mu()}};
  return res.write();
}
