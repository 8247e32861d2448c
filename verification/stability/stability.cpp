// Stability cases of the soil solver (README.md here): a run either gives a sound answer
// or stops with a diagnosis. One program, one case per --which:
//   cfl_sweep        stable up to the documented CFL factor; above it a guard stops the run
//   long_rest        a geostatic column held 10 s stays at its geostatic state
//   reproducibility  the same scene twice is bit-identical on one thread, and on two
//   resume           checkpoint + restore reaches the uninterrupted run's state bit for bit
#include "core/error.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace sph;

namespace {

const std::string kScene = std::string(SPH_CASE_DIR) + "/column.toml";

struct Variant {
  double dx = 0.05, cfl = 0.2, end = 0.05, width = 0.2;
  bool k0 = false;
  int threads = 1;
};

Scene column(const Variant& v) {
  auto t = std::make_shared<toml::table>(toml::parse_file(kScene));
  auto* soil = (*t)["soil"].as_array()->get(0)->as_table();
  soil->insert_or_assign("spacing", v.dx);
  soil->insert_or_assign("rectangle", toml::table{{"min", toml::array{0.0, 0.0}}, {"max", toml::array{v.width, 1.0}}});
  if (v.k0) soil->insert_or_assign("initial_stress", "k0");
  auto* walls = (*t)["walls"].as_array();
  walls->get(2)->as_table()->insert_or_assign("point", toml::array{v.width, 0.0});
  (*t)["domain"].as_table()->insert_or_assign("max", toml::array{v.width + 0.2, 1.2});
  (*t)["time"].as_table()->insert_or_assign("end", v.end);
  (*t)["time"].as_table()->insert_or_assign("cfl", v.cfl);
  t->insert_or_assign("run", toml::table{{"threads", v.threads}});
  return parse_scene(t, kScene);
}

// Largest |difference| over positions, velocities and stresses of two runs' soil.
double max_difference(const State& a, const State& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.soil.size(); ++k) {
    d = std::max(d, (a.soil.x[k] - b.soil.x[k]).cwiseAbs().maxCoeff());
    d = std::max(d, (a.soil.v[k] - b.soil.v[k]).cwiseAbs().maxCoeff());
    const Stress e = a.soil.s[k] - b.soil.s[k];
    d = std::max({d, std::abs(e.xx), std::abs(e.yy), std::abs(e.xy), std::abs(e.zz)});
  }
  return d;
}

void cfl_sweep(CaseResults& res) {
  // The documented factor (data/scenes/README.md, time.cfl): the scheme must be stable up to it.
  // Measured: the elastic column first fails at 2.0; 1.0 keeps a margin for plastic and contact runs,
  // whose own limits (contact stiffness) enter dt separately. The default 0.2 is Bui et al.'s.
  const double documented = 1.0;
  std::ofstream csv(res.file("cfl_sweep.csv"));
  csv << "cfl,completed,stopped_by_guard,energy_ratio\n";
  bool all_below_ok = true, all_above_handled = true;
  double first_unstable = NAN;
  nlohmann::json table = nlohmann::json::array();
  for (double cfl : {0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0}) {
    Simulation sim(column({0.05, cfl, 0.5, 0.2, false, 1}));
    bool completed = false, guarded = false;
    std::string diagnosis;
    try {
      sim.run({});
      completed = true;
    } catch (const RunAborted& e) {
      guarded = true;
      diagnosis = e.what();
    }
    // A completed run must also be sound: every field finite (the guards check it every step).
    if (cfl <= documented && !completed) all_below_ok = false;
    if (!completed && !guarded) all_above_handled = false;
    if (!completed && std::isnan(first_unstable)) first_unstable = cfl;
    csv << cfl << ',' << completed << ',' << guarded << ',' << sim.kinetic_energy() << '\n';
    table.push_back({{"cfl", cfl}, {"completed", completed}, {"guard", diagnosis}});
    std::printf("  cfl %.2f: %s\n", cfl, completed ? "completed" : diagnosis.c_str());
  }
  res.extra()["sweep"] = table;
  res.series("cfl_sweep", res.file("cfl_sweep.csv"));
  res.add({"runs at cfl <= documented 1.0 completed", all_below_ok ? 1.0 : 0.0, 1.0, 0, "-",
           "data/scenes/README.md time.cfl", Check::absolute});
  res.add({"runs above the limit stopped by a guard (no NaN written)", all_above_handled ? 1.0 : 0.0, 1.0, 0, "-",
           "guard contract", Check::absolute});
  res.add({"first cfl that went unstable", first_unstable, NAN, 0, "-", "measured", Check::info});
  res.extra()["hazard"] = "time step above the stable limit writes NaN or diverges silently";
  res.extra()["bound"] = "stable for cfl <= 1.0 (measured limit 1.8-2.0); above the limit, a guard stops the run with a diagnosis";
}

