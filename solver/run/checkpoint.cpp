// Checkpoint and resume of a Simulation: the exact state (all arrays, bodies, effect history, the
// time loop's own bookkeeping) so that a resumed run continues bit-identically.
#include "run/simulation.hpp"

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/binary.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace sph {

static constexpr char kMagic[8] = {'S', 'P', 'H', 'C', 'K', 'P', 'T', '4'};  // 4: with the rest window's quiet time

static std::uint64_t scene_fingerprint(const Scene& s) {
  std::ostringstream o;
  o << *s.root;
  return std::hash<std::string>{}(o.str());
}

void Simulation::save_checkpoint(const std::string& path) const {
  write_atomically(path, [&](std::ostream& o) {
    using binary::put;
    o.write(kMagic, sizeof kMagic);
    put(o, scene_fingerprint(scene_));
    put(o, state_.t); put(o, state_.dt); put(o, state_.step);
    const auto& s = state_.soil;
    put(o, s.x); put(o, s.v); put(o, s.a); put(o, s.x0); put(o, s.m); put(o, s.rho); put(o, s.drho);
    put(o, s.s); put(o, s.d); put(o, s.plastic_strain); put(o, s.id); put(o, s.material);
    put(o, static_cast<std::uint64_t>(state_.rigid.bodies.size()));
    for (const auto& b : state_.rigid.bodies) {
      put(o, b.com); put(o, b.vel); put(o, b.angle); put(o, b.omega); put(o, b.force); put(o, b.torque);
      put(o, b.force_fast); put(o, b.torque_fast);
    }
    const auto& p = state_.rigid.particles;
    put(o, p.x); put(o, p.v); put(o, p.f);
    put(o, dt0_); put(o, energy0_); put(o, energy_scale_); put(o, gravity_scale_); put(o, gravity0_); put(o, next_frame_);
    put(o, ke_peak_); put(o, quiet_since_); put(o, removed_); put(o, removed_ids_);
    std::vector<double> ft;
    std::vector<int> fk;
    for (const auto& [t, k] : frames_) { ft.push_back(t); fk.push_back(k); }
    put(o, ft); put(o, fk);
    put(o, state_.ghosts.source);
    state_.neighbours.save(o);
    skin_.save(o);
    for (const auto& e : effects_) {
      std::ostringstream blob;
      e->save(blob);
      put(o, e->name());
      put(o, blob.str());
    }
  });
}

void Simulation::restore_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": no checkpoint here (was the run interrupted with a checkpoint?)");
  char magic[8];
  if (!in.read(magic, sizeof magic) || !std::equal(magic, magic + 8, kMagic))
    throw InputError(path + ": not a checkpoint of this solver");
  try {
    using binary::get;
    std::uint64_t fp = 0;
    get(in, fp);
    if (fp != scene_fingerprint(scene_))
      throw InputError(path + ": the checkpoint was written for a different scene than " + scene_.file);
    get(in, state_.t); get(in, state_.dt); get(in, state_.step);
    auto& s = state_.soil;
    get(in, s.x); get(in, s.v); get(in, s.a); get(in, s.x0); get(in, s.m); get(in, s.rho); get(in, s.drho);
    get(in, s.s); get(in, s.d); get(in, s.plastic_strain); get(in, s.id); get(in, s.material);
    std::uint64_t nb = 0;
    get(in, nb);
    if (nb != state_.rigid.bodies.size()) throw InputError(path + ": body count differs from the scene's");
    for (auto& b : state_.rigid.bodies) {
      get(in, b.com); get(in, b.vel); get(in, b.angle); get(in, b.omega); get(in, b.force); get(in, b.torque);
      get(in, b.force_fast); get(in, b.torque_fast);
    }
    auto& p = state_.rigid.particles;
    get(in, p.x); get(in, p.v); get(in, p.f);
    get(in, dt0_); get(in, energy0_); get(in, energy_scale_); get(in, gravity_scale_); get(in, gravity0_); get(in, next_frame_);
    get(in, ke_peak_); get(in, quiet_since_); get(in, removed_); get(in, removed_ids_);
    std::vector<double> ft;
    std::vector<int> fk;
    get(in, ft); get(in, fk);
    frames_.clear();
    for (std::size_t k = 0; k < ft.size() && k < fk.size(); ++k) frames_.emplace_back(ft[k], fk[k]);
    {
      auto& g = state_.ghosts;
      get(in, g.source);
      const std::size_t n = g.source.size();
      g.x.resize(n); g.v.resize(n); g.m.resize(n); g.rho.resize(n); g.s.resize(n);
    }
    state_.neighbours.restore(in);
    skin_.restore(in);
    state_.neighbour_skin = skin_.skin();  // the padding of the restored list
    for (auto& e : effects_) {
      std::string name, blob;
      get(in, name); get(in, blob);
      if (name != e->name()) throw InputError(path + ": effect list differs from the scene's");
      std::istringstream is(blob);
      e->restore(is);
    }
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(path + ": " + e.what());
  }
  // The image layers (restored by their effects) take the restored fields; the list is the one
  // the run was interrupted with. Accelerations were restored (recomputing them would use the
  // end-of-step velocities, not the half-step ones they came from).
  state_.rebuild_neighbours = false;
  for (auto& e : effects_) e->prepare(state_);
  state_.refresh_kernel_pairs();
  resumed_ = true;
}

}  // namespace sph
