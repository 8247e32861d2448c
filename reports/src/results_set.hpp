#pragma once
// The results of one ctest run as the report and the audit see them: every DIR/*.json written by
// solver/io/results.cpp, parsed and checked once so the renderers never touch raw JSON.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vv {

struct MetricResult {
  std::string name;
  std::optional<double> value;      // null in the JSON: the case could not compute it
  std::optional<double> reference;  // null: no reference (info metrics, bounds)
  double tolerance = 0;
  std::string unit, source, check;  // check: absolute | relative | at_most | at_least | info
  bool passed = false;
  // Wall-time-like metrics vary from run to run: reported, never judged by the audit.
  bool is_timing() const { return unit == "s"; }
};

// A resolution study: error (and cost) per refinement level.
struct Study {
  std::string name, x_label, error_label;
  std::vector<double> x, error, wall_time_s;  // wall_time_s empty when the case did not time levels
  // Optional: the computed quantity itself per level (a period, a run-out), the phi of the GCI,
  // and the reference it approximates. Empty / absent: the GCI is taken of the error.
  std::vector<double> value;
  std::string value_label;
  std::optional<double> reference_value;
  std::optional<double> expected_order, fitted_order, order_stderr;  // the case's own fit, if given
  int fit_levels = 0;            // fit over the finest fit_levels levels (all when absent)
  bool finer_is_larger = false;  // "finer": "larger" when x counts particles; default: x is dx, dt
};

// An agreement plot: columns of one series CSV, simulation against reference.
struct PlotSpec {
  std::string title, series, x, xlabel, ylabel;
  std::vector<std::string> y;
  std::vector<std::string> metrics;  // optional: the metrics this plot illustrates
  bool logx = false, logy = false;
};

// The CTest tier a case ran in: its optional "tier" field, else "full" when the name ends in
// "_full" (the naming convention of vv_add_case ... TIER full), else "quick". "mutation" is the
// planted-defect run of `./vv mutate` (suite_sensitivity), which no ctest tier runs.
inline const std::vector<std::string> known_tiers{"quick", "full", "mutation"};
std::string tier_from_name(const std::string& case_name);

struct CaseResult {
  std::filesystem::path file;
  std::string name, kind, requirement, hazard, bound, tier;
  bool passed = false;
  double wall_time_s = 0;
  std::vector<std::string> effects;
  std::map<std::string, double> effect_seconds;
  std::map<std::string, std::string> series;  // name -> csv path relative to the results dir
  std::vector<std::string> notes;
  std::vector<MetricResult> metrics;
  std::vector<Study> studies;
  std::vector<PlotSpec> plots;
  nlohmann::json parameters = nlohmann::json::object();
  // Optional: an ASME V&V 20 comparison ("vv20": S, D, E, u_num, u_input, u_D, u_val and the
  // meaning) and the input sensitivities behind u_input ("sensitivity": input, range, SRC).
  nlohmann::json vv20, sensitivity;
  // Optional: tables for the contact model review ("review": [{title, columns, rows: [{cells,
  // passed}]}]), a row per contact model.
  nlohmann::json review;
  // Optional: the planted-defect run of `./vv mutate` ("mutation": {control, mutants: [{id, area,
  // file, breaks, status, failing, moved, ...}]}), shown in the Suite sensitivity section.
  nlohmann::json mutation;
};

// A results file that could not be read: shown in the report as a failure, never skipped silently.
struct LoadError {
  std::filesystem::path file;
  std::string message;
};

// A batch job that did not pass (./vv report --slurm, cluster/README.md): DIR/failed_jobs/<test>.json,
// written by the job that collects the others' states before the report renders. Its case may have
// no results (the run failed, timed out or never started), so the summary names the job itself.
struct FailedJob {
  std::filesystem::path file;
  std::string job, case_name, scheduler, job_id, state, detail, log;
  std::optional<int> exit_code;
  std::optional<double> elapsed_s, time_limit_s;
};

struct ResultsSet {
  std::filesystem::path dir;
  std::vector<CaseResult> cases;  // sorted by name
  std::vector<LoadError> errors;
  std::vector<FailedJob> failed_jobs;  // sorted by job name
  const CaseResult* find(const std::string& name) const;
};

// Parses one results document; throws sph::InputError naming the file, the key and what is allowed.
CaseResult parse_case(const nlohmann::json& j, const std::filesystem::path& file);
// Reads every *.json directly in dir and the failed-job markers in dir/failed_jobs (throws sph::InputError when dir is not a directory).
ResultsSet load_results(const std::filesystem::path& dir);

}  // namespace vv
