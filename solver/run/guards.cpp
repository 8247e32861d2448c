// The run-time guards of the time loop (Simulation's check_guards, check_energy, total_energy) and
// the removal of escaped soil particles: what stops a run that went wrong, with its diagnosis.
#include "run/simulation.hpp"

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "rigid/rigid_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sph {

double Simulation::total_energy() const {
  double e = kinetic_energy();
  for (const auto& ef : effects_) e += ef->potential_energy(state_);
  return e;
}

// Energy guard: without a source, the total energy (kinetic + gravity + elastic + contact) cannot
// grow. A trip means it rose by more than half the largest mechanical energy seen so far (S), far
// beyond the O(dt^2) drift of a sound run and far below what a blow-up produces.
void Simulation::check_energy() {
  if (!energy_guard_) return;
  double gravity = 0;
  for (const auto& e : effects_)
    if (e->name() == "gravity") gravity = e->potential_energy(state_);
  const double total = total_energy();
  if (std::isnan(energy0_)) {
    energy0_ = total;
    gravity0_ = gravity;
    gravity_scale_ = std::abs(gravity);
  }
  // S: the largest mechanical energy in play so far, stored (kinetic, elastic, contact) or released by
  // gravity; a start-up transient (a body released mid-step) is then judged against what moved it.
  energy_scale_ = std::max({energy_scale_, total - gravity, std::abs(gravity - gravity0_)});
  const double floor = 1e-9 * gravity_scale_ + 1e-300;  // round-off of a gravity energy with an arbitrary datum
  if (total - energy0_ > 0.5 * energy_scale_ + floor) {
    std::size_t worst = 0;
    for (std::size_t a = 1; a < state_.soil.size(); ++a)
      if (state_.soil.v[a].squaredNorm() > state_.soil.v[worst].squaredNorm()) worst = a;
    std::ostringstream o;
    o << "guard 'energy growth': total energy rose by " << total - energy0_ << " J/m at t = " << state_.t
      << " s (bound: half the largest mechanical energy seen, " << 0.5 * energy_scale_ << " J/m)";
    if (!state_.soil.v.empty())
      o << "; fastest soil particle " << state_.soil.id[worst] << " at (" << state_.soil.x[worst].x() << ", "
        << state_.soil.x[worst].y() << ") m, |v| = " << state_.soil.v[worst].norm() << " m/s";
    o << "; likely cause: an unstable time step (lower time.cfl) or too stiff a contact";
    throw RunAborted(o.str());
  }
}

// Cheap checks every step: a non-finite field or a particle outside the domain ends the run with a
// diagnosis rather than letting NaN spread into the output.
void Simulation::check_guards() const {
  const auto& soil = state_.soil;
  const Vec2 lo = scene_.domain_min, hi = scene_.domain_max;
  auto finite = [&](std::size_t a) {
    const Stress& s = soil.s[a];
    return soil.x[a].allFinite() && soil.v[a].allFinite() && std::isfinite(s.xx) && std::isfinite(s.yy) &&
           std::isfinite(s.xy) && std::isfinite(s.zz) && std::isfinite(soil.rho[a]);
  };
  auto inside = [&](std::size_t a) {
    const Vec2& x = soil.x[a];
    return !(x.x() < lo.x() || x.y() < lo.y() || x.x() > hi.x() || x.y() > hi.y());
  };
  // The first offending particle (lowest index, whatever the thread count) is the one reported.
  const std::size_t n = soil.size();
  std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if(n >= kMinParallel)
  for (std::size_t a = 0; a < n; ++a)
    if (!finite(a) || !inside(a)) bad = std::min(bad, a);
  if (bad < n && !finite(bad)) {
    std::ostringstream o;
    o << "guard 'non-finite': soil particle " << soil.id[bad] << " near (" << soil.x0[bad].x() << ", " << soil.x0[bad].y()
      << ") m (initial position) has a NaN/Inf field at t = " << state_.t << " s, step " << state_.step
      << "; likely cause: time step too large (lower time.cfl) or missing stabilisation "
         "(effects stabilisation.artificial_viscosity)";
    throw RunAborted(o.str());
  }
  if (bad < n) {
    const Vec2& x = soil.x[bad];
    std::ostringstream o;
    o << "guard 'left the domain': soil particle " << soil.id[bad] << " is at (" << x.x() << ", " << x.y()
      << ") m at t = " << state_.t << " s, outside [domain] min/max; likely cause: an instability "
         "(lower time.cfl), a domain too small for the run-out (enlarge domain.max/min), or a stray grain "
         "(run.remove_escaped = true removes and counts those)";
    throw RunAborted(o.str());
  }
  if (state_.dt < 1e-4 * dt0_) {
    std::ostringstream o;
    o << "guard 'time-step floor': dt = " << state_.dt << " s fell below 1e-4 of the initial " << dt0_
      << " s at t = " << state_.t << " s; likely cause: a particle or body accelerating without bound";
    throw RunAborted(o.str());
  }
  // A moving body's particle outside the domain: the same guard as a soil particle's.
  const auto& P = state_.rigid.particles;
  for (const auto& b : state_.rigid.bodies) {
    if (b.wall()) continue;
    for (std::size_t i = b.first; i < b.first + b.count; ++i) {
      const Vec2& x = P.x[i];
      if (!(x.x() < lo.x() || x.y() < lo.y() || x.x() > hi.x() || x.y() > hi.y())) continue;
      std::ostringstream o;
      o << "guard 'left the domain': body '" << b.name << "' has a particle at (" << x.x() << ", " << x.y()
        << ") m at t = " << state_.t << " s, outside [domain] min/max (its centre at (" << b.com.x() << ", "
        << b.com.y() << ") m, speed " << b.vel.norm() << " m/s); likely cause: an instability (lower time.cfl or "
        << "[contact] dt_factor) or a domain too small for the run-out (enlarge domain.max/min)";
      throw RunAborted(o.str());
    }
  }
  for (const auto& b : state_.rigid.bodies)
    if (!b.com.allFinite() || !b.vel.allFinite() || !std::isfinite(b.angle) || !std::isfinite(b.omega)) {
      std::ostringstream o;
      o << "guard 'non-finite': body '" << b.name << "' has a NaN/Inf state at t = " << state_.t
        << " s; likely cause: contact stiffness too high for the time step (lower time.cfl)";
      throw RunAborted(o.str());
    }
}

