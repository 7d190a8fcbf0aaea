#include "scenario/verdict_overlay.h"

#include <cstdio>

namespace sticky::scenario {

render::Overlay withName(render::Overlay ov, const std::string& name) {
  ov.text_left = "scenario" + std::string(ov.text_left.empty() ? "" : "\n") + ov.text_left;
  ov.text_right = name + std::string(ov.text_right.empty() ? "" : "\n") + ov.text_right;
  return ov;
}

render::Overlay withVerdict(render::Overlay ov, const std::string& name, const std::vector<CriterionResult>& criteria) {
  bool success = true;
  for (const auto& c : criteria) success = success && c.pass;
  ov.text_left = success ? "PASS" : "FAIL";
  ov.text_right = name;
  char buf[160];
  for (const auto& c : criteria) {
    if (c.min && c.max)
      std::snprintf(buf, sizeof buf, "%.4g in [%.4g, %.4g] %s", c.value, *c.min, *c.max, c.pass ? "ok" : "FAIL");
    else
      std::snprintf(buf, sizeof buf, "%.4g %s %.4g %s", c.value, c.min ? ">=" : "<=", c.limit, c.pass ? "ok" : "FAIL");
    ov.text_left += "\n" + c.name;
    ov.text_right += std::string("\n") + buf;
  }
  return ov;
}

}  // namespace sticky::scenario
