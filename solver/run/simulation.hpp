#pragma once
// The time loop: leapfrog (kick-drift-kick) over the effects a scene names, with the shared
// neighbour search, the stable time step, run-time guards, output cadence and progress.
#include "neighbours/verlet_skin.hpp"
#include "state/effect.hpp"
#include "run/thread_governor.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sph {

class RigidBodiesEffect;

struct RunOptions {
  std::string out_dir;          // empty: no files
  bool progress = true;         // on a terminal only
  double end_time = -1;         // < 0: the scene's
  std::function<void(const class Simulation&)> probe;          // after every step
  std::function<bool(const class Simulation&)> stop_when;      // early stop (e.g. at rest)
  bool handle_signals = false;  // SIGINT/SIGTERM: finish the step, checkpoint, stop ("interrupted")
};

// Set by SIGINT/SIGTERM while a run handles signals; the run stops cleanly after the current step.
void request_stop();

class Simulation {
 public:
  explicit Simulation(const Scene& scene);
  ~Simulation();

  const Scene& scene() const { return scene_; }
  State& state() { return state_; }
  const State& state() const { return state_; }
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  std::vector<std::string> effect_names() const;
  template <class T> T* find_effect() const {
    for (const auto& e : effects_)
      if (auto p = dynamic_cast<T*>(e.get())) return p;
    return nullptr;
  }

  double stable_dt() const;
  // Sub-steps of the rigid bodies in the current step (1 when nothing stiff needs sub-cycling).
  int substeps() const;
  void step();
  // Runs to the end time (or until stop_when); writes frames, the .pvd collection and summary.json.
  // A guard trip throws RunAborted after the summary (with the diagnosis) is on disk.
  nlohmann::json run(const RunOptions& options);

  double kinetic_energy() const;
  std::size_t neighbour_builds() const { return skin_.builds(); }  // list rebuilds so far (Verlet skin)
  nlohmann::json energies() const;
  nlohmann::json effect_seconds() const;
  nlohmann::json summary(const std::string& status, const std::string& diagnosis) const;

  // Exact state (all arrays, bodies, effect history, output bookkeeping) for a bit-identical resume.
  void save_checkpoint(const std::string& path) const;
  void restore_checkpoint(const std::string& path);

 private:
  void compute_forces();
  void compute_fast_forces();
  double stable_dt(bool fast) const;
  void kick(double half_dt);
  void drift(double dt);
  void check_guards() const;
  void check_energy();
  double total_energy() const;
  template <class F> void timed(const std::string& what, F&& f);

  Scene scene_;
  State state_;
  VerletSkin skin_;
  ThreadGovernor governor_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::map<std::string, double> seconds_;
  double wall_ = 0;
  double dt0_ = 0;                 // initial step, for the time-step floor guard
  double energy0_ = NAN, energy_scale_ = 0, gravity_scale_ = 0, gravity0_ = 0;
  bool energy_guard_ = true;
  bool resumed_ = false;
  RigidBodiesEffect* rigid_ = nullptr;
  int last_substeps_ = 1;
  double next_frame_ = 0;
  std::vector<std::pair<double, int>> frames_;  // restored output bookkeeping
  void remove_escaped();
  double ke_peak_ = 0;        // run.stop_at_rest: the largest kinetic energy since release_
  double quiet_since_ = NAN;  // run.stop_at_rest: since when the kinetic energy has been below the fraction
  double release_ = 0;        // the last release: a held body let go, a settling phase's end (s)
  bool at_rest_ = false;
  std::size_t removed_ = 0;   // run.remove_escaped: soil particles removed so far
  std::vector<int> removed_ids_;
  static constexpr std::size_t kRemovedIdsListed = 100;  // the summary lists the first ids, counts all
};

}  // namespace sph
