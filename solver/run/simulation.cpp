#include "core/parallel.hpp"
#include "run/simulation.hpp"

#include "core/count_limits.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "output/bodies_csv.hpp"
#include "output/vtk_output.hpp"
#include "rigid/rigid_bodies.hpp"
#include "run/effect_registry.hpp"
#include "run/progress.hpp"
#include "soil/lattice.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>
#include <sstream>

namespace sph {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }
}  // namespace

void request_stop() { g_stop = true; }

template <class F>
void Simulation::timed(const std::string& what, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  seconds_[what] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A scene that fixes run.threads gets exactly that many; otherwise the governor chooses, step by
// step, between all the threads OpenMP offers (OMP_NUM_THREADS) and one.
static int set_thread_limit(const Scene& s) {
  if (s.threads > 0) omp_set_num_threads(s.threads);
  return s.threads > 0 ? 1 : omp_get_max_threads();
}

Simulation::Simulation(const Scene& scene)
    : scene_(scene), skin_(scene.neighbour_skin), governor_(set_thread_limit(scene_)) {
  effects_ = make_effects(scene_);
  if (!scene_.soil.empty()) {
    fill_soil(scene_, state_.soil);
    state_.kernel.emplace(scene_.h_over_dx * scene_.soil_spacing);
  }
  for (auto& e : effects_) {
    e->initialise(state_);
    release_ = std::max(release_, e->release_time());
  }
  for (const auto& b : state_.rigid.bodies)
    if (std::isfinite(b.release_time)) release_ = std::max(release_, b.release_time);
  rigid_ = find_effect<RigidBodiesEffect>();
  if (rigid_) rigid_->begin_step(state_);
  compute_forces();
  compute_fast_forces();

  const double stable = stable_dt();
  if (scene_.fixed_dt > 0) {
    if (scene_.fixed_dt > stable) {
      std::ostringstream o;
      o << scene_.file << ": key 'time.dt' = " << scene_.fixed_dt << " s is above the stable limit " << stable
        << " s (CFL with the elastic wave speed, contact stiffness and damping); use time.dt <= " << stable
        << " s or omit it for an adaptive step";
      throw InputError(o.str());
    }
    state_.dt = scene_.fixed_dt;
  } else {
    if (!std::isfinite(stable))
      throw InputError(scene_.file + ": no effect limits the time step (nothing moves?); set time.dt");
    state_.dt = stable;
    if (std::isfinite(scene_.end_time))  // stop_at_rest without end: the rest test ends it
      if (auto why = exceeds(scene_.end_time, "s", scene_.end_time / stable, count_limits().steps,
                             "time steps at the initial stable step")) {
        std::ostringstream o;
        o << scene_.file << ": key 'time.end': " << *why << " (stable step " << stable << " s)";
        throw InputError(o.str());
      }
  }
  dt0_ = state_.dt;
  for (const auto& e : effects_) energy_guard_ = energy_guard_ && !e->adds_energy();
}

Simulation::~Simulation() = default;

std::vector<std::string> Simulation::effect_names() const {
  std::vector<std::string> n;
  for (const auto& e : effects_) n.push_back(e->name());
  return n;
}

double Simulation::stable_dt(bool fast) const {
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& e : effects_)
    if (e->fast() == fast) dt = std::min(dt, e->stable_dt(state_));
  return dt;
}

// The step: the slow limit (soil CFL, soil contact, damping); without one (a scene of bodies
// only) the fast limit, and then nothing is sub-cycled.
double Simulation::stable_dt() const {
  const double slow = stable_dt(false);
  return std::isfinite(slow) ? slow : stable_dt(true);
}

int Simulation::substeps() const {
  const double fast = stable_dt(true);
  if (!std::isfinite(fast) || fast >= state_.dt) return 1;
  return static_cast<int>(std::ceil(state_.dt / fast));
}

