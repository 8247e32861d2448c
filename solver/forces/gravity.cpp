#include "core/parallel.hpp"
#include "forces/gravity.hpp"

namespace sph {

void Gravity::forces(State& s) {
  auto& soil = s.soil;
#pragma omp parallel for schedule(static) if(soil.size() >= kMinParallel)
  for (std::size_t a = 0; a < soil.size(); ++a) soil.a[a] += g_;
}

void Gravity::body_forces(State& s) {
  for (auto& b : s.rigid.bodies) b.force_fast += b.mass * g_;  // only moving bodies are kicked
}

double Gravity::potential_energy(const State& s) const {
  double e = 0;
  for (std::size_t a = 0; a < s.soil.size(); ++a) e -= s.soil.m[a] * g_.dot(s.soil.x[a]);
  for (const auto& b : s.rigid.bodies)
    if (!b.kinematic()) e -= b.mass * g_.dot(b.com);  // held bodies too: they fall once released
  return e;
}

}  // namespace sph
