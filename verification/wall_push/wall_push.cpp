// Case: the six-course wall pushed at its back without soil (README.md here). The blocks and the
// base of data/scenes/six_block_collapse.toml, read from it, loaded on their back (-x) faces by a
// horizontal push that grows linearly in time (forces.body_push), for both contact models: the
// push at which the wall starts to slide, against mu_base W, and the course interface that slips
// first; the overturning push of the same stack about its toes is the alternative reported.
#include "core/error.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

template <class T>
T need(const std::string& path, toml::node_view<const toml::node> v, const std::string& key) {
  if (const auto x = v.value<T>()) return *x;
  fail(path, key + " is missing or has the wrong type");
}

struct Box {
  std::string name, material;
  bool fixed = false;
  double spacing = 0;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct StackWall {
  std::vector<Box> bodies;  // the base first, then the blocks bottom up
  double g = 9.81, block_density = 0, mu_block_block = 0, mu_block_base = 0, damping_ratio = 0;
};

// The benchmark scene's bodies, materials, friction and contact damping: what this case pushes.
StackWall read_wall(const std::string& path) {
  const toml::table t = toml::parse_file(path);
  StackWall w;
  w.g = -need<double>(path, t["gravity"]["acceleration"][1], "gravity.acceleration[1]");
  const toml::array* bodies = t["bodies"].as_array();
  if (!bodies) fail(path, "no [[bodies]]");
  for (const auto& b : *bodies) {
    const toml::node_view<const toml::node> bt(b);
    Box x;
    x.name = need<std::string>(path, bt["name"], "bodies.name");
    x.material = need<std::string>(path, bt["material"], "bodies.material");
    x.fixed = bt["fixed"].value_or(false);
    x.spacing = need<double>(path, bt["boundary_spacing"], "bodies.boundary_spacing");
    const auto r = bt["rectangle"];
    x.x0 = need<double>(path, r["min"][0], "rectangle.min");
    x.y0 = need<double>(path, r["min"][1], "rectangle.min");
    x.x1 = need<double>(path, r["max"][0], "rectangle.max");
    x.y1 = need<double>(path, r["max"][1], "rectangle.max");
    w.bodies.push_back(x);
  }
  if (w.bodies.size() < 2 || !w.bodies[0].fixed) fail(path, "expected the fixed base first, then the blocks");
  for (const auto& m : *t["materials"].as_array()) {
    const toml::node_view<const toml::node> mt(m);
    if (need<std::string>(path, mt["name"], "materials.name") == "block")
      w.block_density = need<double>(path, mt["density"], "materials.density");
  }
  for (const auto& p : *t["friction"]["pairs"].as_array()) {
    const toml::node_view<const toml::node> q(p);
    const std::string a = need<std::string>(path, q["a"], "pairs.a"), b = need<std::string>(path, q["b"], "pairs.b");
    const double mu = need<double>(path, q["mu"], "pairs.mu");
    if (a == "block" && b == "block") w.mu_block_block = mu;
    if ((a == "block" && b == "base") || (a == "base" && b == "block")) w.mu_block_base = mu;
  }
  if (!(w.block_density > 0 && w.mu_block_block > 0 && w.mu_block_base > 0))
    fail(path, "needs the block material and the block-block and block-base friction pairs");
  w.damping_ratio = need<double>(path, t["contact"]["damping_ratio"], "contact.damping_ratio");
  return w;
}

double weight(const StackWall& w, std::size_t k) {
  const Box& b = w.bodies[k];
  return w.block_density * w.g * (b.x1 - b.x0) * (b.y1 - b.y0);
}

// Statics of the stack under the uniform push (each block carries P / n at its back face's
// mid-height): for the part above each interface j (courses j..n-1), the push at which it would
// turn backwards about the back edge of its support (the push below holds it up) and forwards
// about its front toe (the overturning alternative). Rigid blocks, moments about the hinge.
struct Hinges {
  double hold = 0;                                                     // the largest backward limit
  double overturn = std::numeric_limits<double>::infinity();           // the smallest forward limit
  int overturn_interface = -1;
};

Hinges hinges(const StackWall& w) {
  const std::size_t n = w.bodies.size() - 1;
  Hinges h;
  for (std::size_t j = 0; j < n; ++j) {
    const Box& low = w.bodies[j];       // the support: the base (j = 0) or course j - 1
    const Box& first = w.bodies[j + 1];  // the bottom course of the part
    double W = 0, Wx = 0, arm = 0;
    for (std::size_t k = j + 1; k <= n; ++k) {
      const Box& b = w.bodies[k];
      W += weight(w, k);
      Wx += weight(w, k) * 0.5 * (b.x0 + b.x1);
      arm += 0.5 * (b.y0 + b.y1) - first.y0;  // push share P / n at mid-height above the interface
    }
    const double xbar = Wx / W;
    const double back = std::max(low.x0, first.x0), toe = std::min(low.x1, first.x1);
    const double per_push = arm / static_cast<double>(n);  // moment of a unit total push
    if (xbar < back) h.hold = std::max(h.hold, W * (back - xbar) / per_push);
    const double over = W * (toe - xbar) / per_push;
    if (over < h.overturn) h.overturn = over, h.overturn_interface = static_cast<int>(j);
  }
  return h;
}

std::string scene_text(const StackWall& w, const std::string& model, double start, double rate, double hold, double end) {
  std::ostringstream o;
  o.precision(17);
  o << "effects = [\"gravity\", \"rigid_bodies\", \"contact.block_block\", \"contact.block_wall\", \"friction\", "
       "\"forces.body_push\"]\n"
    << "[domain]\nmin = [-0.05, -0.05]\nmax = [1.3, 0.3]\n[time]\nend = " << end << "\n[output]\nvtk = false\n"
    << "[gravity]\nacceleration = [0.0, " << -w.g << "]\n"
    << "[[materials]]\nname = \"block\"\ndensity = " << w.block_density << "\nyoung_modulus = 69e9\npoisson_ratio = 0.33\n"
    << "[[materials]]\nname = \"base\"\ndensity = 2701.3\nyoung_modulus = 69e9\npoisson_ratio = 0.33\n"
    << "[contact]\ndamping_ratio = " << w.damping_ratio << "\nmodel = \"" << model << "\"\n"
    << "[friction]\npairs = [{a = \"block\", b = \"block\", mu = " << w.mu_block_block << "}, {a = \"block\", b = \"base\", mu = "
    << w.mu_block_base << "}]\n"
    << "[body_push]\nstart = " << start << "\nrate = " << rate << "\nbodies = [";
  for (std::size_t k = 1; k < w.bodies.size(); ++k) o << (k > 1 ? ", " : "") << '"' << w.bodies[k].name << '"';
  o << "]\n";
  for (const Box& b : w.bodies) {
    o << "[[bodies]]\nname = \"" << b.name << "\"\nmaterial = \"" << b.material << "\"\nboundary_spacing = " << b.spacing
      << "\nrectangle = {min = [" << b.x0 << ", " << b.y0 << "], max = [" << b.x1 << ", " << b.y1 << "]}\n";
    if (b.fixed) o << "fixed = true\n";
    else o << "release_time = " << hold << "\n";
  }
  return o.str();
}

constexpr double kSlip = 1e-5;    // m: an interface has slipped once its two sides moved this far apart
constexpr double kSlide = 1e-3;   // m: ... and slides beyond doubt once they moved this far (rocking is ~1e-4 m)
constexpr double kTurn = 1e-3;    // rad: a block has turned (tipping, not sliding)

struct Push {
  double slide_push = NAN;      // N/m: the push when the first interface slipped by kSlip
  int slid_interface = -1;      // the first interface to slide by kSlide before the base has (info)
  double push_at_slide = NAN;   // N/m: the push when the base has slid by kSlide
  double onset_push = NAN;      // N/m: the base's onset, back from push_at_slide by Coulomb sliding (README)
  int first_interface = -1;     // 0: base - course 1; j: course j - course j+1
  std::vector<double> slip_push;  // per interface, NaN if it never slipped
  double turn_push = NAN;       // the push when a block first turned by kTurn
  double max_rotation = 0;
  double wall_s = 0;
  std::size_t steps = 0;
};

Push run(const StackWall& w, const std::string& model, double start, double rate, double hold, double end,
         const std::string& csv_path) {
  Simulation sim(parse_scene(scene_text(w, model, start, rate, hold, end), "wall_push"));
  const auto& bodies = sim.state().rigid.bodies;
  const std::size_t n = bodies.size() - 1;
  Push p;
  p.slip_push.assign(n, NAN);
  std::vector<double> x0;
  bool settled = false;
  std::ofstream csv(csv_path);
  csv << "t_s,push_N_per_m";
  for (std::size_t j = 0; j < n; ++j) csv << ",slip" << j << "_m";
  csv << '\n';
  double next = 0;
  RunOptions opt;
  opt.progress = false;
  // Reference poses a short while after the release (0.02 s: the contacts take up the weight, a
  // few 1e-7 m); slips are measured from there.
  opt.probe = [&](const Simulation& s) {
    const double t = s.state().t;
    if (t < hold + 0.02) return;
    if (!settled) {
      for (std::size_t k = 1; k <= n; ++k) x0.push_back(bodies[k].com.x());
      settled = true;
    }
    const double push = start + rate * t;
    bool out = t >= next;
    if (out) csv << t << ',' << push;
    for (std::size_t j = 0; j < n; ++j) {
      const double slip = (bodies[j + 1].com.x() - x0[j]) - (j > 0 ? bodies[j].com.x() - x0[j - 1] : 0.0);
      if (out) csv << ',' << slip;
      if (p.slid_interface < 0 && std::abs(slip) > kSlide) p.slid_interface = static_cast<int>(j);
      if (j == 0 && std::isnan(p.push_at_slide) && std::abs(slip) > kSlide) p.push_at_slide = push;
      if (std::isnan(p.slip_push[j]) && std::abs(slip) > kSlip) {
        p.slip_push[j] = push;
        if (p.first_interface < 0) p.first_interface = static_cast<int>(j), p.slide_push = push;
      }
    }
    if (out) csv << '\n', next = t + 0.01;
    for (std::size_t k = 1; k <= n; ++k) {
      p.max_rotation = std::max(p.max_rotation, std::abs(bodies[k].angle));
      if (std::isnan(p.turn_push) && std::abs(bodies[k].angle) > kTurn) p.turn_push = push;
    }
  };
  // Stop once the base has slid by kSlide, or a block has turned by 0.05 rad.
  opt.stop_when = [&](const Simulation&) { return !std::isnan(p.push_at_slide) || p.max_rotation > 0.05; };
  const auto sum = sim.run(opt);
  p.wall_s = sum["wall_time_s"];
  p.steps = sim.state().step;
  if (!std::isnan(p.push_at_slide)) {
    // Coulomb sliding from rest under P = P_on + rate t': the stack's mass M slides on the base
    // x = rate t'^3 / (6 M), so it reached kSlide tau = (6 M kSlide / rate)^(1/3) after the onset.
    double mass = 0;
    for (std::size_t k = 1; k <= n; ++k) mass += bodies[k].mass;
    p.onset_push = p.push_at_slide - rate * std::cbrt(6 * mass * kSlide / rate);
  }
  return p;
}


}  // namespace

