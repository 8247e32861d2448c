#include "output/bodies_csv.hpp"

#include "core/error.hpp"

#include <filesystem>

namespace sph {

BodiesCsv::BodiesCsv(const std::string& dir, bool append) {
  const std::string path = (std::filesystem::path(dir) / "bodies.csv").string();
  std::filesystem::create_directories(dir);
  const bool header = !append || !std::filesystem::exists(path);
  out_.open(path, append ? std::ios::app : std::ios::trunc);
  if (!out_) throw InputError(path + ": cannot write the body history here");
  out_.precision(17);
  if (header) out_ << "t_s,body,x_m,y_m,angle_rad,vx_m_per_s,vy_m_per_s,omega_rad_per_s\n";
}

void BodiesCsv::write(const State& s) {
  for (const auto& b : s.rigid.bodies)
    out_ << s.t << ',' << b.name << ',' << b.com.x() << ',' << b.com.y() << ',' << b.angle << ',' << b.vel.x() << ','
         << b.vel.y() << ',' << b.omega << '\n';
  out_.flush();  // a run that aborts keeps every row written so far
  last_ = s.t;
}

}  // namespace sph
