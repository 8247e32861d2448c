// vv_slurm: runs a CTest selection of the suite as Slurm jobs (./vv report --slurm; cluster/README.md).
//
//   vv_slurm submit --ctest-json FILE [options]   plan the jobs from CTest's own test list and sbatch them
//   vv_slurm collect --plan FILE [--for TEST]      write a marker per failed job into RESULTS/failed_jobs/
//   vv_slurm wait --plan FILE                      wait for the plan's jobs, collect, print the failures
//
// The job list is CTest's (ctest --show-only=json-v1): command, working directory, labels, PROCESSORS,
// ENVIRONMENT, TIMEOUT, fixtures and DEPENDS, so a case added with vv_add_case needs no edit here.
// Every dependency is afterany (an afterok whose job failed would leave its dependents pending for
// ever on a cluster without kill_invalid_depend); each job checks itself, as CTest does, that the
// setup tests of its required fixtures passed, from the state files the jobs write.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kUsage =
    "usage: vv_slurm submit --ctest-json FILE [--label REGEX] [--exclude-label REGEX] [-R REGEX]\n"
    "                       [--results DIR] [--report-dir DIR] [--partition P] [--account A]\n"
    "                       [--time MINUTES] [--threads N] [--points N] [--case-args REGEX ARGS]\n"
    "                       [--sbatch-arg ARG]... [--rerun] [--dry-run] [--wait]\n"
    "       vv_slurm collect --plan FILE [--for TEST]\n"
    "       vv_slurm wait --plan FILE\n"
    "  submit: the tests of the CTest list whose labels match --label (default full) and none matches\n"
    "  --exclude-label (default ^unit$), with the setup tests of their fixtures and the fixtures'\n"
    "  cleanups, become Slurm jobs; families NAME_NN of a case become job arrays. See cluster/README.md.\n";

struct Test {
  std::string name, workdir;
  std::vector<std::string> command, labels, env, setup, required, cleanup, depends, pass_regex, fail_regex;
  int processors = 1;
  double timeout = 0;  // s; 0: none set (CTest's default 1500 s)
  std::optional<int> skip_code;
  bool will_fail = false;
};

std::vector<std::string> strings(const json& v) {
  std::vector<std::string> out;
  if (v.is_array())
    for (const auto& x : v) out.push_back(x.get<std::string>());
  else if (v.is_string())
    out.push_back(v.get<std::string>());
  return out;
}

std::vector<Test> parse_ctest(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw UsageError("--ctest-json " + file.string() + ": cannot be read");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw UsageError("--ctest-json " + file.string() + ": not CTest's json-v1 (" + e.what() + ")");
  }
  std::vector<Test> tests;
  for (const auto& t : j.at("tests")) {
    Test x;
    x.name = t.at("name").get<std::string>();
    if (t.contains("command")) x.command = strings(t.at("command"));
    for (const auto& p : t.value("properties", json::array())) {
      const std::string n = p.at("name").get<std::string>();
      const json& v = p.at("value");
      if (n == "WORKING_DIRECTORY") x.workdir = v.get<std::string>();
      else if (n == "LABELS") x.labels = strings(v);
      else if (n == "ENVIRONMENT") x.env = strings(v);
      else if (n == "FIXTURES_SETUP") x.setup = strings(v);
      else if (n == "FIXTURES_REQUIRED") x.required = strings(v);
      else if (n == "FIXTURES_CLEANUP") x.cleanup = strings(v);
      else if (n == "DEPENDS") x.depends = strings(v);
      else if (n == "PASS_REGULAR_EXPRESSION") x.pass_regex = strings(v);
      else if (n == "FAIL_REGULAR_EXPRESSION") x.fail_regex = strings(v);
      else if (n == "PROCESSORS") x.processors = v.get<int>();
      else if (n == "TIMEOUT") x.timeout = v.get<double>();
      else if (n == "SKIP_RETURN_CODE") x.skip_code = v.get<int>();
      else if (n == "WILL_FAIL") x.will_fail = v.get<bool>();
    }
    tests.push_back(std::move(x));
  }
  return tests;
}

std::string quote(const std::string& s) {  // one bash word
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string words(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& w : v) {
    if (!s.empty()) s += ' ';
    s += quote(w);
  }
  return s;
}

// The value after `flag` in a command, or "".
std::string arg_after(const std::vector<std::string>& cmd, const std::string& flag) {
  for (std::size_t i = 0; i + 1 < cmd.size(); ++i)
    if (cmd[i] == flag) return cmd[i + 1];
  return "";
}

int positive_int(const std::string& option, const std::string& v, int max) {
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno || x < 1 || x > max)
    throw UsageError(option + " '" + v + "': an integer in [1, " + std::to_string(max) + "]");
  return static_cast<int>(x);
}

