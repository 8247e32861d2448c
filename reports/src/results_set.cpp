#include "results_set.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

#include "core/error.hpp"

namespace vv {
namespace {

using nlohmann::json;

// Field access that names the file and the key when the document does not follow the schema.
class Reader {
 public:
  Reader(const json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) fail("", "is not a JSON object");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw sph::InputError(where_ + (key.empty() ? "" : ": key \"" + key + "\"") + " " + what);
  }
  const json* get(const std::string& key) const {
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  std::string str(const std::string& key, bool required = false) const {
    const json* v = get(key);
    if (!v || v->is_null()) {
      if (required) fail(key, "is missing (a string is required)");
      return {};
    }
    if (!v->is_string()) fail(key, "is " + std::string(v->type_name()) + ", a string is allowed");
    return v->get<std::string>();
  }
  bool boolean(const std::string& key, bool fallback) const {
    const json* v = get(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(key, "is " + std::string(v->type_name()) + ", true or false is allowed");
    return v->get<bool>();
  }
  std::optional<double> number(const std::string& key) const {
    const json* v = get(key);
    if (!v || v->is_null()) return std::nullopt;
    if (!v->is_number()) fail(key, "is " + std::string(v->type_name()) + ", a number or null is allowed");
    return v->get<double>();
  }
  // An array of numbers; null entries (a level that produced no value) become NaN.
  std::vector<double> numbers(const std::string& key) const {
    std::vector<double> out;
    const json* v = get(key);
    if (!v) return out;
    if (!v->is_array()) fail(key, "is " + std::string(v->type_name()) + ", an array of numbers is allowed");
    for (const auto& e : *v) {
      if (e.is_null())
        out.push_back(std::numeric_limits<double>::quiet_NaN());
      else if (e.is_number())
        out.push_back(e.get<double>());
      else
        fail(key, "holds " + std::string(e.type_name()) + ", only numbers or null are allowed");
    }
    return out;
  }
  std::vector<std::string> strings(const std::string& key) const {
    std::vector<std::string> out;
    const json* v = get(key);
    if (!v) return out;
    if (!v->is_array()) fail(key, "is " + std::string(v->type_name()) + ", an array of strings is allowed");
    for (const auto& e : *v) {
      if (!e.is_string()) fail(key, "holds " + std::string(e.type_name()) + ", only strings are allowed");
      out.push_back(e.get<std::string>());
    }
    return out;
  }
  // The elements of an array of objects, each with its own Reader context.
  std::vector<Reader> objects(const std::string& key) const {
    std::vector<Reader> out;
    const json* v = get(key);
    if (!v) return out;
    if (!v->is_array()) fail(key, "is " + std::string(v->type_name()) + ", an array of objects is allowed");
    for (std::size_t i = 0; i < v->size(); ++i)
      out.emplace_back((*v)[i], where_ + ": " + key + "[" + std::to_string(i) + "]");
    return out;
  }
  const json& raw() const { return j_; }

 private:
  const json& j_;
  std::string where_;
};

MetricResult parse_metric(const Reader& r) {
  static const std::vector<std::string> checks{"absolute", "relative", "at_most", "at_least", "info"};
  MetricResult m;
  m.name = r.str("name", true);
  m.value = r.number("value");
  m.reference = r.number("reference");
  m.tolerance = r.number("tolerance").value_or(0.0);
  m.unit = r.str("unit");
  m.source = r.str("source");
  m.check = r.str("check", true);
  if (std::find(checks.begin(), checks.end(), m.check) == checks.end())
    r.fail("check", "is \"" + m.check + "\", allowed: absolute, relative, at_most, at_least, info");
  m.passed = r.boolean("passed", false);
  return m;
}

Study parse_study(const Reader& r) {
  Study s;
  s.name = r.str("name", true);
  s.x_label = r.str("x_label");
  s.error_label = r.str("error_label");
  s.x = r.numbers("x");
  s.error = r.numbers("error");
  s.wall_time_s = r.numbers("wall_time_s");
  s.expected_order = r.number("expected_order");
  s.fitted_order = r.number("fitted_order");
  s.order_stderr = r.number("order_stderr");
  s.value = r.numbers("value");
  s.value_label = r.str("value_label");
  s.reference_value = r.number("reference_value");
  if (s.x.size() < 2) r.fail("x", "has " + std::to_string(s.x.size()) + " levels, at least 2 are needed");
  if (s.error.size() != s.x.size())
    r.fail("error", "has " + std::to_string(s.error.size()) + " entries, x has " + std::to_string(s.x.size()));
  if (s.reference_value && s.value.empty())
    r.fail("reference_value", "is given without \"value\" (the reference of the quantity per level)");
  if (!s.value.empty() && s.value.size() != s.x.size())
    r.fail("value", "has " + std::to_string(s.value.size()) + " entries, x has " + std::to_string(s.x.size()));
  if (!s.wall_time_s.empty() && s.wall_time_s.size() != s.x.size())
    r.fail("wall_time_s",
           "has " + std::to_string(s.wall_time_s.size()) + " entries, x has " + std::to_string(s.x.size()));
  for (double x : s.x)
    if (!(x > 0)) r.fail("x", "holds " + std::to_string(x) + ", resolutions must be positive (log-log plot)");
  const auto levels = r.number("fit_levels");
  s.fit_levels = levels ? static_cast<int>(*levels) : static_cast<int>(s.x.size());
  if (s.fit_levels < 2 || s.fit_levels > static_cast<int>(s.x.size()))
    r.fail("fit_levels", "is " + std::to_string(s.fit_levels) + ", allowed: 2 to the number of levels (" +
                             std::to_string(s.x.size()) + ")");
  const std::string finer = r.str("finer");
  if (finer == "larger")
    s.finer_is_larger = true;
  else if (!finer.empty() && finer != "smaller")
    r.fail("finer", "is \"" + finer + "\", allowed: smaller (x is dx, h, dt) or larger (x counts particles)");
  return s;
}

PlotSpec parse_plot(const Reader& r) {
  PlotSpec p;
  p.title = r.str("title", true);
  p.series = r.str("series", true);
  p.x = r.str("x", true);
  p.y = r.strings("y");
  if (p.y.empty()) r.fail("y", "is missing or empty (a list of CSV column names is required)");
  p.metrics = r.strings("metrics");
  p.xlabel = r.str("xlabel");
  p.ylabel = r.str("ylabel");
  p.logx = r.boolean("logx", false);
  p.logy = r.boolean("logy", false);
  return p;
}

}  // namespace

std::string tier_from_name(const std::string& case_name) {
  const std::string suffix = "_full";
  return case_name.size() > suffix.size() && case_name.compare(case_name.size() - suffix.size(), suffix.size(), suffix) == 0
             ? "full"
             : "quick";
}

const CaseResult* ResultsSet::find(const std::string& name) const {
  for (const auto& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

CaseResult parse_case(const json& j, const std::filesystem::path& file) {
  const Reader r(j, file.string());
  CaseResult c;
  c.file = file;
  c.name = r.str("case", true);
  c.kind = r.str("kind", true);
  if (c.kind != "verification" && c.kind != "validation" && c.kind != "stability")
    r.fail("kind", "is \"" + c.kind + "\", allowed: verification, validation, stability");
  c.requirement = r.str("requirement");
  c.tier = r.str("tier");
  if (c.tier.empty())
    c.tier = tier_from_name(c.name);
  else if (std::find(known_tiers.begin(), known_tiers.end(), c.tier) == known_tiers.end())
    r.fail("tier", "is \"" + c.tier + "\", allowed: quick, full, mutation");
  c.passed = r.boolean("passed", false);
  c.wall_time_s = r.number("wall_time_s").value_or(0.0);
  c.effects = r.strings("effects");
  if (const json* es = r.get("effect_seconds"); es && !es->is_null()) {
    if (!es->is_object()) r.fail("effect_seconds", "is not an object {effect: seconds}");
    for (const auto& [k, v] : es->items()) {
      if (!v.is_number()) r.fail("effect_seconds", "entry \"" + k + "\" is not a number of seconds");
      c.effect_seconds[k] = v.get<double>();
    }
  }
  if (const json* s = r.get("series"); s && !s->is_null()) {
    if (!s->is_object()) r.fail("series", "is not an object {name: csv path}");
    for (const auto& [k, v] : s->items()) {
      if (!v.is_string()) r.fail("series", "entry \"" + k + "\" is not a path string");
      c.series[k] = v.get<std::string>();
    }
  }
  c.notes = r.strings("notes");
  for (const auto& m : r.objects("metrics")) c.metrics.push_back(parse_metric(m));
  for (const auto& s : r.objects("studies")) c.studies.push_back(parse_study(s));
  for (const auto& p : r.objects("plots")) {
    c.plots.push_back(parse_plot(p));
    if (!c.series.count(c.plots.back().series))
      p.fail("series", "names \"" + c.plots.back().series + "\", which is not in the case's \"series\"");
    for (const auto& m : c.plots.back().metrics)
      if (std::none_of(c.metrics.begin(), c.metrics.end(), [&](const MetricResult& x) { return x.name == m; }))
        p.fail("metrics", "names \"" + m + "\", which is not one of the case's metrics");
  }
  c.hazard = r.str("hazard");
  c.bound = r.str("bound");
  if (const json* p = r.get("parameters"); p && p->is_object()) c.parameters = *p;
  if (const json* v = r.get("vv20"); v && v->is_object()) c.vv20 = *v;
  if (const json* v = r.get("sensitivity"); v && v->is_array()) c.sensitivity = *v;
  if (const json* v = r.get("review"); v && v->is_array()) c.review = *v;
  if (const json* v = r.get("mutation"); v && v->is_object()) c.mutation = *v;
  return c;
}

ResultsSet load_results(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir))
    throw sph::InputError("results directory " + dir.string() + " does not exist or is not a directory");
  ResultsSet set;
  set.dir = dir;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      std::ifstream in(f);
      set.cases.push_back(parse_case(json::parse(in), f));
    } catch (const sph::InputError& e) {  // already names the file
      set.errors.push_back({f, e.what()});
    } catch (const nlohmann::json::exception& e) {
      set.errors.push_back({f, f.string() + ": not valid JSON: " + e.what()});
    }
  }
  if (fs::is_directory(dir / "failed_jobs")) {
    std::vector<fs::path> markers;
    for (const auto& e : fs::directory_iterator(dir / "failed_jobs"))
      if (e.is_regular_file() && e.path().extension() == ".json") markers.push_back(e.path());
    std::sort(markers.begin(), markers.end());
    for (const auto& f : markers) {
      try {
        std::ifstream in(f);
        const json j = json::parse(in);
        FailedJob b;
        b.file = f;
        b.job = j.at("job").get<std::string>();
        b.case_name = j.value("case", "");
        b.scheduler = j.value("scheduler", "");
        b.job_id = j.value("job_id", "");
        b.state = j.value("state", "FAILED");
        b.detail = j.value("detail", "");
        b.log = j.value("log", "");
        if (j.contains("exit_code") && j["exit_code"].is_number_integer()) b.exit_code = j["exit_code"].get<int>();
        if (j.contains("elapsed_s") && j["elapsed_s"].is_number()) b.elapsed_s = j["elapsed_s"].get<double>();
        if (j.contains("time_limit_s") && j["time_limit_s"].is_number()) b.time_limit_s = j["time_limit_s"].get<double>();
        set.failed_jobs.push_back(std::move(b));
      } catch (const nlohmann::json::exception& e) {
        set.errors.push_back({f, f.string() + ": not a failed-job marker (needs \"job\"): " + e.what()});
      }
    }
  }
  std::sort(set.cases.begin(), set.cases.end(),
            [](const CaseResult& a, const CaseResult& b) { return a.name < b.name; });
  // Two files claiming one case: keep the first, report the second as unreadable.
  for (std::size_t i = 1; i < set.cases.size();) {
    if (set.cases[i].name == set.cases[i - 1].name) {
      set.errors.push_back({set.cases[i].file, set.cases[i].file.string() + ": case \"" + set.cases[i].name +
                                                   "\" is also written by " + set.cases[i - 1].file.string()});
      set.cases.erase(set.cases.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  return set;
}

}  // namespace vv