// run.remove_escaped: soil particles outside the domain (finite ones: a NaN is an instability and
// stays for its guard) are taken out before the forces of the new positions, so the neighbour list,
// the images and every effect see the remaining particles only. The energy guard's reference moves
// by the energy the removed particles carried (a particle that fell out of the bottom had gravity
// energy below the datum: removing it must not read as energy growth).
void Simulation::remove_escaped() {
  auto& soil = state_.soil;
  const Vec2 lo = scene_.domain_min, hi = scene_.domain_max;
  auto out = [&](std::size_t a) {
    const Vec2& x = soil.x[a];
    return x.allFinite() && (x.x() < lo.x() || x.y() < lo.y() || x.x() > hi.x() || x.y() > hi.y());
  };
  std::size_t n_out = 0;
  for (std::size_t a = 0; a < soil.size(); ++a) n_out += out(a) ? 1 : 0;
  if (n_out == 0) return;
  const double before = total_energy();
  double gravity_before = 0;
  for (const auto& e : effects_)
    if (e->name() == "gravity") gravity_before = e->potential_energy(state_);
  const std::size_t old_count = soil.size();
  std::vector<std::size_t> new_index(old_count, Effect::kRemoved);
  std::size_t k = 0;
  for (std::size_t a = 0; a < old_count; ++a) {
    if (out(a)) {
      if (removed_ids_.size() < kRemovedIdsListed) removed_ids_.push_back(soil.id[a]);
      ++removed_;
      continue;
    }
    new_index[a] = k;
    if (k != a) {
      soil.x[k] = soil.x[a]; soil.v[k] = soil.v[a]; soil.a[k] = soil.a[a]; soil.x0[k] = soil.x0[a];
      soil.m[k] = soil.m[a]; soil.rho[k] = soil.rho[a]; soil.drho[k] = soil.drho[a]; soil.s[k] = soil.s[a];
      soil.d[k] = soil.d[a]; soil.plastic_strain[k] = soil.plastic_strain[a]; soil.id[k] = soil.id[a];
      soil.material[k] = soil.material[a];
    }
    ++k;
  }
  soil.resize(k);
  for (auto& e : effects_) e->soil_removed(state_, new_index, old_count);
  if (!std::isnan(energy0_)) {
    energy0_ += total_energy() - before;
    for (const auto& e : effects_)
      if (e->name() == "gravity") gravity0_ += e->potential_energy(state_) - gravity_before;
  }
  // The size changed, so compute_forces rebuilds the neighbour list and the images (VerletSkin::stale).
}

}  // namespace sph
