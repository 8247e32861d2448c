#include "contact/body_dashpots.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

void BodyDashpots::reset(const std::vector<RigidBody>& bodies) {
  if (n_ != bodies.size()) {
    n_ = bodies.size();
    reduced_.assign(n_ * n_, 0.0);
    for (std::size_t a = 0; a < n_; ++a)
      for (std::size_t b = a + 1; b < n_; ++b) {
        const RigidBody &A = bodies[a], &B = bodies[b];
        // covers() never pairs two kinematic bodies; a kinematic side is infinitely heavy.
        reduced_[index(a, b)] = A.kinematic() ? B.mass : B.kinematic() ? A.mass : A.mass * B.mass / (A.mass + B.mass);
      }
  }
  sum_.assign(n_ * n_, 0.0);
  shear_sum_.assign(n_ * n_, 0.0);
}

double BodyDashpots::mass(std::size_t a, std::size_t b, double k) const {
  const std::size_t i = index(a, b);
  return sum_[i] > 0 ? reduced_[i] * k / sum_[i] : 0.0;
}

double BodyDashpots::highest_frequency() const {
  double w2 = 0;
  for (std::size_t i = 0; i < sum_.size(); ++i)
    if (reduced_[i] > 0) w2 = std::max(w2, std::max(sum_[i], shear_sum_[i]) / reduced_[i]);
  return std::sqrt(w2);
}

}  // namespace sph
