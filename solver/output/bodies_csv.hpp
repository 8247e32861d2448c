#pragma once
// bodies.csv of a run directory: every output time, each rigid body's centre, angle, velocity and
// angular velocity in double precision (17 significant digits, so a reader recovers the doubles),
// readable without VTK. A resumed run appends to the file it left.
#include "state/state.hpp"

#include <fstream>
#include <string>

namespace sph {

class BodiesCsv {
 public:
  BodiesCsv(const std::string& dir, bool append);
  void write(const State& s);
  double last_time() const { return last_; }

 private:
  std::ofstream out_;
  double last_ = -1;
};

}  // namespace sph
