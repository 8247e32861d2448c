#pragma once
// The allowed interval of a number read from input (a scene key, a case option), and its wording in
// an error message. Kept apart from the scene reader so that tools without the solver can use it.
#include <limits>
#include <string>

namespace sph {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range any() { return {}; }
  bool contains(double x) const;
  std::string describe() const;
};

}  // namespace sph
