// The report generator and the audit fed with fabricated results (tests/data: TEST DATA).
#include "report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "audit.hpp"
#include "gci_study.hpp"
#include "process.hpp"
#include "study.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path data_dir = VV_TEST_DATA;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch copy of the fixture results, one per test.
class Scratch : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() /
           ("vv_report_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    fs::copy(data_dir / "results", results(), fs::copy_options::recursive);
    fs::copy(data_dir / "baseline.json", baseline());
  }
  void TearDown() override { fs::remove_all(root); }
  fs::path results() const { return root / "results"; }
  fs::path baseline() const { return root / "baseline.json"; }
  fs::path out() const { return root / "out"; }
  json read(const std::string& c) const { return json::parse(slurp(results() / (c + ".json"))); }
  void write(const std::string& c, const json& j) const { std::ofstream(results() / (c + ".json")) << j.dump(2); }
  void scale_metric(const std::string& c, std::size_t m, double factor) const {
    json j = read(c);
    j["metrics"][m]["value"] = j["metrics"][m]["value"].get<double>() * factor;
    write(c, j);
  }
  vv::ProcessResult audit_exe(std::vector<std::string> extra = {}) const {
    std::vector<std::string> argv{VV_AUDIT_EXE, "--results", results().string(), "--baseline", baseline().string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return vv::run_process(argv);
  }
  vv::ProcessResult report_exe(const fs::path& baseline_file) const {
    return vv::run_process({VV_REPORT_EXE, "--results", results().string(), "--out", out().string(), "--baseline",
                            baseline_file.string()});
  }
  fs::path root;
};

vv::Study study(std::vector<double> x, std::vector<double> e, int fit_levels) {
  vv::Study s;
  s.name = "fabricated study";
  s.x = std::move(x);
  s.error = std::move(e);
  s.fit_levels = fit_levels;
  return s;
}

}  // namespace

TEST(FitOrder, ExactPowerLawGivesItsExponent) {
  const auto s = study({0.1, 0.05, 0.025, 0.0125}, {3e-2, 7.5e-3, 1.875e-3, 4.6875e-4}, 4);  // 3 x^2
  const auto f = vv::fit_order(s);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 2.0, 1e-12);        // exact data: round-off in log() only
  EXPECT_NEAR(f.order_stderr, 0.0, 1e-7);  // sqrt of a round-off-sized residual variance
}

TEST(FitOrder, SlopeAndStandardErrorMatchHandComputedLeastSquares) {
  // log x = 0, 1, 2 and log e = 0, 2, 3: slope Sxy/Sxx = 3/2; residuals -1/6, 1/3, -1/6 give
  // s^2 = SSR/(n-2) = 1/6 and stderr = sqrt(s^2/Sxx) = sqrt(1/12).
  const double e = std::exp(1.0);
  const auto f = vv::fit_order(study({1, e, e * e}, {1, e * e, e * e * e}, 3));
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.order, 1.5, 1e-12);
  EXPECT_NEAR(f.order_stderr, std::sqrt(1.0 / 12.0), 1e-12);
}

TEST(FitOrder, UsesOnlyTheFinestLevels) {
  // Coarsest level pre-asymptotic (1.8 x the power law): excluded with fit_levels = 3.
  const auto s3 = study({0.1, 0.05, 0.025, 0.0125}, {0.036, 5e-3, 1.25e-3, 3.125e-4}, 3);
  EXPECT_NEAR(vv::fit_order(s3).order, 2.0, 1e-12);
  auto s4 = s3;
  s4.fit_levels = 4;
  EXPECT_GT(std::abs(vv::fit_order(s4).order - 2.0), 0.1);
  EXPECT_TRUE(std::isnan(vv::fit_order(study({0.1, 0.05}, {1e-2, 2.5e-3}, 2)).order_stderr));
}

