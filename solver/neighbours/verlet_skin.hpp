#pragma once
// When a neighbour list built with a padded cutoff (cutoff + skin) may be kept (Verlet 1967): no
// pair can come closer than the cutoff without being listed while the two points together moved
// less than the skin since the build. Positions at the build are kept; the list is stale once
// 2 (largest displacement since then + travel still to come before the next check) >= skin.
// The travel still to come is that of rigid-body particles, which move in sub-steps between checks.
// A skin of 0 rebuilds every step (the list is then exact, as with no skin).
#include <Eigen/Core>

#include <iosfwd>
#include <vector>

namespace sph {

class VerletSkin {
 public:
  explicit VerletSkin(double fraction = 0.0) : fraction_(fraction) {}

  // Skin (m) for a new list: the fraction of the cutoff, and at least four times `travel` so the
  // list survives the sub-steps of the coming step.
  double skin_for(double cutoff, double travel) const;
  // True when the list must be rebuilt: never built, the cutoff grew, or the points moved too far.
  bool stale(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double cutoff,
             double travel) const;
  // Records the positions of a new list (the two point sets in the order the list holds them).
  void built(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double cutoff, double skin);

  double skin() const { return skin_; }
  std::size_t builds() const { return builds_; }

  void save(std::ostream& o) const;
  void restore(std::istream& i);

 private:
  double fraction_, skin_ = 0, cutoff_ = -1;
  std::size_t builds_ = 0;
  std::vector<Eigen::Vector2d> reference_;
};

}  // namespace sph
