#pragma once
// The results file every case writes (build/report/results/<case>.json): the only thing the report
// and the audit read. Schema: {"case", "kind", "requirement", "passed", "wall_time_s", "effects",
// "effect_seconds", "parameters", "metrics": [{"name","value","reference","tolerance","unit",
// "source","check","passed"}], "series": {name: csv file}, "notes": [...]}.
#include "scene/range.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace sph {

// How a metric's value is judged against its tolerance.
enum class Check {
  absolute,  // |value - reference| <= tolerance
  relative,  // |value - reference| <= tolerance * |reference|
  at_most,   // value <= tolerance   (an error bound)
  at_least,  // value >= tolerance   (an observed order, a margin)
  info       // reported, not judged
};

struct Metric {
  std::string name;
  double value = 0;
  double reference = 0;  // NaN when there is none
  double tolerance = 0;
  std::string unit;
  std::string source;  // where the reference comes from
  Check check = Check::info;
  bool passed() const;
};

class CaseResults {
 public:
  // Reads --case NAME --results DIR [--tier quick|full] from the command line (the vv_add_case
  // convention; --full is short for --tier full), and
  // --cfl X: every scene the case builds runs with time.cfl = X (scene/scene.hpp, cfl_override),
  // recorded in the results as overrides.time.cfl; a point of a time-step study, not a judged run.
  CaseResults(int argc, char** argv, std::string kind, std::string requirement);

  const std::string& name() const { return name_; }
  // The full tier's run of a case (--tier full): its longer or finer variant.
  bool full() const { return tier_ == "full"; }
  const std::string& dir() const { return dir_; }
  // Path for a data file that belongs to this case (series CSV, pictures).
  std::string file(const std::string& basename) const;

  Metric& add(Metric m);
  void series(const std::string& name, const std::string& csv_path);
  void effects(const std::vector<std::string>& names, const nlohmann::json& seconds);
  void note(const std::string& text);
  nlohmann::json& extra() { return extra_; }  // free-form fields (tables, parameters)

  // Every value given to a case option `flag` (e.g. --per-thickness 20, repeatable), each a number
  // in `range` (an integer when `integer`); a value that is missing, not such a number or out of
  // range ends the program with the usage and status 2, naming the option, the value and the range.
  std::vector<double> option_values(int argc, char** argv, const std::string& flag, const Range& range,
                                    bool integer = false) const;

  bool passed() const;
  // Writes <dir>/<case>.json atomically and prints a one-line verdict per metric. Returns 0: a case
  // run that produced results succeeded; the .check test judges the metrics.
  int write();

 private:
  std::string name_, dir_, kind_, requirement_, tier_;
  std::vector<Metric> metrics_;
  nlohmann::json series_ = nlohmann::json::object();
  nlohmann::json effects_ = nlohmann::json::array();
  nlohmann::json effect_seconds_ = nlohmann::json::object();
  nlohmann::json notes_ = nlohmann::json::array();
  nlohmann::json extra_ = nlohmann::json::object();
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

const char* to_string(Check c);

// The value of metric `name` in a results file as CaseResults::write stores it; NaN when the
// metric is absent or has no value (a study reading its points back).
double metric_value(const nlohmann::json& results, const std::string& name);

// One number as text with a printf format (a cell of a review table, a note).
std::string format_number(double value, const char* format);

// The value given to a case program's text option `flag` (e.g. --contact surface), one of
// `allowed`; `fallback` when the option is absent. A value not allowed (or missing) ends the
// program with status 2 and a message naming the option, the value and the allowed ones. (A free
// function: a case may choose its requirement, and so construct its CaseResults, from it.)
std::string option_text(int argc, char** argv, const std::string& flag, const std::vector<std::string>& allowed,
                        const std::string& fallback);

// Whether a case program's command line holds the switch `flag` (e.g. "--full").
bool has_flag(int argc, char** argv, const std::string& flag);

// A case's requirement as its README states it, so the text has one home (the README) and the
// results, the report and --help repeat it: the paragraph that opens with "**Requirement.**", up to
// the next blank line, without that label, its lines trimmed and joined by single spaces, and with
// Markdown's ` and ** marks dropped (the report prints it as plain text). Throws
// std::runtime_error naming the file when it cannot be read or holds no such paragraph.
std::string read_requirement(const std::string& readme_path);

// read_requirement for a case program's CaseResults: a README that cannot be read or lacks the
// paragraph ends the program with that message and status 2 before anything runs (an uncaught
// exception would abort with a core dump instead).
std::string case_requirement(const std::string& readme_path);

}  // namespace sph
