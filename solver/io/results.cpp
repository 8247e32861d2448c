#include "io/results.hpp"

#include <algorithm>

#include "io/atomic_file.hpp"
#include "scene/cfl_override.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace sph {

const char* to_string(Check c) {
  switch (c) {
    case Check::absolute: return "absolute";
    case Check::relative: return "relative";
    case Check::at_most: return "at_most";
    case Check::at_least: return "at_least";
    case Check::info: return "info";
  }
  return "info";
}

bool Metric::passed() const {
  if (!std::isfinite(value)) return check == Check::info;
  switch (check) {
    case Check::absolute: return std::abs(value - reference) <= tolerance;
    case Check::relative: return std::abs(value - reference) <= tolerance * std::abs(reference);
    case Check::at_most: return value <= tolerance;
    case Check::at_least: return value >= tolerance;
    case Check::info: return true;
  }
  return false;
}

namespace {

// A case program's command line is read before anything runs, so a usage error ends the process
// with the usage and exit status 2 (an uncaught exception would abort with a core dump instead).
[[noreturn]] void usage_exit(const char* program, const std::string& kind, const std::string& requirement,
                             const std::string& problem) {
  if (!problem.empty()) std::fprintf(stderr, "%s: %s\n", program, problem.c_str());
  std::fprintf(problem.empty() ? stdout : stderr,
               "usage: %s --case NAME --results DIR [--tier quick|full] [--cfl X] [case options]\n"
               "  a %s case: %s\n"
               "  writes DIR/NAME.json (and DIR/NAME/); --cfl X runs every scene with time.cfl = X in (0, 2]\n"
               "  the case's own options: its README; normally run by ctest (vv_add_case)\n",
               program, kind.c_str(), requirement.c_str());
  std::exit(problem.empty() ? 0 : 2);
}

}  // namespace

CaseResults::CaseResults(int argc, char** argv, std::string kind, std::string requirement)
    : kind_(std::move(kind)), requirement_(std::move(requirement)) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") usage_exit(argv[0], kind_, requirement_, "");
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--case") name_ = argv[++i];
    else if (a == "--results") dir_ = argv[++i];
    else if (a == "--tier") tier_ = argv[++i];
  }
  if (has_flag(argc, argv, "--full")) tier_ = "full";
  if (!tier_.empty() && tier_ != "quick" && tier_ != "full")
    usage_exit(argv[0], kind_, requirement_, "--tier '" + tier_ + "': allowed quick, full");
  for (double cfl : option_values(argc, argv, "--cfl", {0.0, 2.0, true, false})) {  // time.cfl
    cfl_override() = cfl;
    extra_["overrides"]["time.cfl"] = cfl;
  }
  if (name_.empty() || dir_.empty()) usage_exit(argv[0], kind_, requirement_, "--case NAME and --results DIR are required");
  std::filesystem::create_directories(dir_);
}

std::vector<double> CaseResults::option_values(int argc, char** argv, const std::string& flag, const Range& range,
                                               bool integer) const {
  std::vector<double> values;
  for (int i = 1; i < argc; ++i) {
    if (flag != argv[i]) continue;
    const std::string v = i + 1 < argc ? argv[++i] : "";
    // from_chars: the whole text one decimal number (no leading space, no hex, no "nan").
    double x = NAN;
    const auto [end, error] = std::from_chars(v.data(), v.data() + v.size(), x);
    if (error != std::errc() || end != v.data() + v.size() || !range.contains(x) || (integer && x != std::round(x)))
      usage_exit(argv[0], kind_, requirement_,
                 flag + " '" + v + "': " + (integer ? "an integer " : "a number ") + range.describe());
    values.push_back(x);
  }
  return values;
}

std::string CaseResults::file(const std::string& basename) const {
  const auto d = std::filesystem::path(dir_) / name_;
  std::filesystem::create_directories(d);
  return (d / basename).string();
}

Metric& CaseResults::add(Metric m) {
  // The audit keys metrics by name: two with one name would make a regression ambiguous.
  for (const auto& x : metrics_)
    if (x.name == m.name) throw std::logic_error(name_ + ": metric '" + m.name + "' is added twice");
  metrics_.push_back(std::move(m));
  return metrics_.back();
}

