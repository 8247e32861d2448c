// Case W1-LE (README.md here): the limit-equilibrium reference of the six-block wall. Coulomb's
// trial wedge (analysis/limit_equilibrium.hpp) for walls of n = 3..9 courses of the benchmark's
// geometry, read from the benchmark scene, under every idealisation of the stepped back, with the
// paper's inputs and with the weakest and strongest corners of the uncertainty study's ranges.
// The critical number of courses (smallest n with FS_sliding < 1) is judged against the
// experiment (5 courses stood, 6 collapsed).
#include "analysis/limit_equilibrium.hpp"
#include "core/error.hpp"
#include "design.hpp"
#include "io/results.hpp"

#include <toml++/toml.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

using namespace sph;
using namespace sph::analysis;

namespace {

constexpr double deg = std::numbers::pi / 180;
constexpr int kNMin = 3, kNMax = 9;  // the table's range of courses
constexpr int kSearchMax = 60;       // the critical n is searched up to here (NaN beyond)
constexpr int kExperimentCritical = 6;  // the experiment: 5 courses stood, 6 collapsed

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

// A value the scene must hold (the benchmark scene's layout); a missing one stops the case.
template <class T>
T need(const std::string& path, toml::node_view<const toml::node> v, const std::string& key) {
  if (const auto x = v.value<T>()) return *x;
  fail(path, key + " is missing or has the wrong type");
}

const toml::array& need_array(const std::string& path, toml::node_view<const toml::node> v, const std::string& key) {
  if (const toml::array* a = v.as_array()) return *a;
  fail(path, key + " is missing or not an array");
}

// Geometry and materials of the benchmark scene; every value checked for the regular stepped wall
// analyse_wall assumes, so a change of the scene cannot silently leave the reference behind.
SegmentalWall wall_from_scene(const std::string& path) {
  const toml::table t = toml::parse_file(path);
  const double g = -need<double>(path, t["gravity"]["acceleration"][1], "gravity.acceleration[1]");
  SegmentalWall w;
  std::vector<std::array<double, 4>> blocks;  // min x, min y, max x, max y
  for (const auto& b : need_array(path, t["bodies"], "bodies")) {
    const toml::node_view<const toml::node> bt(b);
    if (need<std::string>(path, bt["name"], "bodies.name").rfind("block", 0) != 0) continue;
    const auto r = bt["rectangle"];
    blocks.push_back({need<double>(path, r["min"][0], "rectangle.min"), need<double>(path, r["min"][1], "rectangle.min"),
                      need<double>(path, r["max"][0], "rectangle.max"), need<double>(path, r["max"][1], "rectangle.max")});
  }
  if (blocks.empty()) fail(path, "no block bodies");
  w.courses = static_cast<int>(blocks.size());
  w.heel_x = blocks[0][0];
  w.block_width = blocks[0][2] - blocks[0][0];
  w.block_height = blocks[0][3] - blocks[0][1];
  w.setback = blocks.size() > 1 ? blocks[0][0] - blocks[1][0] : 0.0;
  // Scene coordinates are written to 1e-6 m; 1e-9 m is far below that and far above rounding.
  constexpr double tol = 1e-9;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const double xk = w.heel_x - k * w.setback, yk = k * w.block_height;
    if (std::abs(blocks[k][0] - xk) > tol || std::abs(blocks[k][1] - yk) > tol ||
        std::abs(blocks[k][2] - blocks[k][0] - w.block_width) > tol ||
        std::abs(blocks[k][3] - blocks[k][1] - w.block_height) > tol)
      fail(path, "block " + std::to_string(k + 1) + " is not on the regular stepped wall the reference assumes");
  }
  const toml::array& mats = need_array(path, t["materials"], "materials");
  bool block_found = false;
  for (const auto& m : mats) {
    const toml::node_view<const toml::node> mt(m);
    if (need<std::string>(path, mt["name"], "materials.name") != "block") continue;
    w.block_unit_weight = need<double>(path, mt["density"], "materials.density") * g;
    block_found = true;
  }
  if (!block_found) fail(path, "no material named block");
  const toml::node_view<const toml::node> soil(mats[0]);  // the soil is the first material (scene layout)
  w.phi = need<double>(path, soil["friction_angle"], "friction_angle") * deg;
  w.soil_unit_weight = need<double>(path, soil["density"], "density") * g;
  // Exactly 0: the reference has no cohesion term, so any c > 0 is outside it.
  if (need<double>(path, soil["cohesion"], "cohesion") != 0) fail(path, "the reference is for a cohesionless soil (c = 0)");
  const std::string soil_name = need<std::string>(path, soil["name"], "materials.name");
  int set = 0;
  for (const auto& p : need_array(path, t["friction"]["pairs"], "friction.pairs")) {
    const toml::node_view<const toml::node> q(p);
    const std::string a = need<std::string>(path, q["a"], "pairs.a"), b = need<std::string>(path, q["b"], "pairs.b");
    const double mu = need<double>(path, q["mu"], "pairs.mu");
    const auto is = [&](const std::string& x, const std::string& y) { return (a == x && b == y) || (a == y && b == x); };
    if (is("block", "block")) w.mu_block_block = mu, ++set;
    else if (is("block", "base")) w.mu_block_base = mu, ++set;
    else if (is("block", soil_name)) w.mu_block_soil = mu, ++set;
  }
  if (set != 3) fail(path, "[friction] pairs must hold block-block, block-base and block-" + soil_name);
  const double surface = need<double>(path, t["soil"][0]["surface_y"], "soil.surface_y");
  if (std::abs(surface - w.courses * w.block_height) > tol) fail(path, "the soil surface is not at the top of the top course");
  return w;
}

