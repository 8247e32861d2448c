#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "core/error.hpp"
#include "environment.hpp"
#include "gci_study.hpp"
#include "sensitivity.hpp"
#include "study.hpp"

namespace vv {
namespace fs = std::filesystem;
namespace {

std::string fmt(double v, const char* f = "%.6g") {
  if (std::isnan(v)) return "n/a";
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string fmt(const std::optional<double>& v) { return v ? fmt(*v) : "n/a"; }
// "-" and "1" mark dimensionless metrics in the results.
std::string with_unit(const std::string& v, const std::string& unit) {
  return unit.empty() || unit == "-" || unit == "1" || v == "n/a" ? v : v + " " + unit;
}
std::string seconds(double s) { return fmt(s, "%.3g") + " s"; }

std::string tolerance_text(const MetricResult& m) {
  const std::string t = with_unit(fmt(m.tolerance), m.unit);
  if (m.check == "absolute") return "|value - ref| ≤ " + t;
  if (m.check == "relative") return "|value - ref| ≤ " + fmt(m.tolerance) + " |ref|";
  if (m.check == "at_most") return "value ≤ " + t;
  if (m.check == "at_least") return "value ≥ " + t;
  return "info (not judged)";
}

std::string reference_text(const MetricResult& m) {
  std::string r = m.reference ? with_unit(fmt(*m.reference), m.unit) : "-";
  if (!m.source.empty()) r += "\n(" + m.source + ")";
  return r;
}

Cell verdict(bool passed) { return passed ? Cell{"pass", Style::pass} : Cell{"FAIL", Style::fail}; }
bool judged(const MetricResult& m) { return m.check != "info"; }
bool in_summary(const MetricResult& m) { return judged(m) || !m.passed; }

// Cases with failures first, then by name; within a case, failed metrics first.
std::vector<const CaseResult*> failures_first(const ResultsSet& r) {
  std::vector<const CaseResult*> v;
  for (const auto& c : r.cases) v.push_back(&c);
  std::stable_sort(v.begin(), v.end(), [](auto* a, auto* b) { return case_failed(*a) > case_failed(*b); });
  return v;
}

// "job six_block_sample_03.run (slurm 12_3): TIMEOUT after 60 s of its 60 s limit; <detail>"
std::string job_failure_text(const FailedJob& j) {
  std::string t = "job " + j.job;
  if (!j.scheduler.empty() || !j.job_id.empty()) t += " (" + j.scheduler + (j.job_id.empty() ? "" : " " + j.job_id) + ")";
  t += ": " + j.state;
  if (j.exit_code) t += ", exit status " + std::to_string(*j.exit_code);
  const bool ran = j.state != "NOT_RUN" && j.state != "NEVER_STARTED";
  if (ran && j.elapsed_s) t += ", after " + seconds(*j.elapsed_s);
  if (ran && j.time_limit_s && *j.time_limit_s > 0) t += " (limit " + seconds(*j.time_limit_s) + ")";
  if (!j.detail.empty()) t += "; " + j.detail;
  if (!j.log.empty()) t += "; log " + j.log;
  return t;
}

// The jobs that failed themselves before those not run because of them (a check after its run).
std::vector<const FailedJob*> causes_first(const std::vector<FailedJob>& jobs) {
  std::vector<const FailedJob*> v;
  for (const auto& j : jobs) v.push_back(&j);
  std::stable_sort(v.begin(), v.end(), [](auto* a, auto* b) { return (a->state == "NOT_RUN") < (b->state == "NOT_RUN"); });
  return v;
}

Section summary(const ResultsSet& r) {
  Section s{"summary", "Summary"};
  std::size_t failed = 0, metrics = 0, failed_metrics = 0, info = 0;
  for (const auto& c : r.cases) {
    failed += case_failed(c);
    for (const auto& m : c.metrics) {
      metrics += in_summary(m);
      info += !in_summary(m);
      failed_metrics += !m.passed;
    }
  }
  const bool all_ok = failed == 0 && r.errors.empty() && r.failed_jobs.empty() && !r.cases.empty();
  s.blocks.push_back(
      Paragraph{std::to_string(r.cases.size()) + " cases, " + std::to_string(r.cases.size() - failed) + " passed, " +
                    std::to_string(failed) + " failed; " + std::to_string(metrics) + " judged metrics, " +
                    std::to_string(failed_metrics) + " failed" +
                    (r.errors.empty() ? "" : "; " + std::to_string(r.errors.size()) + " results files unreadable") +
                    (r.failed_jobs.empty() ? "" : "; " + std::to_string(r.failed_jobs.size()) + " batch jobs failed") +
                    (r.cases.empty() ? ". No results: no case ran." : ".") +
                    (info ? " " + std::to_string(info) + " info metrics (not judged) are in Case details." : ""),
                all_ok ? Style::pass : Style::fail});
  BulletList fails;
  for (const auto& e : r.errors) fails.items.push_back({"unreadable results: " + e.message, Style::fail});
  // A failed batch job by its name first: its case may have no results at all (timed out, never ran).
  for (const auto* j : causes_first(r.failed_jobs)) fails.items.push_back({job_failure_text(*j), Style::fail});
  for (const auto* c : failures_first(r)) {
    if (!case_failed(*c)) break;
    if (c->metrics.empty()) fails.items.push_back({c->name + ": wrote no metrics", Style::fail});
    for (const auto& m : c->metrics)
      if (!m.passed)
        fails.items.push_back({c->name + ": " + m.name + " = " + with_unit(fmt(m.value), m.unit) + ", required " +
                                   tolerance_text(m) + (m.reference ? " (ref " + fmt(*m.reference) + ")" : ""),
                               Style::fail});
    if (!c->passed && std::all_of(c->metrics.begin(), c->metrics.end(), [](auto& m) { return m.passed; }) &&
        !c->metrics.empty())
      fails.items.push_back({c->name + ": the case reports failure", Style::fail});
  }
  if (!fails.items.empty()) {
    s.blocks.push_back(Paragraph{"Failures:", Style::fail});
    s.blocks.push_back(fails);
  }
  // One row per case: the table a reviewer reads in 30 seconds; the metric table follows.
  Table cases{{"Case", "Kind, tier", "Result", "Judged metrics passed", "Failed metrics", "Wall time"}, {}};
  for (const auto* c : failures_first(r)) {
    std::size_t n = 0, ok = 0;
    std::string failing;
    for (const auto& m : c->metrics) {
      if (!in_summary(m)) continue;
      ++n;
      ok += m.passed;
      if (!m.passed) failing += (failing.empty() ? "" : "\n") + m.name;
    }
    const bool bad = case_failed(*c);
    cases.rows.push_back({{c->name, bad ? Style::fail : Style::plain},
                          {c->kind + ", " + c->tier},
                          verdict(!bad),
                          {std::to_string(ok) + " / " + std::to_string(n), ok < n ? Style::fail : Style::plain},
                          {failing.empty() ? "-" : failing, failing.empty() ? Style::plain : Style::fail},
                          {seconds(c->wall_time_s)}});
  }
  // A case whose job failed before it wrote results has no row above: one from its marker.
  std::set<std::string> rowed;
  for (const auto* jp : causes_first(r.failed_jobs)) {
    const FailedJob& j = *jp;
    const std::string name = j.case_name.empty() ? j.job : j.case_name;
    if (r.find(name) || !rowed.insert(name).second) continue;
    cases.rows.insert(cases.rows.begin(), {{name, Style::fail},
                                           {"-"},
                                           {"FAIL (job " + j.state + ")", Style::fail},
                                           {"no results", Style::fail},
                                           {job_failure_text(j), Style::fail},
                                           {j.elapsed_s ? seconds(*j.elapsed_s) : "-"}});
  }
  if (!cases.rows.empty()) s.blocks.push_back(cases);
  // Only judged metrics (and any metric that failed): what a reviewer reads first. Info metrics
  // (per-level values, wall times) are in "Case details".
  Table t{{"Case", "Requirement", "Metric", "Reference (source)", "Value", "Tolerance", "Result", "Wall time"},
          {},
          "summary"};
  for (const auto* c : failures_first(r)) {
    std::vector<const MetricResult*> ms;
    for (const auto& m : c->metrics)
      if (in_summary(m)) ms.push_back(&m);
    std::stable_sort(ms.begin(), ms.end(), [](auto* a, auto* b) { return a->passed < b->passed; });
    const Style cs = case_failed(*c) ? Style::fail : Style::plain;
    const Cell name{c->name + "\n(" + c->kind + ", " + c->tier + ")", cs};
    if (ms.empty())
      t.rows.push_back({name,
                        {c->requirement},
                        {c->metrics.empty() ? "(none)" : "(no judged metric; see Case details)", Style::muted},
                        {},
                        {},
                        {},
                        c->metrics.empty() ? verdict(false) : Cell{"info", Style::muted},
                        {seconds(c->wall_time_s)}});
    for (std::size_t i = 0; i < ms.size(); ++i) {
      const auto& m = *ms[i];
      const bool first = i == 0;
      t.rows.push_back({first ? name : Cell{},
                        {first ? c->requirement : ""},
                        {m.name, m.passed ? Style::plain : Style::fail},
                        {reference_text(m)},
                        {with_unit(fmt(m.value), m.unit), m.passed ? Style::plain : Style::fail},
                        {tolerance_text(m), judged(m) ? Style::plain : Style::muted},
                        verdict(m.passed),
                        {first ? seconds(c->wall_time_s) : ""}});
    }
  }
  if (!t.rows.empty()) s.blocks.push_back(t);
  return s;
}

std::string order_text(const OrderFit& f, int levels) {
  if (!f.ok) return "no fit: " + f.why_not;
  return "observed order " + fmt(f.order, "%.3f") +
         (std::isnan(f.order_stderr) ? " (2 levels: no standard error)" : " ± " + fmt(f.order_stderr, "%.3f")) +
         ", least squares on log(error) vs log(x) over the finest " + std::to_string(levels) + " levels";
}

void add_plot(Section& s, const PlotOutcome& p, const std::string& alt) {
  if (p.ok)
    s.blocks.push_back(Image{p.png, p.svg, alt});
  else
    s.blocks.push_back(Paragraph{"plot not rendered: " + p.error, Style::fail});
}

std::string study_title(const CaseResult& c, const Study& st) { return c.name + ": " + st.name; }

void convergence(Document& d, const ResultsSet& r, Plotter& plotter) {
  Section s{"convergence", "Convergence"};
  s.blocks.push_back(
      Paragraph{"Error against resolution on log-log axes. The observed order is the slope of a least-squares "
                "line through the finest levels only (the asymptotic range, as in MOOSE's convergence "
                "studies), ± its standard error from the scatter; the dotted line is the expected order "
                "drawn through the finest level."});
  d.sections.push_back(s);
  bool any = false;
  for (const auto& c : r.cases)
    for (const auto& st : c.studies) {
      any = true;
      const OrderFit fit = fit_order(st);
      Section sub{"conv-" + slug(c.name + "-" + st.name), study_title(c, st), 3};
      add_plot(sub, plotter.convergence("conv_" + slug(c.name) + "_" + slug(st.name), st, fit, study_title(c, st)),
               "convergence: " + study_title(c, st));
      std::string text = order_text(fit, st.fit_levels);
      if (st.expected_order) text += "; expected " + fmt(*st.expected_order);
      if (st.fitted_order)
        text += ". The case's own fit: " + fmt(*st.fitted_order, "%.3f") +
                (st.order_stderr ? " ± " + fmt(*st.order_stderr, "%.3f") : "");
      sub.blocks.push_back(Paragraph{text + "."});
      Table t{{st.x_label.empty() ? "x" : st.x_label, st.error_label.empty() ? "error" : st.error_label, "wall time",
               "in fit"},
              {}};
      const auto lv = coarse_to_fine(st);
      for (std::size_t k = 0; k < lv.size(); ++k) {
        const auto i = lv[k];
        t.rows.push_back({{fmt(st.x[i])},
                          {fmt(st.error[i])},
                          {st.wall_time_s.empty() ? "-" : seconds(st.wall_time_s[i])},
                          {k + static_cast<std::size_t>(st.fit_levels) >= lv.size() ? "yes" : "no"}});
      }
      sub.blocks.push_back(t);
      d.sections.push_back(sub);
    }
  if (!any) d.sections.back().blocks.push_back(Paragraph{"No case wrote a resolution study.", Style::muted});
}

// Asymptotic-range verdict (reports/README.md). Roache's GCI32/(r21^p GCI21) within 1 +- 0.1:
// Celik's worked examples, in the asymptotic range, lie within 1 +- 0.03, and the ratio equals
// |phi1/phi2| for three grids, so a departure of 0.1 means the two finest levels still differ by
// 10 %. The apparent order within half an order of the expected one: formal orders of the
// schemes here differ by at least one (or by a half for lattice errors), so a larger gap says the
// coarse level is not yet governed by the leading error term.
constexpr double kAsymptoticRatioTol = 0.1;
constexpr double kOrderGapTol = 0.5;

std::string asymptotic_text(const Study& st, const StudyGci& g) {
  const double ratio = g.g.asymptotic_ratio;
  const bool has_expected = st.expected_order && *st.expected_order > 0;
  // For an error measure that converges to 0 the ratio is |phi1/phi2| ~ r21^-p by construction:
  // only the order test says something.
  const bool use_ratio = !g.of_error;
  const bool ratio_ok = std::abs(ratio - 1) <= kAsymptoticRatioTol;
  const bool order_ok = std::abs(g.g.p - (has_expected ? *st.expected_order : 0)) <= kOrderGapTol;
  if (!use_ratio && !has_expected)
    return "not judged: phi is an error measure (GCI32/(r21^p GCI21) = |phi1/phi2| = " + fmt(ratio, "%.4g") +
           " by construction) and the study states no expected order";
  std::string t = std::string((!use_ratio || ratio_ok) && (!has_expected || order_ok) ? "yes" : "no") + ": ";
  if (use_ratio)
    t += "GCI32/(r21^p GCI21) = " + fmt(ratio, "%.4g") + (ratio_ok ? " (within 1 ± 0.1)" : " (outside 1 ± 0.1)");
  if (has_expected)
    t += std::string(use_ratio ? "; " : "") + "p = " + fmt(g.g.p, "%.3g") + " against expected " +
         fmt(*st.expected_order) + (order_ok ? " (within ± 0.5)" : " (more than 0.5 apart)");
  return t;
}

void gci_section(Document& d, const ResultsSet& r, Plotter& plotter) {
  Section s{"gci", "Numerical uncertainty (GCI)"};
  s.blocks.push_back(Paragraph{
      "Grid convergence index by the three-grid procedure of Celik et al. (2008, J. Fluids Eng. 130:078001) on "
      "the three finest levels of every study with at least three levels (solver/analysis/gci.hpp): apparent "
      "order p (fixed-point iteration, Brent's method when it fails), extrapolated value phi_ext21, approximate "
      "and extrapolated relative errors e_a21 and e_ext21, and GCI_fine21 = 1.25 e_a21 / (r21^p - 1), the "
      "relative uncertainty band of the finest level's value. phi is the study's \"value\" (the computed "
      "quantity) when it gives one; otherwise it is the error measure itself, and then the GCI bounds the "
      "uncertainty of that measure (how far the finest level's error may lie from its grid-converged limit), "
      "not the uncertainty of the solution. Oscillatory, divergent and round-off-converged sequences are "
      "stated as such and given no order or GCI."});
  d.sections.push_back(s);
  bool any = false;
  for (const auto& c : r.cases)
    for (const auto& st : c.studies) {
      if (st.x.size() < 3) continue;
      any = true;
      const StudyGci g = study_gci(st);
      Section sub{"gci-" + slug(c.name + "-" + st.name), study_title(c, st), 3};
      if (!g.computed) {
        sub.blocks.push_back(Paragraph{"No GCI: " + g.why_not + ".", Style::fail});
        d.sections.push_back(sub);
        continue;
      }
      add_plot(sub, plotter.gci("gci_" + slug(c.name) + "_" + slug(st.name), st, g, study_title(c, st)),
               "GCI: " + study_title(c, st));
      sub.blocks.push_back(Paragraph{
          (g.of_error ? "phi = the error measure " + g.phi_label +
                            " (the study gives no value): the GCI bounds the uncertainty of this error measure. "
                      : "phi = " + g.phi_label + ". ") +
              "Result: " + g.g.sentence + "."});
      const std::string xl = st.x_label.empty() ? "x" : st.x_label;
      const auto [f, m, k] = g.levels;
      const auto level = [&](std::size_t i, const char* which) {
        return Cell{std::string(which) + ": " + xl + " = " + fmt(st.x[i])};
      };
      const std::string undefined = "not defined (" + std::string(sph::analysis::to_string(g.g.convergence)) + ")";
      const auto est = [&](double v, const char* f2 = "%.6g") {
        return g.has_estimate() ? Cell{fmt(v, f2)} : Cell{undefined, Style::muted};
      };
      Table t{{"Quantity", "Value"}, {}};
      t.rows.push_back({level(f, "fine (1)"), {"phi1 = " + fmt(g.g.phi1)}});
      t.rows.push_back({level(m, "medium (2)"), {"phi2 = " + fmt(g.g.phi2)}});
      t.rows.push_back({level(k, "coarse (3)"), {"phi3 = " + fmt(g.g.phi3)}});
      t.rows.push_back({{"refinement ratios r21, r32"}, {fmt(g.g.r21, "%.4g") + ", " + fmt(g.g.r32, "%.4g")}});
      t.rows.push_back({{"classification"},
                        {sph::analysis::to_string(g.g.convergence)}});
      t.rows.push_back({{"apparent order p"}, est(g.g.p, "%.4g")});
      t.rows.push_back({{"extrapolated value phi_ext21"}, est(g.g.phi_ext21)});
      if (st.reference_value)
        t.rows.push_back({{"reference value (|phi_ext21 - ref|)"},
                          {fmt(*st.reference_value) +
                           (g.has_estimate() ? " (" + fmt(std::abs(g.g.phi_ext21 - *st.reference_value), "%.3g") + ")"
                                             : "")}});
      t.rows.push_back({{"e_a21 = |phi1 - phi2| / |phi1|"}, {fmt(g.g.e_a21, "%.4g")}});
      t.rows.push_back({{"e_ext21 = |phi_ext21 - phi1| / |phi_ext21|"}, est(g.g.e_ext21, "%.4g")});
      t.rows.push_back({{"GCI_fine21 (relative; band ± GCI |phi1|)"},
                        g.has_estimate() ? Cell{fmt(100 * g.g.gci_fine21, "%.4g") + " % (± " + fmt(g.band(), "%.4g") +
                                                ")"}
                                         : Cell{undefined, Style::muted}});
      t.rows.push_back({{"in the asymptotic range"},
                        g.has_estimate() ? Cell{asymptotic_text(st, g)} : Cell{undefined, Style::muted}});
      sub.blocks.push_back(t);
      d.sections.push_back(sub);
    }
  if (!any)
    d.sections.back().blocks.push_back(Paragraph{"No case wrote a resolution study with three or more levels.",
                                                 Style::muted});
}

// ASME V&V 20-2009 per validation comparison that a case wrote ("vv20"), and the input
// sensitivities behind its u_input ("sensitivity").
void validation_uncertainty(Document& d, const ResultsSet& r) {
  Section s{"vv20", "Validation uncertainty (ASME V&V 20)"};
  s.blocks.push_back(Paragraph{
      "Comparison error E = S - D (simulation minus experiment) against the validation uncertainty "
      "u_val = sqrt(u_num^2 + u_input^2 + u_D^2): numerical (GCI), input (propagated scatter of the measured "
      "inputs) and experimental (reading of the data). |E| <= u_val: the model error is not distinguishable "
      "from zero; u_val < |E| <= 2 u_val: indicated; |E| > 2 u_val: established, delta_model ~ E."});
  bool any = false;
  std::vector<Section> subs;
  const auto num = [](const nlohmann::json& v, const char* key) {
    return v.contains(key) && v[key].is_number() ? v[key].get<double>() : std::numeric_limits<double>::quiet_NaN();
  };
  for (const auto& c : r.cases) {
    if (c.vv20.is_null()) continue;
    any = true;
    const auto& v = c.vv20;
    const double E = num(v, "E_m"), u_val = num(v, "u_val_m");
    Table t{{"Quantity", "Value", "Basis"}, {}};
    const auto cm = [](double m) { return fmt(100 * m, "%.3g") + " cm"; };
    t.rows.push_back({{"S (simulation)"}, {cm(num(v, "S_m"))}, {v.value("S_level", "")}});
    t.rows.push_back({{"D (experiment)"}, {cm(num(v, "D_m"))}, {""}});
    t.rows.push_back({{"E = S - D"}, {cm(E)}, {""}});
    t.rows.push_back({{"u_num"}, {cm(num(v, "u_num_m"))}, {v.value("u_num_basis", "")}});
    std::string sample;
    if (v.contains("sample") && v["sample"].is_object())
      sample = v["sample"].value("design", "") + ", " + std::to_string(v["sample"].value("points", 0)) + " points";
    t.rows.push_back({{"u_input"}, {cm(num(v, "u_input_m"))}, {sample}});
    t.rows.push_back({{"u_D"}, {cm(num(v, "u_D_m"))}, {"reading of the experiment"}});
    t.rows.push_back({{"u_val"}, {cm(u_val)}, {""}});
    const double ratio = std::abs(E) / u_val;
    t.rows.push_back({{"|E| / u_val"}, {fmt(ratio, "%.3g"), ratio > 2 ? Style::fail : Style::plain}, {v.value("meaning", "")}});
    Section sub{"vv20-" + slug(c.name), c.name, 3};
    sub.blocks.push_back(t);
    if (c.sensitivity.is_array() && !c.sensitivity.empty()) {
      Table st{{"Input", "Range", "Standardised regression coefficient"}, {}};
      for (const auto& e : c.sensitivity)
        st.rows.push_back({{e.value("input", "")},
                           {fmt(num(e, "low"), "%.4g") + " - " + fmt(num(e, "high"), "%.4g") + (e.value("unit", "-") == "-" ? "" : " " + e.value("unit", ""))},
                           {fmt(num(e, "src"), "%.3g")}});
      sub.blocks.push_back(Paragraph{"Sensitivity of S to each input over its stated range (" + c.name + "):"});
      sub.blocks.push_back(st);
    }
    subs.push_back(sub);
  }
  if (!any)
    s.blocks.push_back(Paragraph{"No validation comparison ran (the six-block gather is in the full tier).", Style::muted});
  d.sections.push_back(s);
  d.sections.insert(d.sections.end(), subs.begin(), subs.end());
}

// The metrics shown with an agreement plot: those the plot names, else all of the case's.
Table metric_table(const CaseResult& c, const std::vector<std::string>& only) {
  Table t{{"Metric", "Value", "Reference (source)", "Tolerance", "Result"}, {}};
  for (const auto& m : c.metrics)
    if (!m.is_timing() && (only.empty() || std::find(only.begin(), only.end(), m.name) != only.end()))
      t.rows.push_back({{m.name},
                        {with_unit(fmt(m.value), m.unit), m.passed ? Style::plain : Style::fail},
                        {reference_text(m)},
                        {tolerance_text(m)},
                        judged(m) || !m.passed ? verdict(m.passed) : Cell{"info", Style::muted}});
  return t;
}

void agreement(Document& d, const ResultsSet& r, Plotter& plotter) {
  Section s{"agreement", "Agreement with references"};
  s.blocks.push_back(
      Paragraph{"Simulation against reference (analytic solution or experiment) as each case chose to plot "
                "it. A plot that names its metrics shows them below it; the other metrics of the case "
                "follow its last plot."});
  d.sections.push_back(s);
  bool any = false;
  for (const auto& c : r.cases) {
    if (c.plots.empty()) continue;
    any = true;
    Section sub{"agree-" + slug(c.name), c.name, 3};
    std::vector<std::string> shown;
    for (std::size_t k = 0; k < c.plots.size(); ++k) {
      const auto& p = c.plots[k];
      add_plot(sub,
               plotter.agreement("agree_" + slug(c.name) + "_" + std::to_string(k), p, r.dir / c.series.at(p.series)),
               c.name + ": " + p.title);
      if (!p.metrics.empty()) {
        sub.blocks.push_back(metric_table(c, p.metrics));
        shown.insert(shown.end(), p.metrics.begin(), p.metrics.end());
      }
    }
    std::vector<std::string> rest;
    for (const auto& m : c.metrics)
      if (std::find(shown.begin(), shown.end(), m.name) == shown.end()) rest.push_back(m.name);
    if (!rest.empty()) {
      Table t = metric_table(c, rest);
      if (!t.rows.empty() && !shown.empty()) sub.blocks.push_back(Paragraph{"The case's other metrics:"});
      if (!t.rows.empty()) sub.blocks.push_back(t);
    }
    d.sections.push_back(sub);
  }
  if (!any) d.sections.back().blocks.push_back(Paragraph{"No case wrote an agreement plot.", Style::muted});
}

void cost(Document& d, const ResultsSet& r, Plotter& plotter) {
  Section s{"cost", "What accuracy costs"};
  s.blocks.push_back(
      Paragraph{"Error against wall time per resolution study. The tables interpolate log(resolution) and "
                "log(wall time) linearly in log(error) between the two levels that bracket the target; "
                "below the finest level's error the resolution follows from the fitted order and the cost "
                "from the cost exponent of the two finest levels: such rows are marked extrapolated."});
  d.sections.push_back(s);
  bool any = false;
  for (const auto& c : r.cases)
    for (const auto& st : c.studies) {
      if (st.wall_time_s.empty()) continue;
      any = true;
      const OrderFit fit = fit_order(st);
      Section sub{"cost-" + slug(c.name + "-" + st.name), study_title(c, st), 3};
      add_plot(sub, plotter.work_precision("wp_" + slug(c.name) + "_" + slug(st.name), st, study_title(c, st)),
               "work-precision: " + study_title(c, st));
      const std::string xl = st.x_label.empty() ? "x" : st.x_label;
      Table t{{"To reach error", "you need " + xl, "costing", "how"}, {}};
      for (double e : default_targets(st)) {
        const CostToReach k = cost_to_reach(st, fit, e);
        if (k.how == CostToReach::How::unreachable)
          t.rows.push_back({{fmt(e)}, {"-"}, {"-"}, {k.note, Style::muted}});
        else
          t.rows.push_back({{fmt(e)},
                            {fmt(k.x, "%.4g")},
                            {seconds(k.wall_time_s)},
                            k.how == CostToReach::How::extrapolated
                                ? Cell{"extrapolated beyond the finest level", Style::muted}
                                : Cell{"interpolated between levels"}});
      }
      sub.blocks.push_back(t);
      d.sections.push_back(sub);
    }
  if (!any) d.sections.back().blocks.push_back(Paragraph{"No resolution study recorded wall times.", Style::muted});
}

void stability(Document& d, const ResultsSet& r) {
  Section s{"stability", "Stability"};
  Table t{{"Case", "Hazard", "Bound", "Observed", "Result"}, {}};
  for (const auto& c : r.cases) {
    if (c.kind != "stability") continue;
    std::string observed;
    for (const auto& m : c.metrics)
      if (!m.is_timing())
        observed += (observed.empty() ? "" : "\n") + m.name + " = " + with_unit(fmt(m.value), m.unit) +
                    (judged(m) ? " (" + tolerance_text(m) + ")" : "");
    t.rows.push_back(
        {{c.name}, {c.hazard.empty() ? c.requirement : c.hazard}, {c.bound}, {observed}, verdict(!case_failed(c))});
  }
  if (t.rows.empty())
    s.blocks.push_back(Paragraph{"No stability case ran.", Style::muted});
  else
    s.blocks.push_back(t);
  d.sections.push_back(s);
}

// The contact model review: every case that ran a contact case through both models writes its
// tables ("review"); one subsection per table, a row per model, the row red when it misses a
// requirement of the case.
void contact_review(Document& d, const ResultsSet& r) {
  Section s{"contact-review", "Contact model review"};
  s.blocks.push_back(Paragraph{
      "Each contact case through both contact models: `particles` (the paper's, boundary particle against "
      "boundary particle, eqs 19-27) and `surface` (each particle against the other body's outline, the same law). "
      "Requirements in the column headers; a row is red when its model misses one."});
  std::vector<Section> subs;
  for (const auto& c : r.cases)
    for (const auto& t : c.review) {
      if (!t.is_object() || !t.contains("rows")) continue;
      Section sub{"contact-review-" + slug(c.name) + "-" + std::to_string(subs.size()), t.value("title", c.name), 3};
      Table table{{}, {}};
      for (const auto& h : t.value("columns", nlohmann::json::array())) table.header.push_back(h.get<std::string>());
      for (const auto& row : t["rows"]) {
        std::vector<Cell> cells;
        for (const auto& x : row.value("cells", nlohmann::json::array())) cells.push_back({x.get<std::string>()});
        const auto p = row.find("passed");
        const bool judged = p != row.end() && p->is_boolean();
        if (!cells.empty() && judged) cells.front().style = p->get<bool>() ? Style::pass : Style::fail;
        table.rows.push_back(cells);
      }
      sub.blocks.push_back(Paragraph{"From case " + c.name + " (" + c.tier + " tier).", Style::muted});
      sub.blocks.push_back(table);
      subs.push_back(sub);
    }
  if (subs.empty()) s.blocks.push_back(Paragraph{"No case wrote a contact model review.", Style::muted});
  d.sections.push_back(s);
  d.sections.insert(d.sections.end(), subs.begin(), subs.end());
}

void effects(Document& d, const ResultsSet& r) {
  Section s{"effects", "Effects and cost"};
  s.blocks.push_back(
      Paragraph{"The physics each case switched on and the time each effect took (the rest of the wall time "
                "is set-up, integration and output)."});
  Table t{{"Case", "Wall time", "Effects (time, share of wall time)"}, {}};
  for (const auto& c : r.cases) {
    std::string e;
    for (const auto& name : c.effects) {
      e += (e.empty() ? "" : "\n") + name;
      if (const auto it = c.effect_seconds.find(name); it != c.effect_seconds.end())
        e += ": " + seconds(it->second) +
             (c.wall_time_s > 0 ? " (" + fmt(100 * it->second / c.wall_time_s, "%.0f") + " %)" : "");
    }
    t.rows.push_back({{c.name}, {seconds(c.wall_time_s)}, {e.empty() ? "(none recorded)" : e}});
  }
  s.blocks.push_back(t);
  d.sections.push_back(s);
}

// Per case: the info metrics (not judged, kept out of the summary), then parameters and notes.
void case_details(Document& d, const ResultsSet& r) {
  d.sections.push_back(Section{"details", "Case details"});
  d.sections.back().blocks.push_back(
      Paragraph{"Per case, the metrics it reports without judging them (per-level values, wall times), its "
                "parameters and its notes."});
  for (const auto& c : r.cases) {
    Section s{"details-" + slug(c.name), c.name + " (" + c.kind + ", " + c.tier + " tier)", 3};
    Table t{{"Info metric", "Value", "Source"}, {}};
    for (const auto& m : c.metrics)
      if (!in_summary(m)) t.rows.push_back({{m.name}, {with_unit(fmt(m.value), m.unit)}, {m.source}});
    if (!t.rows.empty()) s.blocks.push_back(t);
    if (!c.parameters.empty()) s.blocks.push_back(Paragraph{"Parameters: " + c.parameters.dump()});
    BulletList l;
    for (const auto& n : c.notes) l.items.push_back({n});
    if (!l.items.empty()) s.blocks.push_back(l);
    if (s.blocks.empty()) s.blocks.push_back(Paragraph{"No info metrics, parameters or notes.", Style::muted});
    d.sections.push_back(s);
  }
  if (r.cases.empty()) d.sections.back().blocks.push_back(Paragraph{"No case ran.", Style::muted});
}

void environment_section(Document& d) {
  Section s{"environment", "Environment"};
  Table t{{"Item", "Value"}, {}};
  for (const auto& [k, v] : environment()) t.rows.push_back({{k}, {v}});
  s.blocks.push_back(t);
  d.sections.push_back(s);
}

std::string join(const std::set<std::string>& v) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
  return out;
}

std::string num_or_null(const std::optional<double>& v) { return v ? fmt(*v, "%.10g") : "null"; }

void audit_section(Document& d, const BaselineState& b) {
  using K = MetricChange::Kind;
  Section s{"audit", "Audit against the accepted baseline"};
  switch (b.status) {
    case BaselineState::Status::not_given:
      s.blocks.push_back(Paragraph{"No baseline was given (--baseline).", Style::muted});
      break;
    case BaselineState::Status::missing:
      s.blocks.push_back(Paragraph{"No accepted baseline yet (" + b.file.string() +
                                   " does not exist; `vv_audit --accept` creates it)."});
      break;
    case BaselineState::Status::unreadable:
      s.blocks.push_back(Paragraph{"The baseline cannot be read: " + b.error, Style::fail});
      break;
    case BaselineState::Status::present: {
      const AuditResult& a = b.audit;
      s.blocks.push_back(Paragraph{
          "Baseline " + b.file.string() + ", accepted at commit " + a.accepted_commit + " on " + a.accepted_date +
          "; audited tiers: " + join(a.tiers) + ". Rule: a metric passes when |current - baseline| ≤ max(tolerance_abs, tolerance_rel "
          "|baseline|); metrics in seconds are reported, not judged (data/baseline/README.md)."});
      s.blocks.push_back(
          Paragraph{std::string("Audit: ") + (a.failed() ? "FAIL" : "PASS") + " - " +
                        std::to_string(a.count(K::unchanged)) + " unchanged, " + std::to_string(a.count(K::within)) +
                        " moved within tolerance, " + std::to_string(a.count(K::beyond)) + " beyond tolerance, " +
                        std::to_string(a.count(K::appeared)) + " appeared, " + std::to_string(a.count(K::vanished)) +
                        " vanished, " + std::to_string(a.count(K::timing)) + " timings.",
                    a.failed() ? Style::fail : Style::pass});
      BulletList cases;
      for (const auto& u : a.unreadable) cases.items.push_back({"unreadable results: " + u, Style::fail});
      for (const auto& c : a.vanished_cases) cases.items.push_back({"case vanished: " + c, Style::fail});
      for (const auto& c : a.appeared_cases) cases.items.push_back({"case appeared: " + c});
      for (const auto& c : a.other_tier_cases) cases.items.push_back({"not audited (other tier): " + c, Style::muted});
      if (!cases.items.empty()) s.blocks.push_back(cases);
      Table t{{"Case", "Metric", "Baseline", "Current", "|change|", "relative", "Tolerance", "Verdict"}, {}};
      for (K k : {K::beyond, K::vanished, K::within, K::appeared, K::timing})
        for (const auto& c : a.changes) {
          if (c.kind != k) continue;
          const Style st = k == K::beyond || k == K::vanished ? Style::fail
                           : k == K::timing                   ? Style::muted
                                                              : Style::plain;
          t.rows.push_back({{c.case_name},
                            {c.metric},
                            {with_unit(num_or_null(c.baseline), c.unit)},
                            {with_unit(num_or_null(c.current), c.unit)},
                            {fmt(c.abs_diff, "%.3g")},
                            {fmt(c.rel_diff, "%.3g")},
                            {"max(" + fmt(c.tolerance_abs, "%.3g") + ", " + fmt(c.tolerance_rel, "%.3g") + " |b|)"},
                            {to_string(k), st}});
        }
      if (t.rows.empty())
        s.blocks.push_back(Paragraph{"Every metric is bit-identical to the baseline."});
      else
        s.blocks.push_back(t);
    }
  }
  d.sections.push_back(s);
}

void write_file(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f.flush()) throw sph::InputError("cannot write " + tmp.string());
  }
  fs::rename(tmp, p);
}