// Slow forces, once per step: everything but the fast (sub-cycled) effects. The neighbour list is
// padded by a Verlet skin and rebuilt only when the points moved too far for it (run.neighbour_skin).
void Simulation::compute_forces() {
  double cutoff = 0;
  for (const auto& e : effects_) cutoff = std::max(cutoff, e->interaction_radius(state_));
  // Bodies move during the next step while this list serves their sub-steps: their travel in a
  // step, at twice the fastest particle's speed (a contact or a release can speed a body up within
  // the step; the soil's positions are checked exactly at the next call).
  double v2 = 0;
  for (const auto& v : state_.rigid.particles.v) v2 = std::max(v2, v.squaredNorm());
  const double travel = 2.0 * std::sqrt(v2) * state_.dt;
  timed("neighbour_search", [&] {
    state_.rebuild_neighbours = cutoff > 0 && skin_.stale(state_.soil.x, state_.rigid.particles.x, cutoff, travel);
    if (state_.rebuild_neighbours) state_.neighbour_skin = skin_.skin_for(cutoff, travel);
  });
  for (auto& e : effects_) timed(e->name(), [&] { e->prepare(state_); });
  timed("neighbour_search", [&] {
    if (state_.rebuild_neighbours) {
      state_.build_neighbours(cutoff + state_.neighbour_skin);
      skin_.built(state_.soil.x, state_.rigid.particles.x, cutoff, state_.neighbour_skin);
      state_.rebuild_neighbours = false;  // the list is current: a later prepare() refreshes fields only
    } else {
      state_.refresh_kernel_pairs();
    }
  });
  auto& acc = state_.soil.a;
#pragma omp parallel for schedule(static) if(acc.size() >= kMinParallel)
  for (std::size_t a = 0; a < acc.size(); ++a) acc[a].setZero();
  for (auto& b : state_.rigid.bodies) {
    b.force.setZero();
    b.torque = 0;
  }
  for (auto& e : effects_)
    if (!e->fast()) timed(e->name(), [&] { e->forces(state_); });
}

// Fast forces on the bodies, every sub-step: stiff contacts, gravity and damping of the bodies.
void Simulation::compute_fast_forces() {
  if (state_.rigid.empty()) return;
  for (auto& b : state_.rigid.bodies) {
    b.force_fast.setZero();
    b.torque_fast = 0;
  }
  for (auto& f : state_.rigid.particles.f) f.setZero();
  state_.rigid.fast = true;
  for (auto& e : effects_)
    timed(e->name(), [&] {
      e->body_forces(state_);
      if (e->fast()) e->forces(state_);
    });
  state_.rigid.fast = false;
}

void Simulation::kick(double half_dt) {
  timed("integration", [&] {
    auto& soil = state_.soil;
#pragma omp parallel for schedule(static) if(soil.size() >= kMinParallel)
    for (std::size_t a = 0; a < soil.size(); ++a) soil.v[a] += half_dt * soil.a[a];
  });
  for (auto& e : effects_) timed(e->name(), [&] { e->kick(state_, half_dt); });
}

void Simulation::drift(double dt) {
  timed("integration", [&] {
    auto& soil = state_.soil;
#pragma omp parallel for schedule(static) if(soil.size() >= kMinParallel)
    for (std::size_t a = 0; a < soil.size(); ++a) soil.x[a] += dt * soil.v[a];
  });
  for (auto& e : effects_) timed(e->name(), [&] { e->drift(state_, dt); });
}

// One leapfrog step of the soil with the rigid bodies sub-cycled inside it: the soil kicks with its
// forces at the ends of the step; the bodies take m sub-steps, m = ceil(dt / dt_fast), each kicked
// by the fast forces of that sub-step (stiff block contacts, gravity and damping of the bodies) plus
// the slow ones (the soil's contact and stress on them, computed once per step at its start) held
// constant over the step. The slow forces are not delivered as impulses at the step's ends
// (r-RESPA, Tuckerman, Berne & Martyna 1992): a body in a stiff frictional contact took every such
// impulse as a blow at its contact frequency (omega dt > 2 is why it is sub-cycled), and a contact
// near its Coulomb limit slipped a little at each: a wall held by its base below the limit crept
// at ~0.1 mm/s (validation/six_block_collapse). Held constant, a steady load is a steady load. Both
// sides still receive the same impulse over the step to first order (the bodies a half step later),
// and with m = 1 the step is the plain leapfrog but for that lag.
void Simulation::step() {
  const double dt = state_.dt;
  const int m = rigid_ ? substeps() : 1;
  last_substeps_ = m;
  if (rigid_) rigid_->begin_step(state_);
  kick(0.5 * dt);
  for (auto& e : effects_) timed(e->name(), [&] { e->after_kick(state_); });
  for (auto& e : effects_) timed(e->name(), [&] { e->advance(state_, dt); });
  drift(dt);
  if (rigid_) {
    const double t0 = state_.t, h = dt / m;
    state_.dt = h;
    for (int k = 0; k < m; ++k) {
      timed("rigid_bodies", [&] {
        rigid_->kick_bodies(state_, 0.5 * h, false);
        rigid_->move_bodies(state_, h);
      });
      state_.t = t0 + (k + 1) * h;
      compute_fast_forces();
      timed("rigid_bodies", [&] { rigid_->kick_bodies(state_, 0.5 * h, k + 1 == m); });
    }
    state_.dt = dt;
    state_.t = t0;
  }
  state_.t += dt;
  ++state_.step;
  if (scene_.remove_escaped) remove_escaped();
  compute_forces();
  kick(0.5 * dt);
  if (scene_.fixed_dt <= 0) state_.dt = stable_dt();
  timed("guards", [&] {
    check_guards();
    if (state_.step % 10 == 0) check_energy();
  });
}

