#pragma once
// The V&V report: results JSON -> OUT/report.md, OUT/index.html, OUT/plots/, OUT/results/.
#include <filesystem>
#include <optional>
#include <string>

#include "audit.hpp"
#include "document.hpp"
#include "plots.hpp"
#include "results_set.hpp"

namespace vv {

// What the audit section can say about the baseline.
struct BaselineState {
  enum class Status { not_given, missing, unreadable, present } status = Status::not_given;
  std::filesystem::path file;
  std::string error;  // unreadable: why
  AuditResult audit;  // present: the comparison
};
BaselineState compare_with_baseline(const ResultsSet& results, const std::optional<std::filesystem::path>& file);

Document build_report(const ResultsSet& results, const BaselineState& baseline, Plotter& plotter);

struct ReportOptions {
  std::filesystem::path results, out;
  std::optional<std::filesystem::path> baseline;
};
struct ReportSummary {
  std::size_t cases = 0, failed = 0, unreadable = 0, failed_jobs = 0;
};
// Renders everything; throws (std::filesystem_error, sph::InputError) only when the report cannot
// be written - failed cases are content, not errors.
ReportSummary write_report(const ReportOptions& o);

// A case failed when it says so, when any metric failed, or when it has no metric at all.
bool case_failed(const CaseResult& c);

}  // namespace vv
