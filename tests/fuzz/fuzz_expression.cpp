// Fuzzes the scenario expression parser: any text evaluates to a finite number or
// throws std::invalid_argument; nothing else (no crash, no deep recursion, no NaN).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>

#include "scenario/expression.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const std::map<std::string, double> values = {{"a", 0.5}, {"angle", 1.25}, {"x0", -3}, {"big", 1e300}};
  try {
    const double x = sticky::scenario::evaluate(text, values);
    if (!std::isfinite(x)) std::abort();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