int main(int argc, char** argv) {
  const std::string scene = std::string(SPH_DATA_DIR) + "/scenes/six_block_collapse.toml";
  CaseResults res(argc, argv, "verification",
                  "The six-course stack of the six-block scene without soil, pushed at its back by a horizontal load "
                  "growing slowly, shall start to slide at mu_base W (within 2 %), at its base, with each contact model.");
  double rate = 20;  // N/m/s (README: the onset is found within 0.9 % of mu W at this rate)
  for (double r : res.option_values(argc, argv, "--rate", Range::positive())) rate = r;
  const std::string model = option_text(argc, argv, "--model", {"particles", "surface", "both"}, "both");
  const std::vector<std::string> models =
      model == "both" ? std::vector<std::string>{"particles", "surface"} : std::vector<std::string>{model};
  const StackWall w = read_wall(scene);
  double W = 0;
  for (std::size_t k = 1; k < w.bodies.size(); ++k) W += weight(w, k);
  const double slide_ref = w.mu_block_base * W;
  const Hinges h = hinges(w);
  // The push starts at 0.8 mu W: above what holds the battered stack up (it leans over its heels
  // and would fall backwards on its own: 46.8 N/m = 0.61 mu W), below the sliding push. The blocks
  // are held for 0.05 s and released into a stack already pushed. Not closer to mu W: released at
  // 0.9 mu W, the upper courses rock in the release transient (their contacts take up the weight
  // only after the release) and interfaces 4-5 moved 1e-5 m at 70 N/m with both models (README).
  const double start = 0.8 * slide_ref, hold = 0.05;
  if (!(start > 1.2 * h.hold)) fail(scene, "the starting push does not hold the stack up with a 20 % margin");
  const double end = hold + (1.3 * slide_ref - start) / rate;
  std::printf("W = %.3f N/m, mu_base W = %.3f N/m, push to hold the stack up %.2f N/m, overturning push %.2f N/m "
              "(interface %d), start %.2f N/m, rate %.1f N/m/s\n",
              W, slide_ref, h.hold, h.overturn, h.overturn_interface, start, rate);
  std::fflush(stdout);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& model : models) {
    const Push p = run(w, model, start, rate, hold, end, res.file("slip_" + model + ".csv"));
    res.series("slip_" + model, res.file("slip_" + model + ".csv"));
    std::printf("  %-9s base slid 1 mm at %.3f N/m: onset %.3f N/m (%.4f mu W), interface first at 1 mm %d; first 1e-5 m slip at "
                "interface %d at %.3f N/m; turned at %.3f N/m, max rotation %.2e rad (%zu steps, %.0f s)\n",
                model.c_str(), p.push_at_slide, p.onset_push, p.onset_push / slide_ref, p.slid_interface,
                p.first_interface, p.slide_push, p.turn_push, p.max_rotation, p.steps, p.wall_s);
    std::fflush(stdout);
    // 2 %: the surface model's friction is exact to 0.1 % (sliding_block); the back-extrapolation
    // assumes Coulomb sliding at the static coefficient from the onset on (README).
    res.add({"push at the onset of sliding [" + model + "]", p.onset_push, slide_ref, 0.02, "N/m",
             "Coulomb: mu_base W (the base has the smallest friction; the uniform push loads every interface in "
             "proportion to the weight above it)",
             Check::relative});
    // The first to move: the interface that first moved 1e-5 m (rocking, not only slip, moves an
    // interface that far: README); the first to slide 1 mm is reported, not judged (once the base
    // slides the push soon passes the courses' 0.62 W and the light top course outruns it).
    res.add({"interface that first moved 1e-5 m (0 = base) [" + model + "]", static_cast<double>(p.first_interface), 0,
             0, "-", "mu_base 0.60 < mu_block 0.62", Check::absolute});
    res.add({"push when an interface first moved 1e-5 m [" + model + "]", p.slide_push, NAN, 0, "N/m", "", Check::info});
    res.add({"push when the base had slid 1 mm [" + model + "]", p.push_at_slide, NAN, 0, "N/m", "", Check::info});
    res.add({"first interface to slide 1 mm [" + model + "]", static_cast<double>(p.slid_interface), NAN, 0, "-", "",
             Check::info});
    res.add({"apparent friction at the base, onset push / W [" + model + "]", p.onset_push / W, w.mu_block_base, 0, "-",
             "", Check::info});
    res.add({"push when a block first turned by 1e-3 rad [" + model + "]", p.turn_push, h.overturn, 0, "N/m",
             "rigid overturning about the toe", Check::info});
    for (std::size_t j = 0; j < p.slip_push.size(); ++j)
      res.add({"push when interface " + std::to_string(j) + " slipped [" + model + "]", p.slip_push[j], NAN, 0, "N/m", "",
               Check::info});
    rows.push_back({{"cells", {model, format_number(p.onset_push, "%.2f"), format_number(slide_ref, "%.2f"),
                               format_number(100 * (p.onset_push / slide_ref - 1), "%+.2f %%"),
                               format_number(p.slide_push, "%.2f") + " (interface " + std::to_string(p.first_interface) + ")",
                               std::to_string(p.slid_interface), format_number(p.turn_push, "%.2f")}},
                    {"passed", std::abs(p.onset_push / slide_ref - 1) <= 0.02 && p.first_interface == 0}});
  }
  res.add({"overturning push (rigid, about the toes) ", h.overturn, NAN, 0, "N/m", "statics", Check::info});
  res.add({"push that holds the stack up (rigid, about the heels)", h.hold, NAN, 0, "N/m", "statics", Check::info});
  res.extra()["review"] = nlohmann::json::array(
      {{{"title", "Six-course stack pushed at its back, no soil"},
        {"columns", {"model", "onset of base sliding (N/m)", "mu_base W (N/m)", "error", "first 1e-5 m motion (N/m)",
                     "first to slide 1 mm", "push at 1e-3 rad turn"}},
        {"rows", rows}}});
  res.extra()["parameters"] = {{"rate_N_per_m_s", rate}, {"start_N_per_m", start}, {"hold_s", hold},
                               {"slip_threshold_m", kSlip}, {"weight_N_per_m", W}};
  return res.write();
}
