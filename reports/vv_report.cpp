// vv_report --results DIR --out DIR [--baseline FILE]: renders the V&V report from results JSON.
// Exit 0 when the report was written (failed cases are shown in it), 2 on bad usage or when it
// could not be written.
#include <cstdio>
#include <exception>
#include <string>

#include "report.hpp"

namespace {
int usage(const std::string& why) {
  std::fprintf(stderr, "vv_report: %s\nusage: vv_report --results DIR --out DIR [--baseline FILE]\n", why.c_str());
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  vv::ReportOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage("option " + a + " needs a value");
    if (a == "--results")
      o.results = argv[++i];
    else if (a == "--out")
      o.out = argv[++i];
    else if (a == "--baseline")
      o.baseline = argv[++i];
    else
      return usage("unknown option " + a + " (allowed: --results, --out, --baseline)");
  }
  if (o.results.empty() || o.out.empty()) return usage("--results and --out are required");
  try {
    const auto s = vv::write_report(o);
    std::printf("report: %zu cases, %zu failed, %zu unreadable, %zu batch jobs failed -> %s/index.html, %s/report.md\n",
                s.cases, s.failed, s.unreadable, s.failed_jobs, o.out.c_str(), o.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vv_report: the report could not be written: %s\n", e.what());
    return 2;
  }
}
