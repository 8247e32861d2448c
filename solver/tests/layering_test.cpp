// The solver's folders form layers: a folder includes only folders of lower layers (never its own
// layer's neighbours, never one above). The table is the architecture (README.md, Layout); a new
// folder must be placed in it, and an include that runs back up fails here with file and line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Lowest first. tests/ stands above all and is not checked.
const std::map<std::string, int> kLayers = {
    {"core", 0},   {"kernel", 0},                        // value types, errors, the kernel
    {"scene", 1},  {"analysis", 1},                      // input grammar; post-processing maths
    {"io", 2},     {"body", 2},                          // binary/atomic files, results; body shapes
    {"neighbours", 3},                                   // cell lists, kernel pairs
    {"state", 4},                                        // the simulation state, the Effect interface
    {"soil", 5},   {"rigid", 5},   {"output", 5},        // effects on one kind of matter; writers
    {"boundary", 6}, {"contact", 6}, {"forces", 6},      // effects that use soil or bodies
    {"run", 7},                                          // the factory, the time loop, guards
    {"app", 8},                                          // the sph program
};

struct Violation {
  std::string file;
  int line;
  std::string text;
};

// Every include of a solver folder from a folder of the same or a lower layer, under root.
std::vector<Violation> upward_includes(const fs::path& root, const std::map<std::string, int>& layers,
                                       std::vector<std::string>& unplaced) {
  const std::regex include(R"(^\s*#\s*include\s*"([a-z_]+)/)");
  std::vector<Violation> out;
  for (const auto& dir : fs::directory_iterator(root)) {
    if (!dir.is_directory()) continue;
    const std::string folder = dir.path().filename().string();
    if (folder == "tests") continue;
    const auto own = layers.find(folder);
    if (own == layers.end()) {
      unplaced.push_back(folder);
      continue;
    }
    for (const auto& f : fs::recursive_directory_iterator(dir.path())) {
      const std::string ext = f.path().extension().string();
      if (ext != ".hpp" && ext != ".cpp") continue;
      std::ifstream in(f.path());
      std::string text;
      for (int line = 1; std::getline(in, text); ++line) {
        std::smatch m;
        if (!std::regex_search(text, m, include) || m[1] == folder) continue;
        const auto to = layers.find(m[1]);
        if (to == layers.end()) continue;  // not a solver folder
        if (to->second >= own->second) out.push_back({fs::relative(f.path(), root).string(), line, text});
      }
    }
  }
  return out;
}

TEST(Layering, NoFolderIncludesItsLayerOrOneAbove) {
  std::vector<std::string> unplaced;
  const auto bad = upward_includes(fs::path(SPH_SOURCE_DIR) / "solver", kLayers, unplaced);
  for (const auto& v : bad) ADD_FAILURE() << "solver/" << v.file << ":" << v.line << ": " << v.text;
  for (const auto& f : unplaced) ADD_FAILURE() << "solver/" << f << "/ has no layer in layering_test.cpp";
  EXPECT_TRUE(bad.empty() && unplaced.empty());
}

// The checker itself: a synthetic tree with one upward and one sideways include, and one allowed.
TEST(Layering, TheCheckerFindsAnUpwardInclude) {
  const fs::path root = fs::temp_directory_path() / "sph_layering_test";
  fs::remove_all(root);
  fs::create_directories(root / "low");
  fs::create_directories(root / "high");
  fs::create_directories(root / "side");
  std::ofstream(root / "low" / "a.hpp") << "#pragma once\n#include \"high/b.hpp\"\n";
  std::ofstream(root / "high" / "b.hpp") << "#pragma once\n#include \"low/a.hpp\"\n#include <vector>\n";
  std::ofstream(root / "side" / "c.cpp") << "  #  include \"high/b.hpp\"\n";
  std::vector<std::string> unplaced;
  const auto bad = upward_includes(root, {{"low", 0}, {"high", 1}, {"side", 1}}, unplaced);
  fs::remove_all(root);
  ASSERT_EQ(bad.size(), 2u);
  std::vector<std::string> files{bad[0].file, bad[1].file};
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files[0], "low/a.hpp");
  EXPECT_EQ(files[1], "side/c.cpp");
  EXPECT_TRUE(unplaced.empty());
}

}  // namespace