std::regex make_regex(const std::string& option, const std::string& re) {
  try {
    return std::regex(re, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw UsageError(option + " '" + re + "': not a regular expression (" + e.what() + ")");
  }
}

struct Options {
  fs::path ctest_json, results, report_dir;
  std::string label = "full", exclude_label = "^unit$", name_regex, partition, account;
  std::optional<int> time_min, threads, points;
  std::vector<std::pair<std::string, std::vector<std::string>>> case_args;
  std::vector<std::string> sbatch_args;
  bool rerun = false, dry_run = false, wait = false;
};

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

Options parse_submit(int argc, char** argv) {
  Options o;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw UsageError(std::string(argv[i]) + ": needs a value");
    return argv[++i];
  };
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--ctest-json") o.ctest_json = value(i);
    else if (a == "--label") o.label = value(i);
    else if (a == "--exclude-label") o.exclude_label = value(i);
    else if (a == "-R") o.name_regex = value(i);
    else if (a == "--results") o.results = value(i);
    else if (a == "--report-dir") o.report_dir = value(i);
    else if (a == "--partition") o.partition = value(i);
    else if (a == "--account") o.account = value(i);
    else if (a == "--time") o.time_min = positive_int(a, value(i), 525600);
    else if (a == "--threads") o.threads = positive_int(a, value(i), 4096);
    else if (a == "--points") o.points = positive_int(a, value(i), 10000);
    else if (a == "--case-args") {
      const std::string re = value(i);
      o.case_args.push_back({re, split_words(value(i))});
    } else if (a == "--sbatch-arg") o.sbatch_args.push_back(value(i));
    else if (a == "--rerun") o.rerun = true;
    else if (a == "--dry-run") o.dry_run = true;
    else if (a == "--wait") o.wait = true;
    else throw UsageError("submit: unknown option '" + a + "'");
  }
  if (o.ctest_json.empty()) throw UsageError("submit: --ctest-json FILE is required");
  for (const auto& [re, args] : o.case_args) make_regex("--case-args", re);
  return o;
}

bool any_label(const Test& t, const std::regex& re) {
  return std::any_of(t.labels.begin(), t.labels.end(), [&](const std::string& l) { return std::regex_search(l, re); });
}

// The CTest selection: the labelled tests, then (as CTest does) the setup tests of every fixture
// they require, transitively, and the cleanup tests of every fixture in the selection.
std::vector<Test> select(const std::vector<Test>& all, const Options& o) {
  const std::regex lab = make_regex("--label", o.label), ex = make_regex("--exclude-label", o.exclude_label);
  const std::regex name = make_regex("-R", o.name_regex.empty() ? "." : o.name_regex);
  std::set<std::string> chosen;
  for (const auto& t : all)
    if (any_label(t, lab) && (o.exclude_label.empty() || !any_label(t, ex)) && std::regex_search(t.name, name))
      chosen.insert(t.name);
  for (bool grew = true; grew;) {
    grew = false;
    std::set<std::string> required, used;
    for (const auto& t : all)
      if (chosen.count(t.name)) {
        required.insert(t.required.begin(), t.required.end());
        used.insert(t.required.begin(), t.required.end());
        used.insert(t.setup.begin(), t.setup.end());
      }
    for (const auto& t : all) {
      if (chosen.count(t.name)) continue;
      const bool sets = std::any_of(t.setup.begin(), t.setup.end(), [&](auto& f) { return required.count(f) > 0; });
      const bool cleans = std::any_of(t.cleanup.begin(), t.cleanup.end(), [&](auto& f) { return used.count(f) > 0; });
      if (sets || cleans) grew = chosen.insert(t.name).second || grew;
    }
  }
  std::vector<Test> out;
  for (const auto& t : all)
    if (chosen.count(t.name)) out.push_back(t);
  return out;
}

const std::regex kElement(R"(^(.+)_([0-9]+)\.(run|check)$)");

