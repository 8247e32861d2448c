// Case: Newmark sliding block (README.md here). A block of the six-block wall (3.2 x 2.5 cm,
// aluminium) on a fixed base with Coulomb friction mu = 0.6, the base shaken along the plane by a
// harmonic acceleration above the yield acceleration (effect forces.base_motion): the block's
// displacement relative to the base, history and permanent value, against Newmark's rigid-plastic
// sliding block (analysis/newmark, GSL rk8pd with stick-slip events), on a flat base (two-way
// sliding) and on a 10 deg slope (one-way ratchet downhill).
#include "block_scene.hpp"

#include "analysis/newmark.hpp"
#include "forces/base_motion.hpp"
#include "io/results.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kG = 9.81, kMu = 0.6;
constexpr double kSettle = 0.1;  // s at rest on the base before the shaking starts
constexpr double kRunOut = 0.3;  // s after the last cycle: the block comes to rest

struct Motion {
  double slope_deg = 0, amplitude = 0, frequency = 0;
  int cycles = 2;
  std::string label() const {
    char b[96];
    std::snprintf(b, sizeof b, "slope %g deg, A %.2f m/s^2, f %g Hz", slope_deg, amplitude, frequency);
    return b;
  }
};

struct Comparison {
  double permanent = 0, reference = 0, peak = 0, history_error = 0, wall_s = 0;
  double downhill = 0, uphill = 0;  // the reference's slip each way
  int slips = 0;
  std::vector<double> t, u, u_ref;
  std::vector<std::string> effects;
  nlohmann::json seconds;
};

