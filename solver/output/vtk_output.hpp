#pragma once
// ParaView output: one .vtp per frame for the soil and one for the rigid blocks (separate
// datasets), each series listed with its times in a .pvd collection rewritten atomically per frame.
#include "state/state.hpp"
#include "scene/scene.hpp"

#include <string>
#include <utility>
#include <vector>

namespace sph {

class FrameWriter {
 public:
  // `done`: frames already on disk (a resumed run continues the series).
  FrameWriter(std::string dir, std::vector<std::pair<double, int>> done = {});
  const std::vector<std::pair<double, int>>& list() const { return frames_; }
  void write(const State& s, const Scene& scene);
  double last_time() const { return frames_.empty() ? -1.0 : frames_.back().first; }
  std::size_t frames() const { return frames_.size(); }

 private:
  void write_collection(const std::string& series) const;
  std::string dir_;
  std::vector<std::pair<double, int>> frames_;
};

}  // namespace sph