// --points N: a family NAME_NN.run whose command holds --sample i is rebuilt with N elements from its
// first one (--sample i, --case NAME_ii, --points N), its checks likewise, and every test requiring the
// family's fixtures is given --points N and requires all N elements.
void expand_points(std::vector<Test>& tests, int n, const fs::path& results) {
  std::map<std::string, std::string> families;  // prefix -> its first run element
  for (const auto& t : tests) {
    std::smatch m;
    if (std::regex_match(t.name, m, kElement) && m[3] == "run" && !arg_after(t.command, "--sample").empty() &&
        !families.count(m[1]))
      families[m[1]] = t.name;
  }
  if (families.empty()) throw UsageError("--points: no selected case is a sample family (NAME_NN.run with --sample)");
  for (const auto& [prefix, first] : families) {
    const Test run0 = *std::find_if(tests.begin(), tests.end(), [&](const Test& t) { return t.name == first; });
    const std::string check0_name = run0.name.substr(0, run0.name.size() - 4) + ".check";
    std::optional<Test> check0;
    std::set<std::string> old_names, old_fixtures;
    for (const auto& t : tests) {
      std::smatch m;
      if (std::regex_match(t.name, m, kElement) && m[1] == prefix) {
        old_names.insert(t.name);
        if (m[3] == "run") old_fixtures.insert(t.setup.begin(), t.setup.end());
        if (t.name == check0_name) check0 = t;
      }
    }
    old_fixtures.erase("vv_results");
    std::vector<Test> kept;
    for (auto& t : tests)
      if (!old_names.count(t.name)) kept.push_back(t);
    const std::string old_case = arg_after(run0.command, "--case");
    std::vector<std::string> new_fixtures;
    for (int i = 0; i < n; ++i) {
      char id[16];
      std::snprintf(id, sizeof id, "%02d", i);
      const std::string case_name = prefix + "_" + id;
      Test r = run0;
      r.name = case_name + ".run";
      for (std::size_t k = 0; k + 1 < r.command.size(); ++k) {
        if (r.command[k] == "--sample") r.command[k + 1] = std::to_string(i);
        if (r.command[k] == "--case") r.command[k + 1] = case_name;
      }
      r.command.push_back("--points");
      r.command.push_back(std::to_string(n));
      r.setup = {"vv_results", case_name + "_results"};
      new_fixtures.push_back(case_name + "_results");
      kept.push_back(r);
      if (check0) {
        Test c = *check0;
        c.name = case_name + ".check";
        for (auto& w : c.command)
          if (w == (results / (old_case + ".json")).string()) w = (results / (case_name + ".json")).string();
        c.required = {case_name + "_results"};
        kept.push_back(c);
      }
    }
    for (auto& t : kept) {
      std::smatch m;
      if (std::regex_match(t.name, m, kElement) && m[1] == prefix) continue;  // the new elements themselves
      const auto before = t.required.size();
      std::erase_if(t.required, [&](const std::string& f) { return old_fixtures.count(f) > 0; });
      if (t.required.size() != before) {
        t.required.insert(t.required.end(), new_fixtures.begin(), new_fixtures.end());
        t.command.push_back("--points");
        t.command.push_back(std::to_string(n));
      }
      std::erase_if(t.depends, [&](const std::string& d) { return old_names.count(d) > 0; });
    }
    tests = std::move(kept);
  }
}

struct Job {
  std::string name;                  // the job name: the test's, or PREFIX_[NN-MM].kind for an array
  std::vector<std::size_t> tests;    // indices into the plan's tests
  std::vector<int> array_index;      // element index per test (arrays only)
  std::set<std::size_t> deps;        // jobs this one waits for (afterany)
  int cpus = 1, minutes = 0;
  std::string id;                    // Slurm job id once submitted
};

std::string make_results_dir_rewrite(const std::string& arg, const std::string& from, const std::string& to) {
  if (from == to || from.empty()) return arg;
  if (arg == from) return to;
  if (arg.rfind(from + "/", 0) == 0) return to + arg.substr(from.size());
  return arg;
}

std::string now_text() {
  const auto t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

std::string run_capture(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  status = pclose(p);
  return out;
}

fs::path self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("vv_slurm") : p;
}

