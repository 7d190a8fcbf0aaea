#include "app/cli_checks.h"

#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "touch/input_error.h"

namespace sticky::app {

namespace {

// Reads a non-negative decimal integer at s[pos...], advancing pos; nullopt when
// there is no digit or it overflows 2^40.
std::optional<long> readCount(const std::string& s, size_t& pos) {
  const size_t start = pos;
  long v = 0;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) {
    v = v * 10 + (s[pos++] - '0');
    if (v > (1L << 40)) return std::nullopt;
  }
  if (pos == start) return std::nullopt;
  return v;
}

// A validator from a parser: the error names the expected form and the text given.
template <class Parse>
CLI::Validator fromParser(Parse parse, const std::string& form) {
  return CLI::Validator(
      [parse, form](std::string& s) -> std::string {
        return parse(s) ? std::string() : "expected " + form + ", got '" + s + "'";
      },
      form);
}

}  // namespace

std::optional<FrameSize> parseFrameSize(const std::string& s) {
  size_t pos = 0;
  const auto w = readCount(s, pos);
  if (!w || pos >= s.size() || s[pos] != 'x') return std::nullopt;
  ++pos;
  const auto h = readCount(s, pos);
  if (!h || pos != s.size()) return std::nullopt;
  for (long v : {*w, *h})
    if (v < 16 || v > 8192 || v % 2) return std::nullopt;
  return FrameSize{static_cast<int>(*w), static_cast<int>(*h)};
}

std::optional<SeedRange> parseSeedRange(const std::string& s) {
  size_t pos = 0;
  const auto a = readCount(s, pos);
  if (!a) return std::nullopt;
  if (pos == s.size()) return SeedRange{*a, *a};
  if (s.compare(pos, 2, "..") != 0) return std::nullopt;
  pos += 2;
  const auto b = readCount(s, pos);
  if (!b || pos != s.size() || *b < *a) return std::nullopt;
  return SeedRange{*a, *b};
}

std::optional<Shard> parseShard(const std::string& s) {
  size_t pos = 0;
  const auto i = readCount(s, pos);
  if (!i || pos >= s.size() || s[pos] != '/') return std::nullopt;
  ++pos;
  const auto n = readCount(s, pos);
  if (!n || pos != s.size() || *n < 1 || *i >= *n || *n > 1000000) return std::nullopt;
  return Shard{static_cast<int>(*i), static_cast<int>(*n)};
}

CLI::Validator frameSizeCheck() {
  return fromParser(parseFrameSize, "WxH with even sizes in 16..8192");
}
CLI::Validator seedRangeCheck() { return fromParser(parseSeedRange, "A..B with 0 <= A <= B (or one seed)"); }
CLI::Validator shardCheck() { return fromParser(parseShard, "I/N with 0 <= I < N"); }

CLI::Validator outputFileCheck(bool allow_stdout) {
  return CLI::Validator(
      [allow_stdout](std::string& s) -> std::string {
        namespace fs = std::filesystem;
        if (s == "-") return allow_stdout ? "" : "standard output ('-') is not supported here";
        if (s.empty()) return "empty path";
        std::error_code ec;
        if (fs::is_directory(s, ec)) return "'" + s + "' is a folder, not a file";
        const fs::path dir = fs::path(s).parent_path().empty() ? fs::path(".") : fs::path(s).parent_path();
        if (!fs::is_directory(dir, ec)) return "cannot write '" + s + "': folder '" + dir.string() + "' does not exist";
        if (access(dir.c_str(), W_OK) != 0) return "cannot write '" + s + "': folder '" + dir.string() + "' is not writable";
        return "";
      },
      allow_stdout ? "FILE or -" : "FILE");
}

std::optional<Shard> shardFromSlurm() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  if (!id) return std::nullopt;
  auto number = [](const char* name, long fallback) {
    const char* v = std::getenv(name);
    if (!v) return fallback;
    size_t pos = 0;
    const std::string s = v;
    const auto n = readCount(s, pos);
    if (!n || pos != s.size()) throw InputError("", 0, name, std::string("not a count: '") + v + "'");
    return *n;
  };
  const long task = number("SLURM_ARRAY_TASK_ID", 0), first = number("SLURM_ARRAY_TASK_MIN", 0),
             step = number("SLURM_ARRAY_TASK_STEP", 1), count = number("SLURM_ARRAY_TASK_COUNT", -1);
  if (count < 1) throw InputError("", 0, "SLURM_ARRAY_TASK_COUNT", "missing beside SLURM_ARRAY_TASK_ID");
  const long index = step > 0 ? (task - first) / step : -1;
  if (task < first || step < 1 || (task - first) % step != 0 || index >= count)
    throw InputError("", 0, "SLURM_ARRAY_TASK_ID",
                     "task " + std::to_string(task) + " is not in an array of " + std::to_string(count) +
                         " tasks from " + std::to_string(first) + " by " + std::to_string(step));
  return Shard{static_cast<int>(index), static_cast<int>(count)};
}

}  // namespace sticky::app