double Simulation::kinetic_energy() const {
  double e = 0;
  const auto& soil = state_.soil;
  for (std::size_t a = 0; a < soil.size(); ++a) e += 0.5 * soil.m[a] * soil.v[a].squaredNorm();
  // A prescribed body's motion is imposed from outside (a source, like the work it does): not counted.
  for (const auto& b : state_.rigid.bodies)
    if (!b.prescribed) e += 0.5 * (b.mass * b.vel.squaredNorm() + b.inertia * b.omega * b.omega);
  return e;
}

nlohmann::json Simulation::energies() const {
  nlohmann::json j;
  j["kinetic"] = kinetic_energy();
  for (const auto& e : effects_) {
    const double p = e->potential_energy(state_);
    if (p != 0.0) j[e->name()] = p;
  }
  return j;
}

nlohmann::json Simulation::effect_seconds() const { return nlohmann::json(seconds_); }

nlohmann::json Simulation::summary(const std::string& status, const std::string& diagnosis) const {
  nlohmann::json j;
  j["scene"] = scene_.file;
  j["status"] = status;
  if (!diagnosis.empty()) j["diagnosis"] = diagnosis;
  j["final_time_s"] = state_.t;
  j["steps"] = state_.step;
  j["dt_s"] = state_.dt;
  j["body_substeps"] = last_substeps_;
  j["wall_time_s"] = wall_;
  j["threads"] = scene_.threads > 0 ? scene_.threads : governor_.max_threads();
  if (governor_.max_threads() > 1) j["thread_governor"] = governor_.summary();
  j["effects"] = effect_names();
  j["effect_seconds"] = effect_seconds();
  j["energies_J_per_m"] = energies();
  j["particles"] = {{"soil", state_.soil.size()}, {"boundary", state_.rigid.particles.size()},
                    {"ghosts", state_.ghosts.size()}, {"bodies", state_.rigid.bodies.size()}};
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& b : state_.rigid.bodies)
    bodies.push_back({{"name", b.name}, {"centre_m", {b.com.x(), b.com.y()}}, {"angle_rad", b.angle},
                      {"velocity_m_per_s", {b.vel.x(), b.vel.y()}}, {"angular_velocity_rad_per_s", b.omega}});
  if (!bodies.empty()) j["bodies"] = bodies;
  if (scene_.stop_at_rest)
    j["stop_at_rest"] = {{"reached", at_rest_}, {"kinetic_energy_peak_J_per_m", ke_peak_},
                         {"rest_fraction", scene_.rest_fraction}, {"rest_after_s", scene_.rest_after},
                         {"rest_window_s", scene_.rest_window}, {"peak_since_s", release_}};
  if (scene_.remove_escaped)
    j["removed_particles"] = {{"count", removed_}, {"ids", removed_ids_},
                              {"note", "soil particles that left [domain] and were removed (run.remove_escaped); ids: the first " +
                                           std::to_string(kRemovedIdsListed)}};
  const double psteps = static_cast<double>(state_.step) *
                        static_cast<double>(state_.soil.size() + state_.rigid.particles.size());
  j["particle_steps_per_s"] = wall_ > 0 ? psteps / wall_ : 0.0;
  return j;
}

