#pragma once
// Cell-linked list: one neighbour search per step, shared by every effect. Points are binned into
// square cells of side = cutoff over their current bounding box (so large deformation needs no fixed
// domain grid); each query point gets a compressed (CSR) list of every other point within the cutoff.
#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <vector>

namespace sph {

class NeighbourList {
 public:
  // Lists the neighbours (r < cutoff, excluding itself) of points [0, n_query) among all points.
  void build(const std::vector<Eigen::Vector2d>& points, std::size_t n_query, double cutoff);

  std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  double cutoff() const { return cutoff_; }
  // Neighbours of point i as [begin, end) into indices().
  const std::uint32_t* begin(std::size_t i) const { return indices_.data() + offsets_[i]; }
  const std::uint32_t* end(std::size_t i) const { return indices_.data() + offsets_[i + 1]; }
  // The same range as slots into indices(): first(i) <= slot < first(i + 1).
  std::uint32_t first(std::size_t i) const { return offsets_[i]; }
  std::size_t pairs() const { return indices_.size(); }
  // Counts builds, so users of the list can tell when what they derived from it is stale.
  std::uint64_t generation() const { return generation_; }

  // The list itself, for checkpoints: a resumed run must continue with the very list (and so the
  // summation order) it was interrupted with.
  void save(std::ostream& o) const;
  void restore(std::istream& i);

 private:
  double cutoff_ = 0;
  std::uint64_t generation_ = 0;
  std::vector<std::uint32_t> cell_start_, sorted_, offsets_, indices_;
  std::vector<std::int64_t> cell_of_;
};

}  // namespace sph