// OUT/results holds the inputs the report was rendered from, so OUT is complete on its own.
void copy_results(const ResultsSet& r, const fs::path& dest) {
  if (fs::exists(dest) && fs::equivalent(r.dir, dest)) return;
  const fs::path in = fs::weakly_canonical(r.dir), to = fs::weakly_canonical(dest);
  if (std::mismatch(to.begin(), to.end(), in.begin(), in.end()).first == to.end())
    throw sph::InputError("--results " + r.dir.string() + " lies inside " + dest.string() +
                          ", which the report replaces with a copy of it: choose another --out");
  fs::remove_all(dest);  // a previous run's files must not mix with the results rendered now
  fs::create_directories(dest);
  const auto opts = fs::copy_options::overwrite_existing | fs::copy_options::recursive;
  for (const auto& c : r.cases) {
    fs::copy(c.file, dest / c.file.filename(), opts);
    if (fs::is_directory(r.dir / c.name)) fs::copy(r.dir / c.name, dest / c.name, opts);
    for (const auto& [name, rel] : c.series) {
      const fs::path src = r.dir / rel;
      if (!fs::exists(src)) continue;  // the agreement plot says the file is missing
      fs::create_directories((dest / rel).parent_path());
      fs::copy(src, dest / rel, opts);
    }
  }
  for (const auto& e : r.errors)
    if (fs::exists(e.file)) fs::copy(e.file, dest / e.file.filename(), opts);
  for (const auto& j : r.failed_jobs) {
    fs::create_directories(dest / "failed_jobs");
    fs::copy(j.file, dest / "failed_jobs" / j.file.filename(), opts);
  }
}

}  // namespace

