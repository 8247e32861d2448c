#include "scene/range.hpp"

#include <cmath>
#include <sstream>

namespace sph {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  std::ostringstream o;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) o << "in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  else if (has_lo) o << (lo_open ? "> " : ">= ") << lo;
  else if (has_hi) o << (hi_open ? "< " : "<= ") << hi;
  else o << "a finite number";
  return o.str();
}

}  // namespace sph