TEST(FitOrder, ParticleCountsAsResolutionGivePositiveOrder) {
  auto s = study({10, 20, 40}, {1e-2, 2.5e-3, 6.25e-4}, 3);  // error = N^-2
  s.finer_is_larger = true;
  EXPECT_NEAR(vv::fit_order(s).order, 2.0, 1e-12);
  EXPECT_EQ(vv::coarse_to_fine(s).front(), 0u);
}

TEST(FitOrder, NonPositiveErrorIsNotFitted) {
  const auto f = vv::fit_order(study({0.1, 0.05, 0.025}, {1e-2, 0.0, 1e-4}, 3));
  EXPECT_FALSE(f.ok);
  EXPECT_NE(f.why_not.find("positive"), std::string::npos);
}

TEST(CostToReach, InterpolatesInLogLogAndMarksExtrapolation) {
  // error = x^2, wall time = 1e-3 x^-2: E = 5e-3 lies halfway (in log) between the first two
  // levels, so x = sqrt(0.1 * 0.05) and T = sqrt(0.1 * 0.4). E = 1e-4 is below the finest level:
  // x = 0.025 (1e-4 / 6.25e-4)^(1/2) = 0.01, T = 1.6 (0.01 / 0.025)^-2 = 10.
  auto s = study({0.1, 0.05, 0.025}, {1e-2, 2.5e-3, 6.25e-4}, 3);
  s.wall_time_s = {0.1, 0.4, 1.6};
  const auto fit = vv::fit_order(s);
  const auto mid = vv::cost_to_reach(s, fit, 5e-3);
  EXPECT_EQ(mid.how, vv::CostToReach::How::interpolated);
  EXPECT_NEAR(mid.x, std::sqrt(0.1 * 0.05), 1e-12);
  EXPECT_NEAR(mid.wall_time_s, std::sqrt(0.1 * 0.4), 1e-12);
  const auto far = vv::cost_to_reach(s, fit, 1e-4);
  EXPECT_EQ(far.how, vv::CostToReach::How::extrapolated);
  EXPECT_NEAR(far.x, 0.01, 1e-12);
  EXPECT_NEAR(far.wall_time_s, 10.0, 1e-9);
  const auto coarse = vv::cost_to_reach(s, fit, 2e-2);  // the coarsest level already suffices
  EXPECT_NEAR(coarse.x, 0.1, 0.0);
  EXPECT_EQ(vv::default_targets(s), (std::vector<double>{1e-2, 1e-3, 1e-4}));
}

TEST(CostToReach, SaturatedStudyCannotReachASmallerError) {
  auto s = study({0.1, 0.05, 0.025}, {1e-3, 1e-3, 1e-3}, 3);
  s.wall_time_s = {0.1, 0.4, 1.6};
  const auto c = vv::cost_to_reach(s, vv::fit_order(s), 1e-4);
  EXPECT_EQ(c.how, vv::CostToReach::How::unreachable);
}

TEST_F(Scratch, ReportWritesEveryOutputWithFailuresFirst) {
  const auto p = report_exe(baseline());
  ASSERT_EQ(p.exit_code, 0) << p.out;
  for (const char* f :
       {"report.md", "index.html", "results/test_fixture_mms.json", "results/test_fixture_column/profile.csv"})
    EXPECT_TRUE(fs::exists(out() / f)) << f;
  for (const char* plot :
       {"conv_test_fixture_mms_velocity_L2", "wp_test_fixture_mms_velocity_L2", "agree_test_fixture_column_0"})
    for (const char* ext : {".png", ".svg"})
      EXPECT_GT(fs::file_size(out() / "plots" / (std::string(plot) + ext)), 1000u) << plot << ext;
  const std::string md = slurp(out() / "report.md");
  // The failed case (test_fixture_column) is listed before the passing ones in the summary table.
  const auto table = md.find("| Case |");
  ASSERT_NE(table, std::string::npos);
  EXPECT_LT(md.find("test_fixture_column", table), md.find("test_fixture_mms", table));
  EXPECT_LT(md.find("Failures:"), table);
  EXPECT_NE(md.find("observed order 2.000 ± 0.000"), std::string::npos);
  EXPECT_NE(md.find("extrapolated beyond the finest level"), std::string::npos);
  EXPECT_NE(md.find("Audit: PASS"), std::string::npos);
  // Section order of the contract.
  std::size_t last = 0;
  for (const char* h : {"## Summary", "## Convergence", "## Numerical uncertainty (GCI)", "## Agreement", "## What accuracy costs", "## Stability",
                        "## Effects and cost", "## Case details", "## Environment", "## Audit"}) {
    const auto at = md.find(h);
    ASSERT_NE(at, std::string::npos) << h;
    EXPECT_GT(at, last) << h;
    last = at;
  }
  EXPECT_NE(slurp(out() / "index.html").find("class=\"fail\""), std::string::npos);
}

