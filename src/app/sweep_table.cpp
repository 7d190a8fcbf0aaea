#include "app/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "touch/text.h"

namespace sticky::app {

namespace {

std::string number(double v) {
  if (v != v) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Runs grouped by scenario file, in file order.
std::map<std::string, std::vector<const scenario::RunResult*>> byFile(const std::vector<scenario::RunResult>& runs) {
  std::map<std::string, std::vector<const scenario::RunResult*>> m;
  for (const auto& r : runs) m[r.file].push_back(&r);
  return m;
}

}  // namespace

double successFraction(const std::vector<scenario::RunResult>& runs) {
  if (runs.empty()) return 1.0;
  const auto passed = std::count_if(runs.begin(), runs.end(), [](const auto& r) { return r.success; });
  return static_cast<double>(passed) / static_cast<double>(runs.size());
}

void printSuccessTable(std::ostream& out, const std::vector<scenario::RunResult>& runs) {
  char line[512];
  std::snprintf(line, sizeof line, "%-48s %8s %6s %8s\n", "scenario file", "success", "runs", "rate");
  out << line;
  long s = 0, n = 0;
  for (const auto& [file, rs] : byFile(runs)) {
    const long ok = std::count_if(rs.begin(), rs.end(), [](const auto* r) { return r->success; });
    const long total = static_cast<long>(rs.size());
    std::snprintf(line, sizeof line, "%-48s %8ld %6ld %7.0f%%\n", file.c_str(), ok, total, 100.0 * ok / total);
    out << line;
    s += ok;
    n += total;
  }
  if (n) {
    std::snprintf(line, sizeof line, "%-48s %8ld %6ld %7.0f%%\n", "all", s, n, 100.0 * s / n);
    out << line;
  }
}

void printSummary(std::ostream& out, const std::vector<scenario::RunResult>& runs) {
  for (const auto& [file, rs] : byFile(runs)) {
    std::string failing;
    for (const auto* r : rs)
      if (!r->success) failing += (failing.empty() ? "" : " ") + std::to_string(r->seed);
    out << file << ": " << rs.size() << " runs, failing seeds: " << (failing.empty() ? "none" : failing) << '\n';
    std::vector<std::string> names;
    std::map<std::string, std::vector<double>> values;
    std::map<std::string, int> nans;
    for (const auto* r : rs)
      for (const auto& c : r->criteria) {
        if (!values.count(c.name) && !nans.count(c.name)) names.push_back(c.name);
        if (c.value == c.value) values[c.name].push_back(c.value);
        else ++nans[c.name];
      }
    for (const std::string& name : names) {
      std::vector<double>& v = values[name];
      std::sort(v.begin(), v.end());
      char line[256];
      if (v.empty()) {
        std::snprintf(line, sizeof line, "  %-28s no finite values", name.c_str());
      } else {
        const size_t k = v.size();
        const double median = k % 2 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
        std::snprintf(line, sizeof line, "  %-28s min %-12.6g median %-12.6g max %.6g", name.c_str(), v.front(),
                      median, v.back());
      }
      out << line;
      if (nans[name]) out << " (" << nans[name] << " NaN)";
      out << '\n';
    }
  }
}

void writeRunsCsv(std::ostream& out, const std::vector<scenario::RunResult>& runs) {
  std::vector<std::string> names;
  for (const auto& r : runs)
    for (const auto& c : r.criteria)
      if (std::find(names.begin(), names.end(), c.name) == names.end()) names.push_back(c.name);
  out << "file,seed,pass";
  for (const auto& n : names) out << ',' << text::csvField(n);
  out << '\n';
  for (const auto& r : runs) {
    out << text::csvField(r.file) << ',' << r.seed << ',' << (r.success ? 1 : 0);
    for (const auto& n : names) {
      out << ',';
      for (const auto& c : r.criteria)
        if (c.name == n) {
          out << number(c.value);
          break;
        }
    }
    out << '\n';
  }
}

}  // namespace sticky::app