// The bash run by one job: picks its element (arrays), skips the test when a required fixture's
// setup did not pass (CTest's "Not Run"), runs the test's command in its directory with its
// environment and the job's thread count, and writes the test's state file when it starts, ends,
// or is sent SIGTERM (the time limit, scancel); the collect step turns these into failure markers.
std::string job_script(const Job& job, const std::vector<Test>& tests, const std::map<std::string, std::vector<std::string>>& setup_of,
                       const fs::path& state, const fs::path& logs, const fs::path& plan, bool is_cleanup) {
  std::ostringstream s;
  s << "#!/bin/bash\n# Written by vv_slurm submit (cluster/README.md): job " << job.name << "\n"
    << "set -uo pipefail  # no -e: the test's failure is recorded, not fatal to the bookkeeping\n"
    << "STATE=" << quote(state.string()) << "\nLOGS=" << quote(logs.string()) << "\nCPUS=" << job.cpus
    << "\nLIMIT_S=" << job.minutes * 60 << "\n";
  s << "case \"${SLURM_ARRAY_TASK_ID:-none}\" in\n";
  for (std::size_t k = 0; k < job.tests.size(); ++k) {
    const Test& t = tests[job.tests[k]];
    std::vector<std::string> req;
    for (const auto& f : t.required)
      if (auto it = setup_of.find(f); it != setup_of.end())
        for (const auto& r : it->second)
          if (r != t.name) req.push_back(r);
    s << "  " << (job.array_index.empty() ? std::string("*") : std::to_string(job.array_index[k])) << ")\n"
      << "    TEST=" << quote(t.name) << "; WORKDIR=" << quote(t.workdir) << "\n"
      << "    CMD=(" << words(t.command) << ")\n    REQUIRES=(" << words(req) << ")\n    ENVS=(" << words(t.env) << ")\n"
      << "    PASS_RE=(" << words(t.pass_regex) << ")\n    FAIL_RE=(" << words(t.fail_regex) << ")\n"
      << "    SKIP_CODE=" << (t.skip_code ? std::to_string(*t.skip_code) : "''") << "; WILL_FAIL=" << (t.will_fail ? 1 : 0)
      << " ;;\n";
  }
  if (!job.array_index.empty()) s << "  *) echo \"vv_slurm: no element ${SLURM_ARRAY_TASK_ID} in this array\" >&2; exit 2 ;;\n";
  s << "esac\n";
  s << R"SH(JOBID="${SLURM_ARRAY_JOB_ID:+${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}}"; JOBID="${JOBID:-${SLURM_JOB_ID:-none}}"
LOG="$LOGS/$TEST.log"
START=$(date +%s)
mark() {  # STATE EXIT_CODE DETAIL: the test's state file, replaced atomically
  local el=$(( $(date +%s) - START ))
  printf '{"test": "%s", "job_id": "%s", "node": "%s", "state": "%s", "exit_code": %s, "elapsed_s": %s, "time_limit_s": %s, "log": "%s", "detail": "%s"}\n' \
    "$TEST" "$JOBID" "$(hostname)" "$1" "$2" "$el" "$LIMIT_S" "$LOG" "$3" > "$STATE/$TEST.json.tmp" && mv -f "$STATE/$TEST.json.tmp" "$STATE/$TEST.json"
}
exec >"$LOG" 2>&1
echo "vv_slurm: $TEST, Slurm job $JOBID on $(hostname), $CPUS thread(s), limit ${LIMIT_S} s"
for r in "${REQUIRES[@]}"; do
  if ! grep -q '"state": "PASSED"' "$STATE/$r.json" 2>/dev/null; then
    echo "vv_slurm: not run: the fixture setup $r did not pass"
    mark NOT_RUN null "not run: required $r did not pass"
    exit 1
  fi
done
)SH";
  if (is_cleanup)  // the failure markers the report reads are written before it renders
    s << quote(self_exe().string()) << " collect --plan " << quote(plan.string()) << " --for \"$TEST\" || true\n";
  s << R"SH(mark RUNNING null ""
for e in "${ENVS[@]}"; do export "$e"; done
export OMP_NUM_THREADS="$CPUS"
cd "$WORKDIR" || { mark FAILED null "working directory $WORKDIR missing on $(hostname)"; exit 1; }
"${CMD[@]}" &
child=$!
on_term() {
  kill -TERM "$child" 2>/dev/null
  local el=$(( $(date +%s) - START ))
  if (( el >= LIMIT_S - 10 )); then mark TIMEOUT null "killed at the job's time limit of $LIMIT_S s"
  else mark KILLED null "SIGTERM after $el s (scancel, preemption or the time limit)"; fi
  exit 143
}
trap on_term TERM
wait "$child"; rc=$?
ok=$(( rc == 0 ))
if [[ -n "$SKIP_CODE" && "$rc" == "$SKIP_CODE" ]]; then mark SKIPPED "$rc" "skipped by the test (exit $rc)"; exit 0; fi
if (( ${#PASS_RE[@]} )); then ok=0; for re in "${PASS_RE[@]}"; do grep -Eq -- "$re" "$LOG" && ok=1; done; fi
for re in "${FAIL_RE[@]}"; do grep -Eq -- "$re" "$LOG" && ok=0; done
(( WILL_FAIL )) && ok=$(( !ok ))
if (( ok )); then mark PASSED "$rc" ""; exit 0; fi
mark FAILED "$rc" "exit status $rc"
exit 1
)SH";
  return s.str();
}

struct Plan {
  std::vector<Test> tests;
  std::vector<Job> jobs;
  std::map<std::string, std::size_t> job_of;  // test -> job
};

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

void write_json(const fs::path& p, const json& j) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(1) << '\n';
  }
  fs::rename(tmp, p);
}