TEST_F(Scratch, ReportSaysWhenThereIsNoBaselineAndListsUnreadableResults) {
  std::ofstream(results() / "broken.json") << "{ not json";
  const auto p = report_exe(root / "no_such_baseline.json");
  ASSERT_EQ(p.exit_code, 0) << p.out;
  const std::string md = slurp(out() / "report.md");
  EXPECT_NE(md.find("No accepted baseline yet"), std::string::npos);
  EXPECT_NE(md.find("unreadable results: " + (results() / "broken.json").string()), std::string::npos);
}

TEST_F(Scratch, ReportFailsOnlyWhenItCannotBeWritten) {
  std::ofstream(root / "file") << "x";  // --out below a regular file cannot be created
  const auto p =
      vv::run_process({VV_REPORT_EXE, "--results", results().string(), "--out", (root / "file" / "out").string()});
  EXPECT_EQ(p.exit_code, 2);
}

TEST_F(Scratch, AuditPassesUnchangedResults) {
  const auto p = audit_exe();
  EXPECT_EQ(p.exit_code, 0) << p.out;
  EXPECT_NE(p.out.find("audit: PASS"), std::string::npos);
}

TEST_F(Scratch, AuditFlagsAMetricMovedBeyondTolerance) {
  scale_metric("test_fixture_column", 0, 1 + 1e-3);  // 1e-3 relative >> default 1e-6
  const auto p = audit_exe();
  EXPECT_EQ(p.exit_code, 1) << p.out;
  EXPECT_NE(p.out.find("BEYOND TOLERANCE         test_fixture_column/top settlement"), std::string::npos) << p.out;
}

