#include "core/parallel.hpp"
#include "neighbours/verlet_skin.hpp"

#include "io/binary.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

double VerletSkin::skin_for(double cutoff, double travel) const {
  return fraction_ > 0 ? std::max(fraction_ * cutoff, 4.0 * travel) : 2.0 * travel;
}

bool VerletSkin::stale(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double cutoff,
                       double travel) const {
  if (cutoff_ < 0 || cutoff > cutoff_ || a.size() + b.size() != reference_.size()) return true;
  if (fraction_ <= 0) return true;
  const std::size_t na = a.size(), n = reference_.size();
  double d2 = 0;
#pragma omp parallel for schedule(static) reduction(max : d2) if(n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i)
    d2 = std::max(d2, ((i < na ? a[i] : b[i - na]) - reference_[i]).squaredNorm());
  return 2.0 * (std::sqrt(d2) + travel) >= skin_;
}

void VerletSkin::built(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double cutoff,
                       double skin) {
  reference_.assign(a.begin(), a.end());
  reference_.insert(reference_.end(), b.begin(), b.end());
  cutoff_ = cutoff;
  skin_ = skin;
  ++builds_;
}

void VerletSkin::save(std::ostream& o) const {
  binary::put(o, skin_);
  binary::put(o, cutoff_);
  binary::put(o, reference_);
}

void VerletSkin::restore(std::istream& i) {
  binary::get(i, skin_);
  binary::get(i, cutoff_);
  binary::get(i, reference_);
}

}  // namespace sph
