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
  // Integrate once per step (the step's velocities and velocity gradients, SoilContinuum::advance),
  // not at the forces before the first step, nor again if the forces are re-evaluated.
  if (st.step > last_step_) {
    const KernelPairs& P = current_pairs(st);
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
      Vec2 sum = Vec2::Zero();
      double weight = 0;
      for_each_sph_pair(st, P, a, [&](const SphNeighbour& nb, const Vec2& xab, double dwr, std::uint32_t b) {
        if (b >= ns) return;  // images: no velocity gradient of their own
        const double w = (nb.m / nb.rho) * dwr;
        const Vec2 e = (va - *nb.v) - 0.5 * (La + gradient(b)) * xab;
        sum += w * e;
        weight -= w;
      });
      const double k = xi_ * shear_[static_cast<std::size_t>(soil.material[a])] / soil.rho[a];
      // The spin omega^xy = -Omega turns the stored vector by Omega dt, exactly.
      acc_[a] = Eigen::Rotation2Dd(-soil.d[a].spin * dt) * acc_[a] + (k * dt) * sum;
      kmax = std::max(kmax, k * weight);
    }
    max_stiffness_ = kmax;
    last_step_ = st.step;
  }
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