int submit(const Options& o, fs::path& plan_out) {
  std::vector<Test> all = parse_ctest(o.ctest_json);
  // The results directory the tests were configured with: the report's --results.
  std::string configured;
  for (const auto& t : all)
    if (!t.cleanup.empty() && !arg_after(t.command, "--results").empty()) configured = arg_after(t.command, "--results");
  if (configured.empty()) throw UsageError("--ctest-json: no fixture cleanup with --results DIR (the report test) in the list");
  const fs::path results = o.results.empty() ? fs::path(configured) : fs::absolute(o.results);
  fs::path report_dir = o.report_dir;
  std::vector<Test> tests = select(all, o);
  if (tests.empty()) throw UsageError("--label '" + o.label + "': no test selected");
  for (auto& t : tests) {
    if (t.command.empty()) throw UsageError("test " + t.name + " has no command in the CTest list (is the tree built?)");
    for (auto& w : t.command) w = make_results_dir_rewrite(w, configured, results.string());
    if (!o.results.empty() && !t.cleanup.empty())  // the report of another results folder goes beside it
      for (std::size_t k = 0; k + 1 < t.command.size(); ++k)
        if (t.command[k] == "--out") t.command[k + 1] = (report_dir.empty() ? results / "report" : fs::absolute(report_dir)).string();
  }
  if (o.points) expand_points(tests, *o.points, results);
  for (auto& t : tests)
    for (const auto& [re, args] : o.case_args)
      if (std::smatch m; std::regex_search(t.name, m, std::regex(re)) && t.name.ends_with(".run"))
        t.command.insert(t.command.end(), args.begin(), args.end());

  const fs::path slurm = results / "slurm", state = slurm / "state", logs = slurm / "logs", scripts = slurm / "jobs";
  const fs::path plan_file = slurm / "plan.json";
  plan_out = plan_file;
  // Runs whose results are present (and were made by the same command, when vv_slurm made them) are
  // not rerun; their state is PASSED so their dependents run.
  std::set<std::string> skipped;
  if (!o.rerun)
    for (const auto& t : tests) {
      const std::string c = arg_after(t.command, "--case");
      if (!t.name.ends_with(".run") || c.empty() || !fs::exists(results / (c + ".json"))) continue;
      const fs::path cmd_file = state / (t.name + ".cmd");
      if (fs::exists(cmd_file)) {
        std::ifstream in(cmd_file);
        std::stringstream b;
        b << in.rdbuf();
        if (b.str() != words(t.command) + "\n") continue;  // made by another command: rerun
      }
      skipped.insert(t.name);
    }

  Plan plan;
  for (const auto& t : tests)
    if (!skipped.count(t.name)) plan.tests.push_back(t);
  if (plan.tests.empty()) {
    std::printf("vv_slurm: every selected run has results in %s already (--rerun to run them again)\n", results.c_str());
    return 0;
  }
  // Jobs: a family NAME_NN.kind (two or more, same directory, threads, timeout and environment) is one
  // array; any other test one job.
  std::map<std::string, std::vector<std::size_t>> groups;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < plan.tests.size(); ++i) {
    const Test& t = plan.tests[i];
    std::smatch m;
    std::string key = "test:" + t.name;
    if (std::regex_match(t.name, m, kElement))
      key = "array:" + std::string(m[1]) + "." + std::string(m[3]) + "|" + t.workdir + "|" + std::to_string(t.processors) +
            "|" + std::to_string(t.timeout) + "|" + words(t.env);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(i);
  }
  for (const auto& key : order) {
    auto members = groups[key];
    if (key.rfind("array:", 0) == 0 && members.size() < 2) {
      Job j;
      j.tests = members;
      plan.jobs.push_back(j);
      continue;
    }
    Job j;
    j.tests = members;
    if (key.rfind("array:", 0) == 0) {
      int lo = 1 << 30, hi = -1;
      for (auto i : members) {
        std::smatch m;
        std::regex_match(plan.tests[i].name, m, kElement);
        const int idx = std::stoi(m[2]);
        j.array_index.push_back(idx);
        lo = std::min(lo, idx), hi = std::max(hi, idx);
      }
      std::smatch m;
      std::regex_match(plan.tests[members.front()].name, m, kElement);
      char b[64];
      std::snprintf(b, sizeof b, "_[%02d-%02d].", lo, hi);
      j.name = std::string(m[1]) + b + std::string(m[3]);
    }
    plan.jobs.push_back(j);
  }
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
    Job& j = plan.jobs[k];
    const Test& t0 = plan.tests[j.tests.front()];
    if (j.name.empty()) j.name = t0.name;
    j.cpus = o.threads ? *o.threads : std::max(1, t0.processors);
    // CTest's limit, one minute more for the job's start and bookkeeping; CTest's default 1500 s.
    j.minutes = o.time_min ? *o.time_min : static_cast<int>(std::ceil((t0.timeout > 0 ? t0.timeout : 1500.0) / 60.0)) + 1;
    for (auto i : j.tests) plan.job_of[plan.tests[i].name] = k;
  }
  // Dependencies (job level, afterany): the setups of the required fixtures, DEPENDS, and for a
  // fixture's cleanup every test that sets up or requires that fixture.
  std::map<std::string, std::vector<std::string>> setup_of;
  for (const auto& t : plan.tests)
    for (const auto& f : t.setup) setup_of[f].push_back(t.name);
  for (const auto& t : tests)  // skipped runs still count as setups that passed
    if (skipped.count(t.name))
      for (const auto& f : t.setup) setup_of[f].push_back(t.name);
  for (auto& j : plan.jobs) {
    const std::size_t self = static_cast<std::size_t>(&j - plan.jobs.data());
    auto need = [&](const std::string& test) {
      if (auto it = plan.job_of.find(test); it != plan.job_of.end() && it->second != self) j.deps.insert(it->second);
    };
    for (auto i : j.tests) {
      const Test& t = plan.tests[i];
      for (const auto& f : t.required)
        for (const auto& s : setup_of[f]) need(s);
      for (const auto& d : t.depends) need(d);
      for (const auto& f : t.cleanup)
        for (const auto& u : plan.tests)
          if (std::count(u.setup.begin(), u.setup.end(), f) || std::count(u.required.begin(), u.required.end(), f)) need(u.name);
    }
  }
  // A fixture's cleanup (the report) waits for the checks too, though CTest does not order them:
  // it costs one scheduling pass and lets its collect step name a failed check as well. Every job
  // that does not itself wait for the cleanup is added.
  for (std::size_t c = 0; c < plan.jobs.size(); ++c) {
    bool is_cleanup = false;
    for (auto i : plan.jobs[c].tests) is_cleanup = is_cleanup || !plan.tests[i].cleanup.empty();
    if (!is_cleanup) continue;
    std::function<bool(std::size_t, std::set<std::size_t>&)> waits_for_c = [&](std::size_t k, std::set<std::size_t>& seen) {
      if (k == c) return true;
      if (!seen.insert(k).second) return false;
      for (auto d : plan.jobs[k].deps)
        if (waits_for_c(d, seen)) return true;
      return false;
    };
    for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
      std::set<std::size_t> seen;
      if (k != c && !waits_for_c(k, seen)) plan.jobs[c].deps.insert(k);
    }
  }
  // Submission order: every job after the jobs it waits for.
  std::vector<std::size_t> sorted;
  std::vector<int> mark(plan.jobs.size(), 0);
  std::function<void(std::size_t)> visit = [&](std::size_t k) {
    if (mark[k] == 2) return;
    if (mark[k] == 1) throw UsageError("the CTest dependencies form a cycle through " + plan.jobs[k].name);
    mark[k] = 1;
    for (auto d : plan.jobs[k].deps) visit(d);
    mark[k] = 2;
    sorted.push_back(k);
  };
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) visit(k);

  if (!o.dry_run) {
    fs::create_directories(state);
    fs::create_directories(logs);
    fs::create_directories(scripts);
    fs::create_directories(results / "failed_jobs");
    for (const auto& t : tests) {
      if (skipped.count(t.name)) {
        write_json(state / (t.name + ".json"), {{"test", t.name}, {"state", "PASSED"}, {"detail", "results present: not rerun"}});
        continue;
      }
      fs::remove(state / (t.name + ".json"));  // a previous attempt's state must not satisfy a dependent
      std::ofstream(state / (t.name + ".cmd")) << words(t.command) << "\n";
    }
  }
  const std::regex unsafe("[^A-Za-z0-9_.-]");
  json jplan = {{"results", results.string()}, {"created", now_text()}, {"tests", json::object()}, {"jobs", json::array()}};
  std::size_t arrays = 0;
  for (auto k : sorted) {
    Job& j = plan.jobs[k];
    bool cleanup = false;
    for (auto i : j.tests) cleanup = cleanup || !plan.tests[i].cleanup.empty();
    const std::string file_base = std::regex_replace(j.name, unsafe, "_");
    std::vector<std::string> cmd{"sbatch", "--parsable", "--job-name=vv:" + j.name, "--cpus-per-task=" + std::to_string(j.cpus),
                                 "--ntasks=1", "--nodes=1", "--time=" + std::to_string(j.minutes),
                                 "--output=" + (logs / (file_base + (j.array_index.empty() ? "-%j" : "-%A_%a") + ".slurm.out")).string()};
    if (!o.partition.empty()) cmd.push_back("--partition=" + o.partition);
    if (!o.account.empty()) cmd.push_back("--account=" + o.account);
    if (!j.array_index.empty()) {
      std::string a;
      for (int x : j.array_index) {
        if (!a.empty()) a += ',';
        a += std::to_string(x);
      }
      cmd.push_back("--array=" + a);
      ++arrays;
    }
    if (!j.deps.empty()) {
      std::string d = "--dependency=afterany";
      for (auto x : j.deps) d += ":" + (o.dry_run ? "<" + plan.jobs[x].name + ">" : plan.jobs[x].id);
      cmd.push_back(d);
    }
    cmd.insert(cmd.end(), o.sbatch_args.begin(), o.sbatch_args.end());
    const fs::path script = scripts / (file_base + ".sh");
    cmd.push_back(script.string());
    if (o.dry_run) {
      std::printf("%s\n", words(cmd).c_str());
      for (auto i : j.tests) std::printf("  %s: %s\n", plan.tests[i].name.c_str(), words(plan.tests[i].command).c_str());
      j.id = "<" + j.name + ">";
    } else {
      std::ofstream(script) << job_script(j, plan.tests, setup_of, state, logs, plan_file, cleanup);
      int status = 0;
      const std::string out = run_capture(words(cmd) + " 2>&1", status);
      if (status != 0 || out.empty() || !std::isdigit(static_cast<unsigned char>(out[0]))) {
        std::fprintf(stderr, "vv_slurm: sbatch refused job %s: %s", j.name.c_str(), out.c_str());
        std::fprintf(stderr, "vv_slurm: jobs submitted so far are in %s (scancel them by id)\n", plan_file.c_str());
        write_json(plan_file, jplan);
        return 1;
      }
      j.id = out.substr(0, out.find_first_of(";\n"));
    }
    json jj = {{"name", j.name}, {"id", j.id}, {"cpus", j.cpus}, {"minutes", j.minutes}, {"tests", json::array()},
               {"deps", json::array()}};
    for (auto x : j.deps) jj["deps"].push_back(plan.jobs[x].name);
    for (std::size_t n = 0; n < j.tests.size(); ++n) {
      const Test& t = plan.tests[j.tests[n]];
      const std::string id = j.array_index.empty() ? j.id : j.id + "_" + std::to_string(j.array_index[n]);
      jj["tests"].push_back(t.name);
      std::string case_name = arg_after(t.command, "--case");
      if (case_name.empty() && (t.name.ends_with(".run") || t.name.ends_with(".check")))
        case_name = t.name.substr(0, t.name.rfind('.'));
      jplan["tests"][t.name] = {{"job", j.name}, {"job_id", id}, {"case", case_name},
                                {"time_limit_s", j.minutes * 60}};
    }
    jplan["jobs"].push_back(jj);
    if (!o.dry_run) write_json(plan_file, jplan);
  }
  std::printf("vv_slurm: %zu tests in %zu jobs (%zu arrays), %zu runs with results present not rerun; results %s%s\n",
              plan.tests.size(), plan.jobs.size(), arrays, skipped.size(), results.c_str(),
              o.dry_run ? " (dry run: nothing submitted)" : "");
  if (!o.dry_run) std::printf("vv_slurm: plan %s, logs %s\n", plan_file.c_str(), logs.c_str());
  std::fflush(stdout);  // before a --wait of hours, not after it
  return 0;
}