TEST_F(Scratch, AuditToleratesRoundOffAndIgnoresTimings) {
  scale_metric("test_fixture_column", 0, 1 + 1e-9);  // round-off-sized: within rel 1e-6
  scale_metric("test_fixture_mms", 2, 3.0);          // a wall time (unit s) tripled: not judged
  const auto p = audit_exe();
  EXPECT_EQ(p.exit_code, 0) << p.out;
  EXPECT_NE(p.out.find("moved (within tolerance) test_fixture_column/top settlement"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("timing (not judged)      test_fixture_mms/wall time, finest"), std::string::npos) << p.out;
}

TEST_F(Scratch, AuditUsesPerMetricOverride) {
  // max block drift has tolerance_abs 1e-7 in the baseline: 3.2e-6 -> 3.25e-6 passes, -> 3.4e-6 fails.
  json j = read("test_fixture_stack");
  j["metrics"][0]["value"] = 3.25e-6;
  write("test_fixture_stack", j);
  EXPECT_EQ(audit_exe().exit_code, 0);
  j["metrics"][0]["value"] = 3.4e-6;
  write("test_fixture_stack", j);
  EXPECT_EQ(audit_exe().exit_code, 1);
}

TEST_F(Scratch, AuditReportsVanishedAndAppearedCases) {
  json extra = read("test_fixture_stack");
  extra["case"] = "test_fixture_new";
  write("test_fixture_new", extra);
  auto p = audit_exe();
  EXPECT_EQ(p.exit_code, 0) << p.out;  // an appeared case is news, not a regression
  EXPECT_NE(p.out.find("appeared case test_fixture_new"), std::string::npos) << p.out;
  fs::remove(results() / "test_fixture_stack.json");
  p = audit_exe();
  EXPECT_EQ(p.exit_code, 1) << p.out;
  EXPECT_NE(p.out.find("VANISHED case test_fixture_stack"), std::string::npos) << p.out;
  ASSERT_EQ(report_exe(baseline()).exit_code, 0);
  const std::string md = slurp(out() / "report.md");
  EXPECT_NE(md.find("case vanished: test_fixture_stack"), std::string::npos);
  EXPECT_NE(md.find("case appeared: test_fixture_new"), std::string::npos);
}

TEST_F(Scratch, AuditJudgesAValueThatBecameNull) {
  json j = read("test_fixture_mms");
  j["metrics"][1]["value"] = nullptr;
  write("test_fixture_mms", j);
  EXPECT_EQ(audit_exe().exit_code, 1);
}

TEST_F(Scratch, AcceptRecordsCommitAndKeepsOverrides) {
  scale_metric("test_fixture_stack", 0, 2.0);
  const auto p = audit_exe({"--accept", "--commit", "abc123"});
  EXPECT_EQ(p.exit_code, 0) << p.out;
  const json b = json::parse(slurp(baseline()));
  EXPECT_EQ(b["accepted_commit"], "abc123");
  const json& drift = b["cases"]["test_fixture_stack"]["metrics"]["max block drift"];
  EXPECT_NEAR(drift["value"].get<double>(), 6.4e-6, 1e-20);  // exact doubling, stored round-trip
  EXPECT_EQ(drift["tolerance_abs"].get<double>(), 1e-7);
  EXPECT_EQ(audit_exe().exit_code, 0);  // the new baseline passes its own results
}

TEST_F(Scratch, AuditWithoutBaselineAsksForAccept) {
  fs::remove(baseline());
  const auto p = audit_exe();
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_EQ(audit_exe({"--accept"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(baseline()));
}

TEST_F(Scratch, ReportIsWrittenEvenWhenGnuplotFails) {
  setenv("GNUPLOT", "/nonexistent/gnuplot", 1);  // the override the environment variable allows
  const auto p = report_exe(baseline());
  unsetenv("GNUPLOT");
  ASSERT_EQ(p.exit_code, 0) << p.out;
  EXPECT_NE(slurp(out() / "report.md").find("plot not rendered: /nonexistent/gnuplot convergence.gp could not be run"),
            std::string::npos);
}

TEST_F(Scratch, RerenderReplacesStaleResultsInTheOutput) {
  fs::create_directories(out() / "results");
  std::ofstream(out() / "results" / "stale_case.json") << "{}";
  ASSERT_EQ(report_exe(baseline()).exit_code, 0);
  EXPECT_FALSE(fs::exists(out() / "results" / "stale_case.json"));
  EXPECT_TRUE(fs::exists(out() / "results" / "test_fixture_stack.json"));
  // Re-rendering from the copy in place (--results OUT/results) keeps it.
  const auto p = vv::run_process({VV_REPORT_EXE, "--results", (out() / "results").string(), "--out", out().string()});
  EXPECT_EQ(p.exit_code, 0) << p.out;
  EXPECT_TRUE(fs::exists(out() / "results" / "test_fixture_stack.json"));
}

// phi = 1.5 + 0.8 x^2 exactly, four levels: the GCI uses the three finest (x = 0.2, 0.1, 0.05).
vv::Study second_order_study() {
  auto s = study({0.4, 0.2, 0.1, 0.05}, {1, 1, 1, 1}, 4);
  for (double x : s.x) s.value.push_back(1.5 + 0.8 * x * x);
  s.value_label = "period (s)";
  s.reference_value = 1.5;
  return s;
}

TEST(StudyGci, ExactSecondOrderDataGivesOrderTwoAndTheExactLimit) {
  const auto g = vv::study_gci(second_order_study());
  ASSERT_TRUE(g.computed) << g.why_not;
  EXPECT_FALSE(g.of_error);
  EXPECT_EQ(g.levels, (std::array<std::size_t, 3>{3, 2, 1}));
  EXPECT_EQ(g.g.convergence, sph::analysis::Convergence::monotone);
  ASSERT_TRUE(g.has_estimate());
  // Round-off of phi (~1e-16) over eps21 = 6e-3 is ~1e-14 relative in the ratio, hence in p.
  EXPECT_NEAR(g.g.p, 2.0, 1e-10);
  EXPECT_NEAR(g.g.phi_ext21, 1.5, 1e-12);
  // e_a21 = 0.8 (0.1^2 - 0.05^2) / phi1 and GCI = 1.25 e_a21 / (2^2 - 1), Celik step 5.
  const double phi1 = 1.5 + 0.8 * 0.0025;
  EXPECT_NEAR(g.g.gci_fine21, 1.25 * (0.8 * 0.0075 / phi1) / 3, 1e-12);
  EXPECT_NEAR(g.band(), 1.25 * 0.8 * 0.0075 / 3, 1e-12);
}

TEST(StudyGci, OscillatorySequenceHasNoEstimate) {
  auto s = study({0.4, 0.2, 0.1}, {1, 1, 1}, 3);
  s.value = {1.0, 1.2, 0.9};  // eps32 = +0.2, eps21 = -0.3: the sign alternates
  const auto g = vv::study_gci(s);
  ASSERT_TRUE(g.computed) << g.why_not;
  EXPECT_EQ(g.g.convergence, sph::analysis::Convergence::oscillatory);
  EXPECT_FALSE(g.has_estimate());
  EXPECT_TRUE(std::isnan(g.band()));
}

TEST(StudyGci, WithoutValueTheErrorIsPhiAndTwoLevelsAreNotEnough) {
  const auto s = study({0.1, 0.05, 0.025}, {1e-2, 2.5e-3, 6.25e-4}, 3);  // 1 x^2: limit 0
  const auto g = vv::study_gci(s);
  ASSERT_TRUE(g.computed) << g.why_not;
  EXPECT_TRUE(g.of_error);
  EXPECT_NEAR(g.g.p, 2.0, 1e-10);
  EXPECT_NEAR(g.g.phi_ext21, 0.0, 1e-15);
  const auto two = vv::study_gci(study({0.1, 0.05}, {1e-2, 2.5e-3}, 2));
  EXPECT_FALSE(two.computed);
  EXPECT_NE(two.why_not.find("needs 3 levels"), std::string::npos);
}

json study_json(const vv::Study& s) {
  return {{"name", s.name}, {"x_label", "dx (m)"}, {"x", s.x}, {"error", s.error}, {"value", s.value},
          {"value_label", s.value_label}};
}

TEST_F(Scratch, ReportShowsGciPerStudyAndStatesOscillation) {
  json c = read("test_fixture_stack");
  c["case"] = "test_fixture_gci";
  auto exact = second_order_study();
  exact.name = "exact";
  auto osc = study({0.4, 0.2, 0.1}, {1, 1, 1}, 3);
  osc.name = "wobbly";
  osc.value = {1.0, 1.2, 0.9};
  c["studies"] = json::array({study_json(exact), study_json(osc)});
  c["studies"][0]["reference_value"] = 1.5;
  write("test_fixture_gci", c);
  ASSERT_EQ(report_exe(baseline()).exit_code, 0);
  const std::string md = slurp(out() / "report.md");
  const auto at = md.find("### test_fixture_gci: exact");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NE(md.find("| apparent order p | 2 |", at), std::string::npos);
  EXPECT_NE(md.find("| extrapolated value phi_ext21 | 1.5 |", at), std::string::npos);
  const auto wob = md.find("### test_fixture_gci: wobbly");
  ASSERT_NE(wob, std::string::npos);
  EXPECT_NE(md.find("| classification | oscillatory |", wob), std::string::npos);
  EXPECT_NE(md.find("| apparent order p | not defined (oscillatory) |", wob), std::string::npos);
  for (const char* ext : {".png", ".svg"})
    EXPECT_GT(fs::file_size(out() / "plots" / (std::string("gci_test_fixture_gci_exact") + ext)), 1000u) << ext;
}

TEST_F(Scratch, SummaryListsJudgedMetricsOnlyAndCaseDetailsTheRest) {
  ASSERT_EQ(report_exe(baseline()).exit_code, 0);
  const std::string md = slurp(out() / "report.md");
  const auto table = md.find("| Case |"), end = md.find("## Convergence");
  ASSERT_NE(table, std::string::npos);
  const std::string summary = md.substr(table, end - table);
  EXPECT_EQ(summary.find("wall time, finest"), std::string::npos);  // an info metric of test_fixture_mms
  EXPECT_NE(md.find("wall time, finest", md.find("## Case details")), std::string::npos);
}

TEST_F(Scratch, AuditComparesGciOfEachStudy) {
  ASSERT_EQ(audit_exe({"--accept", "--commit", "abc"}).exit_code, 0);
  const json b = json::parse(slurp(baseline()));
  const json& m = b["cases"]["test_fixture_mms"]["metrics"];
  ASSERT_TRUE(m.contains("gci:velocity L2:p"));
  ASSERT_TRUE(m.contains("gci:velocity L2:gci_fine"));
  // The finest error moved by 1e-3: no metric of the case changes, the GCI does.
  json j = read("test_fixture_mms");
  j["studies"][0]["error"][3] = j["studies"][0]["error"][3].get<double>() * (1 + 1e-3);
  write("test_fixture_mms", j);
  const auto p = audit_exe();
  EXPECT_EQ(p.exit_code, 1) << p.out;
  EXPECT_NE(p.out.find("BEYOND TOLERANCE         test_fixture_mms/gci:velocity L2:p"), std::string::npos) << p.out;
}

TEST_F(Scratch, AuditOfOneTierIgnoresTheOtherTiersCases) {
  json full = read("test_fixture_stack");
  full["case"] = "test_fixture_stack_full";  // full tier by its name
  write("test_fixture_stack_full", full);
  json tagged = read("test_fixture_stack");
  tagged["case"] = "test_fixture_deep";
  tagged["tier"] = "full";  // full tier by its field
  write("test_fixture_deep", tagged);
  ASSERT_EQ(audit_exe({"--accept", "--commit", "abc"}).exit_code, 0);
  json b = json::parse(slurp(baseline()));
  EXPECT_EQ(b["cases"]["test_fixture_stack_full"]["tier"], "full");
  EXPECT_EQ(b["cases"]["test_fixture_deep"]["tier"], "full");
  EXPECT_EQ(b["cases"]["test_fixture_stack"]["tier"], "quick");
  // A quick-tier run: the full-tier cases are not in the results and are not vanished.
  fs::remove(results() / "test_fixture_stack_full.json");
  fs::remove(results() / "test_fixture_deep.json");
  auto p = audit_exe();
  EXPECT_EQ(p.exit_code, 0) << p.out;
  EXPECT_NE(p.out.find("audited tiers: quick"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("not audited (other tier) test_fixture_stack_full (full, baseline only)"), std::string::npos);
  // Asking for both tiers makes them vanished; a quick case lost is vanished either way.
  p = audit_exe({"--tier", "quick,full"});
  EXPECT_EQ(p.exit_code, 1) << p.out;
  EXPECT_NE(p.out.find("VANISHED case test_fixture_deep"), std::string::npos) << p.out;
  // Accepting a quick run keeps the full-tier cases of the baseline.
  ASSERT_EQ(audit_exe({"--accept", "--commit", "def"}).exit_code, 0);
  b = json::parse(slurp(baseline()));
  EXPECT_EQ(b["cases"]["test_fixture_deep"]["accepted_commit"], "abc");
  EXPECT_EQ(b["cases"]["test_fixture_stack"]["accepted_commit"], "def");
  fs::remove(results() / "test_fixture_stack.json");  // a quick case lost is vanished
  p = audit_exe({"--tier", "quick"});
  EXPECT_EQ(p.exit_code, 1) << p.out;
  EXPECT_NE(p.out.find("VANISHED case test_fixture_stack\n"), std::string::npos) << p.out;
  EXPECT_EQ(audit_exe({"--tier", "fast"}).exit_code, 2);  // not a tier
}

// A case's V&V 20 comparison becomes a table with E, the three uncertainties, u_val and the
// verdict (red when |E| > 2 u_val), and its sensitivities a table of their own.
TEST_F(Scratch, ReportShowsTheVV20ComparisonAndTheSensitivities) {
  json c = read("test_fixture_stack");
  c["case"] = "test_fixture_vv20";
  c["vv20"] = {{"S_m", 0.54}, {"S_level", "fine"}, {"D_m", 0.68}, {"E_m", -0.14}, {"u_num_m", 0.003},
               {"u_input_m", 0.02}, {"u_D_m", 0.007}, {"u_val_m", 0.0214}, {"meaning", "established"}};
  c["sensitivity"] = json::array({{{"input", "friction_angle"}, {"low", 18.3}, {"high", 21.3}, {"unit", "deg"}, {"src", -0.76}}});
  write("test_fixture_vv20", c);
  ASSERT_EQ(report_exe(baseline()).exit_code, 0);
  const std::string md = slurp(out() / "report.md");
  const auto at = md.find("### test_fixture_vv20");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NE(md.find("| E = S - D | -14 cm |", at), std::string::npos);
  EXPECT_NE(md.find("| u_val | 2.14 cm |", at), std::string::npos);
  EXPECT_NE(md.find("| \\|E\\| / u_val | **6.54** | established |", at), std::string::npos);
  EXPECT_NE(md.find("| friction_angle | 18.3 - 21.3 deg | -0.76 |", at), std::string::npos);
}

// The planted-defect run (`./vv mutate`, tier "mutation"): the report's Suite sensitivity section
// states the kill rate, lists the survivor in red with the physics it breaks, and gives a row per
// mutant; the audit holds each mutant's status, so a mutant that was killed and now survives fails
// it, while a quick-tier audit neither audits nor misses the mutation run.
TEST_F(Scratch, SuiteSensitivityIsReportedAndAMutantThatNowSurvivesFailsTheAudit) {
  auto metric = [](const std::string& name, double v, const std::string& check, double tol, bool passed) {
    return json{{"name", name}, {"value", v}, {"reference", nullptr}, {"tolerance", tol}, {"unit", "-"},
                {"source", ""}, {"check", check}, {"passed", passed}};
  };
  auto write_run = [&](bool second_killed) {
    const double rate = second_killed ? 1.0 : 0.5;
    json c = {{"case", "test_fixture_mutation"}, {"kind", "verification"}, {"tier", "mutation"},
              {"requirement", "The suite shall notice planted defects"}, {"passed", second_killed},
              {"wall_time_s", 10.0}, {"effects", json::array()}, {"series", json::object()}, {"notes", json::array()}};
    c["metrics"] = {metric("killed: m1", 1, "info", 0, true), metric("killed: m2", second_killed ? 1 : 0, "info", 0, true),
                    metric("kill rate", rate, "at_least", 0.9, rate >= 0.9),
                    metric("killed by tests", 1, "info", 0, true), metric("killed by the audit only", second_killed ? 1 : 0, "info", 0, true),
                    metric("survived", second_killed ? 0 : 1, "info", 0, true)};
    c["mutation"] = {{"control", {{"commit", "abc"}, {"moved_against_accepted", json::array()}}},
                     {"mutants", {{{"id", "m1"}, {"area", "kernel"}, {"file", "k.cpp"}, {"breaks", "the kernel constant"},
                                   {"status", "killed by tests"}, {"failing", {"kernel.unit (Failed)"}}, {"seconds", 12.0}},
                                  {{"id", "m2"}, {"area", "contact"}, {"file", "c.cpp"}, {"breaks", "the Coulomb cap"},
                                   {"status", second_killed ? "killed by audit" : "survived"}, {"failing", json::array()},
                                   {"moved", second_killed ? json{"sliding/distance"} : json::array()}, {"seconds", 300.0}}}}};
    write("test_fixture_mutation", c);
  };
  write_run(true);
  ASSERT_EQ(audit_exe({"--accept", "--commit", "abc"}).exit_code, 0);
  write_run(false);
  ASSERT_EQ(report_exe(baseline()).exit_code, 0);
  const std::string md = slurp(out() / "report.md");
  const auto at = md.find("## Suite sensitivity");
  ASSERT_NE(at, std::string::npos) << md;
  EXPECT_NE(md.find("Kill rate 50.0 % (requirement ≥ 90 %): 1 of 2 mutants killed", at), std::string::npos) << md;
  EXPECT_NE(md.find("m2 (survived; c.cpp): the Coulomb cap", at), std::string::npos) << md;
  EXPECT_NE(md.find("| m1 | kernel | the kernel constant |", at), std::string::npos) << md;
  EXPECT_NE(md.find("kernel.unit (Failed)", at), std::string::npos) << md;
  auto p = audit_exe();
  EXPECT_EQ(p.exit_code, 1) << p.out;
  EXPECT_NE(p.out.find("test_fixture_mutation/killed: m2: 1 -> 0"), std::string::npos) << p.out;
  p = audit_exe({"--tier", "quick"});
  EXPECT_EQ(p.exit_code, 0) << p.out;
  fs::remove(results() / "test_fixture_mutation.json");
  p = audit_exe();  // a quick-tier results directory without the mutation run: not vanished
  EXPECT_EQ(p.exit_code, 0) << p.out;
}

// A batch job that failed (./vv report --slurm writes DIR/failed_jobs/<test>.json) is named in the
// summary, in red, with its state; a case it left without results gets a red row of its own, and
// the marker is copied into the report's results.
TEST_F(Scratch, SummaryNamesAFailedBatchJobInRed) {
  fs::create_directories(results() / "failed_jobs");
  std::ofstream(results() / "failed_jobs" / "test_fixture_slow.run.json")
      << json{{"job", "test_fixture_slow.run"}, {"case", "test_fixture_slow"}, {"scheduler", "slurm"}, {"job_id", "41"},
              {"state", "TIMEOUT"}, {"elapsed_s", 60}, {"time_limit_s", 60}, {"detail", "killed at the job's time limit of 60 s"}}
             .dump();
  const auto p = report_exe(baseline());
  ASSERT_EQ(p.exit_code, 0) << p.out;
  EXPECT_NE(p.out.find("1 batch jobs failed"), std::string::npos) << p.out;
  const std::string md = slurp(out() / "report.md");
  EXPECT_NE(md.find("**job test_fixture_slow.run (slurm 41): TIMEOUT"), std::string::npos) << md;
  EXPECT_NE(md.find("1 batch jobs failed"), std::string::npos);
  const std::string html = slurp(out() / "index.html");
  EXPECT_NE(html.find("<li class=\"fail\">job test_fixture_slow.run (slurm 41): TIMEOUT"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"fail\">FAIL (job TIMEOUT)</td>"), std::string::npos);
  EXPECT_TRUE(fs::exists(out() / "results" / "failed_jobs" / "test_fixture_slow.run.json"));
  // A marker that is not one is a failure too, never skipped.
  std::ofstream(results() / "failed_jobs" / "bad.json") << "{}";
  ASSERT_EQ(report_exe(baseline()).exit_code, 0);
  EXPECT_NE(slurp(out() / "report.md").find("not a failed-job marker"), std::string::npos);
}