// moving_base: the same shaking as the base itself moving (its body prescribed with the
// acceleration a_g), no base_motion effect, the displacement taken relative to the moving base: the
// cross-check of the base frame's inertial force.
Comparison run(const Motion& m, const std::string& model, const vv::BlockMaterial& block, bool moving_base = false) {
  vv::BlockScene sc;
  sc.model = model;
  sc.block = block;
  sc.base_spacing = 0.0025 / 1.618;  // the six-block scene's base: incommensurate with the block's 2.5 mm
  sc.base_min_x = -0.6, sc.base_max_x = 0.6;
  sc.slope_deg = m.slope_deg;
  sc.end = kSettle + m.cycles / m.frequency + kRunOut;
  sc.blocks = {vv::BlockSpec{-0.016, 0.0, 0.032, 0.025, 0.0025, 0.0}};
  char bm[160];
  std::snprintf(bm, sizeof bm, "motion = \"harmonic\"\namplitude = [%.17g, 0.0]\nfrequency = %.17g\nstart = %.17g\ncycles = %d\n",
                m.amplitude, m.frequency, kSettle, m.cycles);
  sc.base_motion = bm;
  const BaseAcceleration a_g(parse_scene(sc.toml(), "newmark_sliding_block"));
  if (moving_base) {
    char pm[200];
    std::snprintf(pm, sizeof pm,
                  "prescribed_acceleration = [%.17g, 0.0]\nprescribed_frequency = %.17g\nprescribed_cycles = %d\n"
                  "prescribed_from = %.17g\n",
                  m.amplitude, m.frequency, m.cycles, kSettle);
    sc.base_motion.clear();
    sc.base_prescribed = pm;
  }
  Simulation sim(parse_scene(sc.toml(), "newmark_sliding_block"));
  const RigidBody& base = sim.state().rigid.bodies[0];
  const RigidBody& b = sim.state().rigid.bodies[1];
  double x0 = b.com.x() - base.com.x();
  Comparison c;
  RunOptions opt;
  opt.probe = [&](const Simulation& s) {
    const double rel = b.com.x() - base.com.x();
    if (s.state().t <= kSettle) x0 = rel;  // the settled position: u = 0 when the base starts
    c.t.push_back(s.state().t);
    c.u.push_back(rel - x0);
  };
  const auto sum = sim.run(opt);
  c.wall_s = sum["wall_time_s"];
  c.effects = sim.effect_names();
  c.seconds = sim.effect_seconds();
  c.permanent = c.u.back();

  const analysis::SlidingBlock reference{kMu, kG, m.slope_deg * std::numbers::pi / 180};
  const auto ref = analysis::newmark_sliding(
      reference, [&](double t, double& ax, double& ay) { const Vec2 a = a_g.at(t); ax = a.x(), ay = a.y(); }, c.t.back(), 1e-4);
  c.reference = ref.permanent;
  c.slips = ref.slips;
  c.downhill = ref.downhill, c.uphill = ref.uphill;
  for (double u : ref.u) c.peak = std::max(c.peak, std::abs(u));
  // The reference at the model's times (linear between its 1e-4 s samples: O(v dt^2 / 8) of the
  // ~0.1 m/s relative speed, 1e-10 m, far below the errors judged).
  std::size_t k = 0;
  for (std::size_t i = 0; i < c.t.size(); ++i) {
    while (k + 2 < ref.t.size() && ref.t[k + 1] < c.t[i]) ++k;
    const double w = std::clamp((c.t[i] - ref.t[k]) / (ref.t[k + 1] - ref.t[k]), 0.0, 1.0);
    c.u_ref.push_back(ref.u[k] + w * (ref.u[k + 1] - ref.u[k]));
    c.history_error = std::max(c.history_error, std::abs(c.u[i] - c.u_ref.back()));
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "verification", case_requirement(SPH_CASE_DIR "/README.md"));
  const bool full = res.full();
  const std::string src = "Newmark (1965) rigid-plastic sliding block, GSL rk8pd with stick-slip events (README)";
  const double yield = kMu * kG;
  std::vector<Motion> motions = {{0, 1.5 * yield, 2}, {0, 1.5 * yield, 4}, {0, 1.5 * yield, 8}};
  // On the 10 deg slope the yield accelerations are g (mu cos - sin) = 4.09 m/s^2 downhill and
  // g (mu cos + sin) = 7.50 m/s^2 uphill: an amplitude half-way slides the block downhill only.
  const double c10 = std::cos(10 * std::numbers::pi / 180), s10 = std::sin(10 * std::numbers::pi / 180);
  const double ratchet = 0.5 * kG * ((kMu * c10 - s10) + (kMu * c10 + s10));
  motions.push_back({10, ratchet, 2, 3});
  // The block: the soft one of verification/flat_stop (100 MPa), whose contact steps are 26 times
  // longer than the aluminium block's (the contact stiffness scales with E, the stable step with
  // 1/sqrt(E)); its contact frequency stays above 1 kHz, far above the 1-8 Hz shaking, so it is as
  // rigid as the reference assumes. The full tier repeats the quick motions with the aluminium block.
  const vv::BlockMaterial soft{2701.3, 1e8, 0.3}, aluminium{};
  struct Series {
    std::string model, label;
    const vv::BlockMaterial* block;
    std::vector<Motion> motions;
  };
  std::vector<Series> series = {{"surface", "surface", &soft, motions}};
  if (full) {
    std::vector<Motion> more = motions;
    more.insert(more.begin() + 3, {{0, 1.5 * yield, 1}, {0, 2.5 * yield, 1}, {0, 2.5 * yield, 2}, {0, 2.5 * yield, 4}});
    series = {{"surface", "surface", &soft, more},
              {"surface", "surface, 69 GPa block", &aluminium, motions},
              {"particles", "particles", &soft, more}};
  }

  std::ofstream tab(res.file("newmark.csv"));
  tab << "series,slope_deg,amplitude,frequency,cycles,permanent_m,reference_m,peak_m,permanent_error,history_error,"
         "reference_downhill_m,reference_uphill_m,slips,wall_s\n";
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> effects;
  nlohmann::json seconds;
  for (const Series& ser : series) {
    const std::string& model = ser.model;
    double worst_perm = 0, worst_hist = 0, uphill_on_slope = 0, slope_perm = 0;
    for (const Motion& m : ser.motions) {
      const Comparison c = run(m, model, *ser.block);
      const double e_perm = std::abs(c.permanent - c.reference) / c.peak, e_hist = c.history_error / c.peak;
      worst_perm = std::max(worst_perm, e_perm);
      worst_hist = std::max(worst_hist, e_hist);
      if (m.slope_deg > 0) {
        slope_perm = std::max(slope_perm, std::abs(c.permanent - c.reference) / std::abs(c.reference));
        // The model's uphill travel on the slope: the largest fall of u below its running maximum.
        double top = 0;
        for (double u : c.u) top = std::max(top, u), uphill_on_slope = std::max(uphill_on_slope, top - u);
      }
      tab << ser.label << ',' << m.slope_deg << ',' << m.amplitude << ',' << m.frequency << ',' << m.cycles << ',' << c.permanent
          << ',' << c.reference << ',' << c.peak << ',' << e_perm << ',' << e_hist << ',' << c.downhill << ',' << c.uphill
          << ',' << c.slips << ',' << c.wall_s << '\n';
      rows.push_back({{"model", ser.label}, {"motion", m.label()}, {"permanent_m", c.permanent}, {"reference_m", c.reference},
                      {"peak_m", c.peak}, {"permanent_error", e_perm}, {"history_error", e_hist}, {"slips", c.slips}});
      std::printf("  %-9s %s: permanent %.5f m (Newmark %.5f, peak %.5f; error %.3f %% of peak), history %.3f %%, %d slips, "
                  "%.1f s\n",
                  ser.label.c_str(), m.label().c_str(), c.permanent, c.reference, c.peak, 100 * e_perm, 100 * e_hist, c.slips,
                  c.wall_s);
      if (&m == &ser.motions.front() && &ser == &series.front()) {
        const std::string h = res.file("history_" + model + ".csv");
        std::ofstream o(h);
        o << "t_s,u_model_m,u_newmark_m\n";
        for (std::size_t i = 0; i < c.t.size(); i += 10) o << c.t[i] << ',' << c.u[i] << ',' << c.u_ref[i] << '\n';
        o.close();
        res.series("history " + model + " (" + m.label() + ")", h);
        effects = c.effects;
        seconds = c.seconds;
      }
    }
    const std::string sfx = " [" + ser.label + "]";
    // 2 % of the peak: the rigid-plastic reference and the model share the friction law and a_g(t);
    // what separates them is the contact's elastic stick (tangential spring, mu M g / k_t ~ 1e-7 m)
    // and the surface model's apparent mu (0.5997 for 0.6 in verification/sliding_block), which
    // shifts the slip by ~ d mu / (A / g - mu) = 0.1 % at A = 1.5 mu g; 2 % bounds both with room.
    res.add({"worst permanent displacement error / peak" + sfx, worst_perm, 0, 0.02, "-", src, Check::at_most});
    res.add({"worst history error / peak" + sfx, worst_hist, 0, 0.02, "-", src, Check::at_most});
    res.add({"permanent displacement error on the 10 deg slope (relative)" + sfx, slope_perm, 0, 0.02, "-", src, Check::at_most});
    // On the slope the reference never moves uphill; the model's elastic contact may recoil by the
    // stretch of its tangential spring. 0.1 mm is 0.2 % of the ratchet's 4.6 cm slip: a tenth of
    // the 2 % the displacements are held to.
    res.add({"uphill travel on the 10 deg slope" + sfx, uphill_on_slope, 0, 1e-4, "m", src, Check::at_most});
  }
  // The two descriptions of a shaken rigid base: the base frame's inertial force (every run above)
  // and the base body itself moving with a_g (prescribed_acceleration), on the flat base at 4 Hz.
  {
    const Motion m = motions[1];
    const Comparison frame = run(m, "surface", soft);
    const Comparison moving = run(m, "surface", soft, true);
    double worst = 0;
    const std::size_t n = std::min(frame.u.size(), moving.u.size());
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(frame.u[i] - moving.u[i]));
    std::printf("  moving base vs base frame (%s): permanent %.6f against %.6f m, worst history difference %.3g m (%.3f %% of peak)\n",
                m.label().c_str(), moving.permanent, frame.permanent, worst, 100 * worst / frame.peak);
    // Both are this solver's solution of one problem; what separates them is the contact seeing a
    // moving base (its particles' velocities, the neighbour list) and the base's drift integrated
    // at the kicks (O(dt) in its position): far below the 2 % each holds against Newmark.
    res.add({"moving base vs base frame: worst history difference / peak (flat, 4 Hz)", worst / frame.peak, 0, 0.02, "-",
             "the same run with forces.base_motion (the base frame)", Check::at_most});
    res.add({"moving base: permanent displacement (flat, 4 Hz)", moving.permanent, frame.permanent, 0, "m",
             "the base-frame run", Check::info});
  }
  tab.close();
  res.series("newmark", res.file("newmark.csv"));
  res.effects(effects, seconds);
  res.extra()["table"] = rows;
  return res.write();
}