bool case_failed(const CaseResult& c) {
  return !c.passed || c.metrics.empty() ||
         std::any_of(c.metrics.begin(), c.metrics.end(), [](auto& m) { return !m.passed; });
}

BaselineState compare_with_baseline(const ResultsSet& results, const std::optional<fs::path>& file) {
  BaselineState b;
  if (!file) return b;
  b.file = *file;
  if (!fs::exists(*file)) {
    b.status = BaselineState::Status::missing;
    return b;
  }
  try {
    b.audit = audit(results, load_baseline(*file));
    b.status = BaselineState::Status::present;
  } catch (const sph::InputError& e) {
    b.status = BaselineState::Status::unreadable;
    b.error = e.what();
  }
  return b;
}

Document build_report(const ResultsSet& r, const BaselineState& baseline, Plotter& plotter) {
  Document d;
  d.title = "V&V report: 2D SPH geomechanics solver";
  d.subtitle = "Rendered " + utc_now() + " from " + std::to_string(r.cases.size()) + " results files in " +
               r.dir.string() + " (commit " + git_commit() + ").";
  d.sections.push_back(summary(r));
  convergence(d, r, plotter);
  gci_section(d, r, plotter);
  agreement(d, r, plotter);
  validation_uncertainty(d, r);
  cost(d, r, plotter);
  contact_review(d, r);
  stability(d, r);
  suite_sensitivity(d, r);
  effects(d, r);
  case_details(d, r);
  environment_section(d);
  audit_section(d, baseline);
  return d;
}

ReportSummary write_report(const ReportOptions& o) {
  const ResultsSet r = load_results(o.results);
  fs::create_directories(o.out);
  fs::remove_all(o.out / "plots");  // plots of cases that no longer ran must not linger
  Plotter plotter(o.out);
  const Document d = build_report(r, compare_with_baseline(r, o.baseline), plotter);
  write_file(o.out / "report.md", to_markdown(d));
  write_file(o.out / "index.html", to_html(d));
  copy_results(r, o.out / "results");
  ReportSummary s;
  s.cases = r.cases.size();
  s.unreadable = r.errors.size();
  s.failed_jobs = r.failed_jobs.size();
  for (const auto& c : r.cases) s.failed += case_failed(c);
  return s;
}

}  // namespace vv