struct InputSet {
  std::string name, label;
  SegmentalWall wall;
};

// Minimum of the sliding FS over the course interfaces j >= 1 (infinity for one course).
std::pair<double, int> course_sliding(const WallResult& r) {
  double fs = std::numeric_limits<double>::infinity();
  int at = -1;
  for (const InterfaceCheck& c : r.interfaces)
    if (c.interface >= 1 && c.fs_sliding < fs) fs = c.fs_sliding, at = c.interface;
  return {fs, at};
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "validation", case_requirement(SPH_CASE_DIR "/README.md"));
  const std::string scene = std::string(SPH_DATA_DIR) + "/scenes/six_block_collapse.toml";
  const SegmentalWall paper = wall_from_scene(scene);

  // The corners of the uncertainty study's ranges (validation/six_block_uncertainty/design.cpp).
  // Every FS here decreases with the soil's unit weight (the blocks' weight is fixed) and increases
  // with each friction and with phi, so the weakest corner is low friction, low phi, high gamma.
  const auto& rg = wall::ranges();
  const auto corner = [&](bool weak) {
    SegmentalWall w = paper;
    w.mu_block_block = weak ? rg[0].low : rg[0].high;
    w.mu_block_base = weak ? rg[1].low : rg[1].high;
    w.mu_block_soil = weak ? rg[2].low : rg[2].high;
    w.phi = (weak ? rg[3].low : rg[3].high) * deg;
    w.soil_unit_weight = weak ? rg[4].high : rg[4].low;
    return w;
  };
  const std::vector<InputSet> sets = {{"paper", "paper's inputs", paper},
                                      {"weakest", "weakest corner", corner(true)},
                                      {"strongest", "strongest corner", corner(false)}};

  res.extra()["parameters"] = {{"scene", "data/scenes/six_block_collapse.toml"},
                               {"block_width_m", paper.block_width},
                               {"block_height_m", paper.block_height},
                               {"setback_m", paper.setback},
                               {"heel_x_m", paper.heel_x},
                               {"block_unit_weight_N_per_m3", paper.block_unit_weight},
                               {"retained_height", "H = block_height n (the soil surface at the top course)"}};

  std::ofstream lng(res.file("fs_table.csv"));
  lng << "inputs,idealisation,n,fs_sliding_base,fs_sliding_course,course_interface,fs_sliding,fs_overturning,"
         "overturning_interface\n";
  nlohmann::json details = nlohmann::json::array();
  int boundary_maxima = 0;  // wedges whose thrust still grows where the plane touches the wall
  for (const InputSet& s : sets) {
    std::ofstream wide(res.file("fs_" + s.name + ".csv"));
    wide << "n";
    for (Idealisation i : kIdealisations) {
      const std::string id = to_string(i);
      wide << ',' << id << "_sliding_base," << id << "_sliding_course," << id << "_overturning";
    }
    wide << ",fs_limit\n";  // FS = 1, the line the plots compare with
    std::map<Idealisation, std::array<std::string, 3>> rows;  // the table in words, for the report's notes
    std::printf("%s: phi %.1f deg, gamma %.0f N/m^3, mu bb %.2f, base %.2f, bs %.2f (delta %.2f deg)\n", s.label.c_str(),
                s.wall.phi / deg, s.wall.soil_unit_weight, s.wall.mu_block_block, s.wall.mu_block_base,
                s.wall.mu_block_soil, wall_friction_angle(s.wall) / deg);
    for (int n = kNMin; n <= kNMax; ++n) {
      SegmentalWall w = s.wall;
      w.courses = n;
      wide << n;
      std::printf("  n = %d:", n);
      for (Idealisation i : kIdealisations) {
        const WallResult r = analyse_wall(w, i);
        for (const InterfaceCheck& c : r.interfaces) boundary_maxima += c.wedge_interior ? 0 : 1;
        const auto [fs_course, at] = course_sliding(r);
        const double fs_base = r.interfaces[0].fs_sliding;
        wide << ',' << fs_base << ',' << fs_course << ',' << r.fs_overturning;
        for (auto [k, v] : {std::pair{0, fs_base}, std::pair{1, fs_course}, std::pair{2, r.fs_overturning}}) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%s%.3f", n == kNMin ? "" : ", ", v);
          rows[i][static_cast<std::size_t>(k)] += buf;
        }
        lng << s.name << ',' << to_string(i) << ',' << n << ',' << fs_base << ',' << fs_course << ',' << at << ','
            << r.fs_sliding << ',' << r.fs_overturning << ',' << r.overturning_interface << '\n';
        std::printf("  %s slide %.3f (j=%d) ot %.3f (j=%d)", to_string(i), r.fs_sliding, r.sliding_interface,
                    r.fs_overturning, r.overturning_interface);
        if (s.name == "paper") details.push_back(wall_result_json(r));
      }
      wide << ",1\n";
      std::printf("\n");
    }
    wide.close();
    res.series("fs_" + s.name, res.file("fs_" + s.name + ".csv"));
    for (Idealisation i : kIdealisations)
      res.note("FS(n = " + std::to_string(kNMin) + ".." + std::to_string(kNMax) + "), " + s.label + ", " + to_string(i) +
               ": sliding at the base " + rows[i][0] + "; sliding at a course joint " + rows[i][1] + "; overturning " +
               rows[i][2] + ".");
    nlohmann::json y = nlohmann::json::array();
    for (Idealisation i : kIdealisations) y.push_back(std::string(to_string(i)) + "_sliding_base");
    y.push_back("fs_limit");
    res.extra()["plots"].push_back({{"title", "FS against sliding at the base, " + s.label}, {"series", "fs_" + s.name},
                                    {"x", "n"}, {"y", y}, {"xlabel", "courses n"}, {"ylabel", "FS sliding"},
                                    {"logx", false}, {"logy", false}});
  }
  lng.close();
  res.series("fs_table", res.file("fs_table.csv"));
  res.extra()["paper_inputs_by_interface"] = details;

  // The experiment's bracket: FS_sliding >= 1 at 5 courses and < 1 at 6, i.e. critical n = 6.
  const std::string exp_src = "experiment (paper sect. 4): 5 courses stood, 6 collapsed";
  for (Idealisation i : kIdealisations) {
    const std::string id = to_string(i);
    const double crit = critical_courses(paper, i, kSearchMax);
    const double weak = critical_courses(sets[1].wall, i, kSearchMax), strong = critical_courses(sets[2].wall, i, kSearchMax);
    std::printf("critical n (%s): paper %g, weakest %g, strongest %g\n", id.c_str(), crit, weak, strong);
    // Integer-valued: tolerance 0 (the same n, not a near miss).
    res.add({"critical courses, " + id + ", paper inputs", crit, double(kExperimentCritical), 0, "courses", exp_src,
             Check::absolute});
    res.add({"critical courses, " + id + ", weakest corner", weak, double(kExperimentCritical), 0, "courses", exp_src,
             Check::info});
    res.add({"critical courses, " + id + ", strongest corner", strong, double(kExperimentCritical), 0, "courses", exp_src,
             Check::info});
  }

  // Self-check of the reference: the trial wedge on the battered back (a) of the six-course wall
  // equals Coulomb's closed form with alpha = 90 deg - atan(setback/height) (README eq. LE-3).
  {
    SegmentalWall w = paper;
    w.courses = 6;
    const double H = 6 * w.block_height;
    const double ka = coulomb_ka(w.phi, wall_friction_angle(w), 90 * deg - std::atan(w.setback / w.block_height));
    const double closed = 0.5 * ka * w.soil_unit_weight * H * H;
    const double p = analyse_wall(w, Idealisation::battered_back).interfaces[0].thrust;
    // Brent's maximum is exact to ~1e-14 (limit_equilibrium.cpp); 1e-6 is the reference's accuracy.
    res.add({"trial wedge vs Coulomb closed form, battered back, n = 6", std::abs(p - closed) / closed, 0, 1e-6, "-",
             "Coulomb (1776), Craig's closed form", Check::at_most});
  }
  // Every critical wedge of the table must be a true (interior) maximum: one on the boundary would
  // mean a mechanism through the wall that the planar wedge does not represent.
  res.add({"trial wedges with the maximum on the boundary (table)", double(boundary_maxima), 0, 0, "-",
           "analysis/README.md, LE-2", Check::at_most});
  res.note("Critical n: the smallest number of courses whose minimum sliding FS over the base and the course "
           "interfaces is below 1 (searched up to 60); the table gives n = 3..9.");
  return res.write();
}