void long_rest(CaseResults& res) {
  // Geostatic (K0 = nu/(1-nu)) column held 10 s, undamped but for the weak AV. The K0 state differs
  // from the discrete equilibrium by the lattice limit (|m1 - 1| = 1.05 %, see the elastic column), so
  // the column oscillates about a state 1 % away: the bound on the deviation is 3 % of rho g H (the
  // 1 % offset, twice for an undamped overshoot, plus 1 % margin), and it must not grow.
  Simulation sim(column({0.05, 0.2, 10.0, 0.2, true, 1}));
  const double rho_g_H = 2000.0 * 9.81 * 1.0;
  double dev_first = 0, dev_last = 0, disp_max = 0;
  RunOptions opt;
  opt.probe = [&](const Simulation& s) {
    const auto& soil = s.state().soil;
    double dev = 0;
    for (std::size_t a = 0; a < soil.size(); ++a) {
      const double geo = -rho_g_H * (1.0 - soil.x0[a].y());
      dev = std::max(dev, std::abs(soil.s[a].yy - geo) / rho_g_H);
      disp_max = std::max(disp_max, (soil.x[a] - soil.x0[a]).norm());
    }
    if (s.state().t <= 1.0) dev_first = std::max(dev_first, dev);
    if (s.state().t >= 9.0) dev_last = std::max(dev_last, dev);
  };
  const auto sum = sim.run(opt);
  res.add({"max |sigma_yy - geostatic| / rho g H, last second", dev_last, 0.0, 0.03, "-", "derived bound", Check::at_most});
  // No growth: the last second's deviation at most 10 % above the first second's.
  res.add({"deviation growth, last / first second", dev_last / dev_first, 1.0, 1.1, "-", "no growth", Check::at_most});
  res.add({"max displacement", disp_max, NAN, 0, "m", "", Check::info});
  res.add({"steps", sum["steps"].get<double>(), NAN, 0, "-", "", Check::info});
  res.extra()["hazard"] = "a soil at rest drifts or creeps over a long run";
  res.extra()["bound"] = "stress within 3 % of rho g H of the geostatic state after 10 s, no growth";
}

void reproducibility(CaseResults& res) {
  // 6400 particles: above the threshold where loops go parallel, so two threads really split them.
  auto run = [](int threads) {
    auto sim = std::make_unique<Simulation>(column({0.0125, 0.2, 0.005, 1.0, false, threads}));
    sim->run({});
    return sim;
  };
  const auto a = run(1), b = run(1), c = run(2);
  const double same = max_difference(a->state(), b->state()), two = max_difference(a->state(), c->state());
  // One thread: bit-identical (0). Two threads: every particle's sum is taken in the same neighbour
  // order whatever the thread, so also identical; the bound 1e-12 of the stress scale would still
  // accept a reordering of a few additions, should a reduction ever be added.
  res.add({"max difference, same scene twice, 1 thread", same, 0.0, 0.0, "SI", "bitwise", Check::absolute});
  res.add({"max difference, 1 vs 2 threads", two, 0.0, 1e-12 * 2000 * 9.81, "SI", "round-off bound", Check::absolute});
  res.add({"steps", static_cast<double>(a->state().step), NAN, 0, "-", "", Check::info});
  res.extra()["hazard"] = "results depend on the run or the thread count";
  res.extra()["bound"] = "identical on one thread; within 1e-12 relative on two";
}

void resume(CaseResults& res) {
  const Variant v{0.05, 0.2, 0.1, 0.2, false, 1};
  Simulation whole(column(v));
  whole.run({});
  const std::string dir = res.file("resume");
  std::filesystem::create_directories(dir);
  const std::string ck = dir + "/checkpoint.bin";
  {
    Simulation first(column(v));
    RunOptions opt;
    opt.stop_when = [](const Simulation& s) { return s.state().step == 700; };
    first.run(opt);
    first.save_checkpoint(ck);
  }
  Simulation second(column(v));
  second.restore_checkpoint(ck);
  second.run({});
  res.add({"max difference, resumed vs uninterrupted", max_difference(whole.state(), second.state()), 0.0, 0.0, "SI",
           "bitwise", Check::absolute});
  res.add({"steps, resumed vs uninterrupted", static_cast<double>(second.state().step) - static_cast<double>(whole.state().step),
           0.0, 0.0, "-", "", Check::absolute});
  res.extra()["hazard"] = "an interrupted run cannot be continued, or continues to a different state";
  res.extra()["bound"] = "bit-identical to the uninterrupted run";
}

}  // namespace

int main(int argc, char** argv) {
  const std::map<std::string, std::pair<std::string, void (*)(CaseResults&)>> cases = {
      {"cfl_sweep", {"The solver shall run stably up to the documented CFL factor 1.0 and, above the stable "
                     "limit, stop with a guard diagnosis instead of writing NaN.", cfl_sweep}},
      {"long_rest", {"The solver shall keep a geostatic soil column at its geostatic state over 10 s.", long_rest}},
      {"reproducibility", {"The solver shall give identical results for the same scene on one thread, and on two.",
                           reproducibility}},
      {"resume", {"The solver shall resume from a checkpoint to the same state as an uninterrupted run, bit for bit.",
                  resume}},
  };
  std::vector<std::string> names;
  for (const auto& [name, c] : cases) names.push_back(name);
  const auto it = cases.find(option_text(argc, argv, "--which", names, ""));
  if (it == cases.end()) {
    std::fprintf(stderr, "usage: case_stability --which cfl_sweep|long_rest|reproducibility|resume --case N --results D\n");
    return 2;
  }
  CaseResults res(argc, argv, "stability", it->second.first);
  it->second.second(res);
  return res.write();
}
