// Timing helper and writers for bench rows.
#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "touch/text.h"
#include "version/version.h"

namespace sticky::bench {

double medianTimeUs(const std::function<void()>& fn, int reps, int warmup) {
  for (int i = 0; i < warmup; ++i) fn();
  std::vector<double> us;
  us.reserve(static_cast<size_t>(std::max(reps, 1)));
  for (int i = 0; i < std::max(reps, 1); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::nth_element(us.begin(), us.begin() + us.size() / 2, us.end());
  return us[us.size() / 2];
}

std::string machineDescription() {
  std::string model = "unknown cpu";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  double load = -1;
  std::ifstream("/proc/loadavg") >> load;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s, %u cores, load %.2f", model.c_str(), std::thread::hardware_concurrency(), load);
  return buf;
}

namespace {

// The key=value words of a settings text as JSON fields (numbers when the whole
// value reads as one); other words stay only in the text.
nlohmann::ordered_json settingsParams(const std::string& settings) {
  nlohmann::ordered_json p = nlohmann::ordered_json::object();
  std::istringstream words(settings);
  for (std::string w; words >> w;) {
    const size_t eq = w.find('=');
    if (eq == std::string::npos || eq == 0) continue;
    const std::string key = w.substr(0, eq), value = w.substr(eq + 1);
    char* end = nullptr;
    const long long n = std::strtoll(value.c_str(), &end, 10);
    if (!value.empty() && *end == '\0') {
      p[key] = n;  // an integer stays one
      continue;
    }
    const double v = std::strtod(value.c_str(), &end);
    if (!value.empty() && *end == '\0') p[key] = v;
    else p[key] = value;
  }
  return p;
}

// A text output: the file, or standard output for "-".
class Output {
 public:
  explicit Output(const std::string& path) {
    if (path == "-") return;
    file_.open(path);
    if (!file_) throw std::runtime_error("cannot write " + path);
  }
  std::ostream& stream() { return file_.is_open() ? static_cast<std::ostream&>(file_) : std::cout; }

 private:
  std::ofstream file_;
};

}  // namespace

std::string rowWords(const Row& r) {
  return "size=" + std::to_string(r.size) + " iterations=" + std::to_string(r.iterations) + " " + r.settings;
}

namespace {

// Whether `words` (space-separated) has `want` as a word, and whether it has a word
// with want's key (the part up to and including '='; the whole word if it has none).
struct WordSearch {
  bool found = false, key_found = false;
};
WordSearch findWord(const std::string& words, const std::string& want) {
  const size_t eq = want.find('=');
  const size_t key_len = eq == std::string::npos ? want.size() : eq + 1;
  WordSearch r;
  for (size_t at = 0; !r.found && at < words.size();) {
    const size_t end = std::min(words.find(' ', at), words.size());
    r.found = words.compare(at, end - at, want) == 0;
    r.key_found = r.key_found || (end - at >= key_len && words.compare(at, key_len, want, 0, key_len) == 0);
    at = end + 1;
  }
  return r;
}

}  // namespace

bool matchesOnly(const std::vector<std::string>& only, const std::string& words) {
  for (const std::string& want : only)
    if (!findWord(words, want).found) return false;
  return true;
}

bool mayMatchOnly(const std::vector<std::string>& only, const std::string& words) {
  for (const std::string& want : only) {
    const WordSearch w = findWord(words, want);
    if (w.key_found && !w.found) return false;
  }
  return true;
}

std::string rowToJson(const Row& r) {
  nlohmann::ordered_json j;
  j["suite"] = r.suite;
  j["case"] = r.case_name;
  j["impl"] = r.impl;
  j["size"] = r.size;
  j["iterations"] = r.iterations;
  j["time_us"] = r.time_us;
  j["sim_s"] = r.sim_s;
  j["error"] = r.error;
  j["error_unit"] = r.error_unit;
  j["settings"] = r.settings;
  j["params"] = settingsParams(r.settings);
  j["machine"] = r.machine;
  j["sticky_version"] = kVersion;
  j["sticky_commit"] = kGitCommit;
  return j.dump();
}

void writeJsonArray(const std::string& path, const std::vector<Row>& rows) {
  Output out(path);
  out.stream() << "[\n";
  for (size_t i = 0; i < rows.size(); ++i) out.stream() << rowToJson(rows[i]) << (i + 1 < rows.size() ? ",\n" : "\n");
  out.stream() << "]\n";
}

void writeJsonLines(const std::string& path, const std::vector<Row>& rows) {
  Output out(path);
  for (const Row& r : rows) out.stream() << rowToJson(r) << '\n';
}

void writeCsv(const std::string& path, const std::vector<Row>& rows) {
  Output file(path);
  std::ostream& out = file.stream();
  out.precision(17);  // doubles read back exactly
  out << "suite,case,impl,size,iterations,time_us,sim_s,error,error_unit,settings,machine,sticky_version,sticky_commit\n";
  for (const Row& r : rows) {
    out << text::csvField(r.suite) << ',' << text::csvField(r.case_name) << ',' << text::csvField(r.impl) << ','
        << r.size << ',' << r.iterations << ',' << r.time_us << ',' << r.sim_s << ','
        << r.error << ',' << text::csvField(r.error_unit) << ',' << text::csvField(r.settings) << ','
        << text::csvField(r.machine) << ',' << kVersion << ',' << kGitCommit << '\n';
  }
}

std::string formatTable(const std::vector<Row>& rows) {
  std::ostringstream s;
  char line[512];
  std::snprintf(line, sizeof line, "%-8s %-18s %-18s %5s %5s %12s %10s %12s %-9s %s\n", "suite",
                "case", "impl", "size", "iter", "time_us", "sim_s", "error", "unit", "settings");
  s << line;
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "%-8s %-18s %-18s %5d %5d %12.3f %10.5f %12.4g %-9s %s\n",
                  r.suite.c_str(), r.case_name.c_str(), r.impl.c_str(), r.size, r.iterations,
                  r.time_us, r.sim_s, r.error, r.error_unit.c_str(), r.settings.c_str());
    s << line;
  }
  return s.str();
}

}  // namespace sticky::bench