nlohmann::json Simulation::run(const RunOptions& opt) {
  const double end = opt.end_time >= 0 ? opt.end_time : scene_.end_time;
  std::unique_ptr<FrameWriter> frames;
  if (!opt.out_dir.empty() && scene_.write_vtk) frames = std::make_unique<FrameWriter>(opt.out_dir, frames_);
  std::unique_ptr<BodiesCsv> bodies;
  if (!opt.out_dir.empty() && !state_.rigid.empty()) bodies = std::make_unique<BodiesCsv>(opt.out_dir, resumed_);
  auto output = [&] {
    if (frames) frames->write(state_, scene_);
    if (bodies) bodies->write(state_);
  };
  auto write_summary = [&](const nlohmann::json& j) {
    if (opt.out_dir.empty()) return;
    write_atomically((std::filesystem::path(opt.out_dir) / "summary.json").string(),
                     [&](std::ostream& o) { o << j.dump(2) << '\n'; });
  };
  Progress progress(opt.progress, state_.t, end);
  const auto t0 = std::chrono::steady_clock::now();
  auto clock = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const double cadence = scene_.output_every > 0 ? scene_.output_every : std::numeric_limits<double>::infinity();
  double& next_frame = next_frame_;
  if (opt.handle_signals) {
    g_stop = false;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
  }
  struct RestoreSignals {
    bool on;
    ~RestoreSignals() {
      if (on) {
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
      }
    }
  } restore_signals{opt.handle_signals};
  try {
    if (!resumed_) {
      output();
      next_frame = state_.t + cadence;
    }
    struct ReleaseThreads {
      const ThreadGovernor& g;
      ~ReleaseThreads() { g.release(); }
    } release_threads{governor_};
    // Stop within half a step of the end time rather than overshoot by a full one.
    while (state_.t + 0.5 * state_.dt < end) {
      governor_.before_step();
      const auto s0 = std::chrono::steady_clock::now();
      step();
      governor_.after_step(std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
      if (opt.probe) opt.probe(*this);
      if ((frames || bodies) && state_.t + 0.5 * state_.dt >= next_frame) {
        output();
        next_frame += cadence;
      }
      progress.update(state_.t, state_.step);
      if (opt.stop_when && opt.stop_when(*this)) break;
      if (scene_.stop_at_rest) {
        // run.stop_at_rest: the kinetic energy after rest_after below rest_fraction of its peak since
        // the last release; the motion of a settling phase before it is not the one awaited.
        const double ke = kinetic_energy();
        if (state_.t >= release_) ke_peak_ = std::max(ke_peak_, ke);
        // Below the fraction for rest_window on end: the turning point of an oscillation, where
        // the kinetic energy dips to ~0 for an instant, is not rest.
        const bool quiet = state_.t >= scene_.rest_after && ke_peak_ > 0 && ke < scene_.rest_fraction * ke_peak_;
        if (!quiet) quiet_since_ = NAN;
        else if (std::isnan(quiet_since_)) quiet_since_ = state_.t;
        if (quiet && state_.t - quiet_since_ >= scene_.rest_window) {
          at_rest_ = true;
          break;
        }
      }
      if (opt.handle_signals && g_stop) {
        wall_ = clock();
        progress.finish();
        if (frames) frames_ = frames->list();
        const std::string ck = (std::filesystem::path(opt.out_dir) / "checkpoint.bin").string();
        if (!opt.out_dir.empty()) save_checkpoint(ck);
        nlohmann::json j = summary("interrupted", "stopped by a signal after step " + std::to_string(state_.step) +
                                                      "; resume with: sph run SCENE --resume " + opt.out_dir);
        write_summary(j);
        return j;
      }
    }
    if (frames && frames->last_time() < state_.t) frames->write(state_, scene_);
    if (bodies && bodies->last_time() < state_.t) bodies->write(state_);
  } catch (const RunAborted& e) {
    wall_ = clock();
    progress.finish();
    write_summary(summary("aborted", e.what()));
    throw;
  }
  wall_ = clock();
  progress.finish();
  const nlohmann::json j = summary("completed", "");
  write_summary(j);
  return j;
}

}  // namespace sph
