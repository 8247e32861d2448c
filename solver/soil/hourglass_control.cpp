#include "core/parallel.hpp"
#include "soil/hourglass_control.hpp"

#include "core/error.hpp"
#include "io/binary.hpp"
#include "soil/linear_elastic.hpp"
#include "soil/sph_neighbour.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

HourglassControl::HourglassControl(const Scene& scene) {
  Keys k = scene.section("hourglass");
  xi_ = k.number("coefficient", "-", {0.0, 20.0, true, false});
  k.finish();
  const std::string me = scene.file + ": effect 'stabilisation.hourglass'";
  if (scene.soil.empty()) throw InputError(me + " needs soil ([[soil]])");
  if (!scene.has_effect("soil.elastic"))
    throw InputError(me + " needs the elastic soil 'soil.elastic' (its penalty uses the elastic shear modulus, "
                          "which would stiffen plastic flow)");
  if (!scene.corrected_velocity_gradient)
    throw InputError(me + " needs [kernel] velocity_gradient = \"corrected\" (the plain SPH gradient misreads a "
                          "linear field near a free surface, and the penalty would resist that motion)");
  shear_.assign(scene.materials.size(), 0.0);
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    shear_[m] = ElasticModuli::from_young_poisson(scene.materials[m].young, scene.materials[m].poisson).shear;
}

void HourglassControl::initialise(State& st) {
  acc_.assign(st.soil.size(), Vec2::Zero());
  last_step_ = st.step;
}

void HourglassControl::forces(State& st) {
  auto& soil = st.soil;
  const std::size_t ns = soil.size();
  const KernelPairs& P = current_pairs(st);
  // Integrate once per step (the step's velocities and velocity gradients, SoilContinuum::advance),
  // not at the forces before the first step, nor again if the forces are re-evaluated; the
  // stiffness for stable_dt is taken at every evaluation, the first included.
  const bool integrate = st.step > last_step_;
  const double dt = st.dt;
  double kmax = 0;
  const auto gradient = [&](std::size_t a) {
    const StrainRate& d = soil.d[a];
    return (Eigen::Matrix2d() << d.xx, d.xy + d.spin, d.xy - d.spin, d.yy).finished();
  };
#pragma omp parallel for schedule(static) reduction(max : kmax) if(ns >= kMinParallel)
  for (std::size_t a = 0; a < ns; ++a) {
    const Eigen::Matrix2d La = gradient(a);
    const Vec2 va = soil.v[a];
    const double Ga = shear_[static_cast<std::size_t>(soil.material[a])];
    Vec2 sum = Vec2::Zero();
    double weight = 0;
    for_each_sph_pair(st, P, a, [&](const SphNeighbour& nb, const Vec2& xab, double dwr, std::uint32_t b) {
      if (b >= ns) return;  // wall and periodic images: soil pairs only
      // The pair's modulus and weight are symmetric in a, b: each term is antisymmetric.
      const double w = 0.5 * (Ga + shear_[static_cast<std::size_t>(soil.material[b])]) * (nb.m / nb.rho) * dwr;
      weight -= w;
      if (!integrate) return;
      // The gradients belong to the step's start (x^n = x^{n+1} - dt v, the drift): there a
      // linear field has e = 0 exactly.
      const Vec2 vab = va - *nb.v;
      const Vec2 e = vab - 0.5 * (La + gradient(b)) * (xab - dt * vab);
      sum += w * e;
    });
    const double k = xi_ / soil.rho[a];
    if (integrate)  // the spin omega^xy = -Omega turns the stored vector by Omega dt, exactly
      acc_[a] = Eigen::Rotation2Dd(-soil.d[a].spin * dt) * acc_[a] + (k * dt) * sum;
    kmax = std::max(kmax, k * weight);
  }
  max_stiffness_ = kmax;
  if (integrate) last_step_ = st.step;
#pragma omp parallel for schedule(static) if(ns >= kMinParallel)
  for (std::size_t a = 0; a < ns; ++a) soil.a[a] += acc_[a];
}

double HourglassControl::stable_dt(const State&) const {
  if (!(max_stiffness_ > 0)) return std::numeric_limits<double>::infinity();
  return 1.0 / std::sqrt(2.0 * max_stiffness_);
}

void HourglassControl::soil_removed(State& st, const std::vector<std::size_t>& new_index, std::size_t old_count) {
  std::vector<Vec2> kept(st.soil.size(), Vec2::Zero());
  for (std::size_t a = 0; a < old_count; ++a)
    if (new_index[a] != kRemoved) kept[new_index[a]] = acc_[a];
  acc_ = std::move(kept);
}

void HourglassControl::save(std::ostream& o) const {
  binary::put(o, acc_);
  binary::put(o, static_cast<std::uint64_t>(last_step_));
  binary::put(o, max_stiffness_);
}

void HourglassControl::restore(std::istream& i) {
  std::uint64_t step = 0;
  binary::get(i, acc_);
  binary::get(i, step);
  binary::get(i, max_stiffness_);
  last_step_ = static_cast<std::size_t>(step);
}

}  // namespace sph