std::string scontrol_state(const std::string& job_id) {
  int status = 0;
  const std::string out = run_capture("scontrol -o show job " + quote(job_id) + " 2>/dev/null", status);
  const auto p = out.find("JobState=");
  if (status != 0 || p == std::string::npos) return "";
  return out.substr(p + 9, out.find(' ', p) - p - 9);
}

// The failure markers: RESULTS/failed_jobs/<test>.json for every test of the plan (or those the job
// of --for waits for, transitively) that did not pass; a passed test's stale marker is removed.
int collect(const fs::path& plan_file, const std::string& for_test, bool print) {
  const json plan = read_json(plan_file);
  const fs::path results = plan.at("results").get<std::string>();
  const fs::path state = results / "slurm" / "state", markers = results / "failed_jobs";
  fs::create_directories(markers);
  std::set<std::string> scope;
  if (!for_test.empty()) {
    std::map<std::string, json> jobs;
    for (const auto& j : plan.at("jobs")) jobs[j.at("name").get<std::string>()] = j;
    const std::string start = plan.at("tests").contains(for_test) ? plan.at("tests").at(for_test).at("job").get<std::string>() : "";
    std::vector<std::string> todo{start};
    std::set<std::string> seen;
    while (!todo.empty()) {
      const std::string n = todo.back();
      todo.pop_back();
      if (!jobs.count(n)) continue;
      for (const auto& d : jobs[n].at("deps"))
        if (seen.insert(d.get<std::string>()).second) todo.push_back(d.get<std::string>());
    }
    for (const auto& n : seen)
      for (const auto& t : jobs[n].at("tests")) scope.insert(t.get<std::string>());
  }
  int failures = 0;
  for (const auto& [name, info] : plan.at("tests").items()) {
    if (!for_test.empty() && !scope.count(name)) continue;
    json st;
    const fs::path sf = state / (name + ".json");
    if (fs::exists(sf)) {
      try {
        st = read_json(sf);
      } catch (const json::exception&) {
        st = json::object();
      }
    }
    const std::string s = st.value("state", "");
    const fs::path marker = markers / (name + ".json");
    if (s == "PASSED" || s == "SKIPPED") {
      fs::remove(marker);
      continue;
    }
    const std::string job_id = info.at("job_id").get<std::string>();
    json m = {{"job", name}, {"case", info.value("case", "")}, {"scheduler", "slurm"}, {"job_id", job_id},
              {"time_limit_s", info.value("time_limit_s", 0)}, {"log", (results / "slurm" / "logs" / (name + ".log")).string()}};
    const std::string sc = scontrol_state(job_id);  // known to slurmctld for MinJobAge after the end
    if (s.empty()) {
      m["state"] = sc.empty() ? "NEVER_STARTED" : sc;
      m["detail"] = sc == "PENDING" || sc == "RUNNING" ? "still " + sc + " when the report was made"
                                                          : "the job never started its test (cancelled, or failed before it)";
    } else if (s == "RUNNING") {  // started, never finished: killed without a chance to say so
      m["state"] = sc.empty() || sc == "COMPLETED" ? "KILLED" : sc;
      m["detail"] = sc == "RUNNING" ? "still running when the report was made"
                                    : "ended without recording an exit (out of memory, node failure or SIGKILL)";
      m["elapsed_s"] = st.value("elapsed_s", json());
    } else {
      m["state"] = s == "KILLED" && (sc == "TIMEOUT" || sc == "CANCELLED" || sc == "PREEMPTED") ? sc : s;
      m["exit_code"] = st.value("exit_code", json());
      m["elapsed_s"] = st.value("elapsed_s", json());
      m["detail"] = st.value("detail", "");
    }
    write_json(marker, m);
    ++failures;
    if (print)
      std::printf("FAILED JOB %s (Slurm %s): %s, %s\n", name.c_str(), job_id.c_str(), m["state"].get<std::string>().c_str(),
                  m["detail"].get<std::string>().c_str());
  }
  return failures;
}

