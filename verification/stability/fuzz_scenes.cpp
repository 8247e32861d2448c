// Randomised bad input: mutated copies of every scene in the tree are parsed, built and stepped.
// Each must either run or be rejected with an InputError that names a place (file:line or file:);
// any other exception counts as an unclear rejection, a crash or hang fails the CTest run itself.
#include "../common/scene_input.hpp"
#include "io/results.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

std::vector<std::string> corpus(const std::string& root) {
  std::vector<std::string> out;
  for (const char* dir : {"data/scenes", "verification", "validation"}) {
    const auto d = std::filesystem::path(root) / dir;
    if (!std::filesystem::exists(d)) continue;
    for (const auto& e : std::filesystem::recursive_directory_iterator(d))
      if (e.path().extension() == ".toml") {
        std::ifstream in(e.path());
        std::stringstream ss;
        ss << in.rdbuf();
        out.push_back(ss.str());
      }
  }
  return out;
}

std::string mutate(std::string s, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % std::max<std::size_t>(n, 1)); };
  static const std::vector<std::string> values = {"-1", "0", "1e308", "-1e308", "nan", "inf", "-inf", "1e-320",
                                                  "\"x\"", "[]", "true", "[1]", "[1, 2, 3]", "{}", "0.5", "90",
                                                  "1e9", "-0.0", "[[0,0]]", "\"soil.elastic\""};
  static const std::string junk = "[]{}=\"\n.,-0e#x \t'";
  const int n = 1 + static_cast<int>(pick(3));
  for (int k = 0; k < n; ++k) {
    switch (pick(6)) {
      case 0: {  // replace a number with a hostile value
        std::vector<std::pair<std::size_t, std::size_t>> nums;
        const std::regex re(R"([-+]?[0-9]+\.?[0-9]*([eE][-+]?[0-9]+)?)");
        for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
          nums.emplace_back(static_cast<std::size_t>(it->position()), static_cast<std::size_t>(it->length()));
        if (nums.empty()) break;
        const auto [p, l] = nums[pick(nums.size())];
        s.replace(p, l, values[pick(values.size())]);
        break;
      }
      case 1: s.erase(pick(s.size()), 1 + pick(20)); break;
      case 2: s.insert(pick(s.size()), 1, junk[pick(junk.size())]); break;
      case 3: s.resize(pick(s.size())); break;
      case 4: {  // duplicate a line
        const std::size_t p = s.find('\n', pick(s.size()));
        if (p == std::string::npos) break;
        const std::size_t q = s.find('\n', p + 1);
        s.insert(p + 1, s.substr(p + 1, (q == std::string::npos ? s.size() : q) - p));
        break;
      }
      default: {  // drop a line
        const std::size_t p = s.find('\n', pick(s.size()));
        if (p == std::string::npos) break;
        const std::size_t q = s.find('\n', p + 1);
        s.erase(p + 1, (q == std::string::npos ? s.size() : q) - p);
      }
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CaseResults res(argc, argv, "stability",
                  "The solver shall reject every malformed or impossible scene with a clear message naming "
                  "the place, and never crash or hang, on randomly mutated scenes.");
  double seconds = 20, max_inputs = 400;
  for (double s : res.option_values(argc, argv, "--seconds", Range::positive())) seconds = s;
  for (double n : res.option_values(argc, argv, "--inputs", Range::positive(), true)) max_inputs = n;
  const auto seeds = corpus(SPH_SOURCE_DIR);
  std::mt19937_64 rng(20261214);
  std::size_t tried = 0, ran = 0, rejected = 0, unclear = 0, aborted = 0;
  std::ofstream log(res.file("unclear.txt"));
  const auto t0 = std::chrono::steady_clock::now();
  while (tried < max_inputs &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    const std::string text = mutate(seeds[tried % seeds.size()], rng);
    ++tried;
    const InputVerdict v = try_scene_input(text, 3);
    switch (v.outcome) {
      case InputOutcome::ran: ++ran; break;
      case InputOutcome::rejected: ++rejected; break;
      case InputOutcome::stopped: ++aborted; break;  // a guard stopped a legal but wild scene: a diagnosis
      case InputOutcome::unclear:
        ++unclear;
        log << v.message << "\n---\n" << text << "\n===\n";
    }
  }
  std::printf("  %zu inputs: %zu ran, %zu rejected, %zu stopped by a guard, %zu unclear\n", tried, ran, rejected,
              aborted, unclear);
  res.series("unclear", res.file("unclear.txt"));
  res.add({"inputs tried", static_cast<double>(tried), NAN, 0, "-", "", Check::info});
  res.add({"rejected with a clear message", static_cast<double>(rejected), NAN, 0, "-", "", Check::info});
  res.add({"accepted and stepped", static_cast<double>(ran + aborted), NAN, 0, "-", "", Check::info});
  res.add({"unclear rejections (no file/line, or not an input error)", static_cast<double>(unclear), 0.0, 0.0, "-",
           "bad-input contract", Check::absolute});
  res.extra()["hazard"] = "malformed scene crashes, hangs or is accepted silently";
  res.extra()["bound"] = "every rejection is an InputError naming the file (and line); no crash";
  return res.write();
}