void CaseResults::series(const std::string& name, const std::string& csv_path) {
  series_[name] = std::filesystem::relative(csv_path, dir_).string();
}

void CaseResults::effects(const std::vector<std::string>& names, const nlohmann::json& seconds) {
  effects_ = names;
  effect_seconds_ = seconds;
}

void CaseResults::note(const std::string& text) { notes_.push_back(text); }

bool CaseResults::passed() const {
  for (const auto& m : metrics_)
    if (!m.passed()) return false;
  return !metrics_.empty();
}

static nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

int CaseResults::write() {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  nlohmann::json j = extra_;
  j["case"] = name_;
  j["kind"] = kind_;
  if (!tier_.empty()) j["tier"] = tier_;  // the CTest tier (vv_add_case passes it); else the report infers it
  j["requirement"] = requirement_;
  j["passed"] = passed();
  j["wall_time_s"] = wall;
  j["effects"] = effects_;
  j["effect_seconds"] = effect_seconds_;
  j["series"] = series_;
  j["notes"] = notes_;
  j["metrics"] = nlohmann::json::array();
  for (const auto& m : metrics_) {
    j["metrics"].push_back({{"name", m.name}, {"value", number_or_null(m.value)},
                            {"reference", number_or_null(m.reference)}, {"tolerance", m.tolerance},
                            {"unit", m.unit}, {"source", m.source}, {"check", to_string(m.check)},
                            {"passed", m.passed()}});
    std::printf("  %-4s %-48s %14.6g  (ref %.6g, %s %.3g %s)\n", m.passed() ? "ok" : "FAIL", m.name.c_str(),
                m.value, m.reference, to_string(m.check), m.tolerance, m.unit.c_str());
  }
  const std::string path = (std::filesystem::path(dir_) / (name_ + ".json")).string();
  write_atomically(path, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  std::printf("%s: %s, %.1f s -> %s\n", name_.c_str(), passed() ? "passed" : "FAILED", wall, path.c_str());
  return 0;
}

double metric_value(const nlohmann::json& results, const std::string& name) {
  for (const auto& m : results.at("metrics"))
    if (m.at("name") == name && m.at("value").is_number()) return m.at("value").get<double>();
  return NAN;
}

std::string option_text(int argc, char** argv, const std::string& flag, const std::vector<std::string>& allowed,
                        const std::string& fallback) {
  std::string value = fallback;
  for (int i = 1; i < argc; ++i) {
    if (flag != argv[i]) continue;
    value = i + 1 < argc ? argv[++i] : "";
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      std::fprintf(stderr, "%s: %s '%s': allowed %s\n", argv[0], flag.c_str(), value.c_str(), list.c_str());
      std::exit(2);
    }
  }
  return value;
}

bool has_flag(int argc, char** argv, const std::string& flag) {
  for (int i = 1; i < argc; ++i)
    if (flag == argv[i]) return true;
  return false;
}

std::string read_requirement(const std::string& readme_path) {
  std::ifstream in(readme_path);
  if (!in) throw std::runtime_error(readme_path + ": cannot read the case README");
  const std::string label = "**Requirement.**";
  std::string line, text;
  bool inside = false;
  while (std::getline(in, line)) {
    const bool label_line = !inside;
    if (label_line) {
      if (line.rfind(label, 0) != 0) continue;
      inside = true;
      line.erase(0, label.size());
    }
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) {
      if (label_line) continue;  // the label alone on its line
      break;                     // the blank line that ends the paragraph
    }
    const auto e = line.find_last_not_of(" \t\r");
    text += (text.empty() ? "" : " ") + line.substr(b, e - b + 1);
  }
  if (!inside)
    throw std::runtime_error(readme_path + ": no paragraph opening with '" + label + "' (the case's requirement)");
  std::string plain;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '`') continue;
    if (text.compare(i, 2, "**") == 0) {
      ++i;
      continue;
    }
    plain += text[i];
  }
  if (plain.empty()) throw std::runtime_error(readme_path + ": the '" + label + "' paragraph is empty");
  return plain;
}

std::string case_requirement(const std::string& readme_path) {
  try {
    return read_requirement(readme_path);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(2);
  }
}

std::string format_number(double value, const char* format) {
  char b[64];
  std::snprintf(b, sizeof b, format, value);
  return b;
}

}  // namespace sph
