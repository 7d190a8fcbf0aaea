// Fuzzes the scenario reader: any bytes as a scenario file load or fail with a
// sticky::InputError (file, line, field); nothing else escapes, nothing crashes, and
// the budgets keep every input's memory small (libFuzzer's -rss_limit_mb).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "scenario/scenario_file.h"
#include "touch/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/sticky_fuzz_scenario_" + std::to_string(getpid()) + ".yaml";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    sticky::scenario::loadScenario(path);
  } catch (const sticky::InputError&) {
  }
  return 0;
}