int wait_for(const fs::path& plan_file) {
  const json plan = read_json(plan_file);
  std::string ids;
  for (const auto& j : plan.at("jobs")) {
    if (!ids.empty()) ids += ',';
    ids += j.at("id").get<std::string>();
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    int status = 0;
    const std::string out = run_capture("squeue -h -o %i -j " + quote(ids) + " 2>/dev/null", status);
    if (status == 0 && out.find_first_not_of(" \n") == std::string::npos) break;
    if (status != 0 && out.empty()) {  // an id slurmctld forgot makes squeue fail: ask per job
      bool any = false;
      for (const auto& j : plan.at("jobs")) {
        const std::string st = scontrol_state(j.at("id").get<std::string>());
        any = any || st == "PENDING" || st == "RUNNING" || st == "CONFIGURING" || st == "COMPLETING";
      }
      if (!any) break;
    }
    std::this_thread::sleep_for(std::chrono::seconds(5));
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int failures = collect(plan_file, "", true);
  std::printf("vv_slurm: all jobs ended after %.0f s of waiting; %d failed\n", s, failures);
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "--help" || cmd == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (cmd == "submit") {
      const Options o = parse_submit(argc, argv);
      fs::path plan;
      const int rc = submit(o, plan);
      if (rc || o.dry_run || !o.wait) return rc;
      return wait_for(plan);
    }
    if (cmd == "collect" || cmd == "wait") {
      std::string plan, for_test;
      for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--plan" && i + 1 < argc) plan = argv[++i];
        else if (a == "--for" && i + 1 < argc && cmd == "collect") for_test = argv[++i];
        else throw UsageError(cmd + ": unknown option '" + a + "'");
      }
      if (plan.empty()) throw UsageError(cmd + ": --plan FILE is required");
      if (!fs::exists(plan)) throw UsageError("--plan " + plan + ": no such file");
      if (cmd == "wait") return wait_for(plan);
      collect(plan, for_test, false);
      return 0;
    }
    throw UsageError(cmd.empty() ? "give a command: submit, collect or wait" : "unknown command '" + cmd + "': allowed submit, collect, wait");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "vv_slurm: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vv_slurm: %s\n", e.what());
    return 1;
  }
}
