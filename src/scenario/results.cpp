#include "scenario/results.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "touch/input_error.h"
#include "version/version.h"
#include "touch/text.h"

namespace sticky::scenario {

using json = nlohmann::ordered_json;

RunResult finishRun(const ScenarioDef& def, std::vector<CriterionResult> criteria, double sim_time_s,
                    int video_frames, std::chrono::steady_clock::time_point wall_start) {
  RunResult r;
  r.scenario = def.name;
  r.file = def.file;
  r.seed = def.seed;
  r.values = def.values;
  r.criteria = std::move(criteria);
  r.success = true;
  for (const CriterionResult& c : r.criteria) r.success = r.success && c.pass;
  r.sim_time_s = sim_time_s;
  r.video_frames = video_frames;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

CriterionResult judge(const Criterion& c, double value) {
  CriterionResult r;
  r.name = c.name;
  r.value = value;
  r.min = c.min;
  r.max = c.max;
  const bool lo_ok = !c.min || value >= *c.min;
  const bool hi_ok = !c.max || value <= *c.max;
  r.pass = lo_ok && hi_ok && value == value;  // NaN never passes
  r.limit = !lo_ok ? *c.min : (c.max ? *c.max : *c.min);
  return r;
}

std::string resultsToJson(const RunResult& r, bool with_wall_time) {
  json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["success"] = r.success;
  json cs = json::array();
  for (const CriterionResult& c : r.criteria) {
    json o;
    o["name"] = c.name;
    o["value"] = c.value == c.value ? json(c.value) : json(nullptr);
    o["limit"] = c.limit;
    o["pass"] = c.pass;
    if (c.min) o["min"] = *c.min;
    if (c.max) o["max"] = *c.max;
    cs.push_back(o);
  }
  j["criteria"] = cs;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = with_wall_time ? r.wall_time_s : 0.0;
  j["file"] = r.file;
  j["values"] = r.values;
  j["mujoco_warnings"] = r.mujoco_warnings;
  if (r.stall_fraction) j["stall_fraction"] = *r.stall_fraction;
  if (r.refused_fraction) j["refused_fraction"] = *r.refused_fraction;
  if (!r.hidden.empty()) j["hidden"] = r.hidden;
  if (!r.operator_stats.empty()) j["operator"] = r.operator_stats;
  j["sticky_version"] = kVersion;
  j["sticky_commit"] = kGitCommit;
  if (!r.sweep_id.empty()) j["sweep_id"] = r.sweep_id;
  // Names are checked at load; replace still guards a RunResult built elsewhere.
  return j.dump(1, ' ', false, json::error_handler_t::replace);
}

RunResult resultsFromJson(const std::string& text, const std::string& file) {
  try {
    const json j = json::parse(text);
    RunResult r;
    r.scenario = j.at("scenario").get<std::string>();
    r.seed = j.at("seed").get<long>();
    r.success = j.at("success").get<bool>();
    for (const json& o : j.at("criteria")) {
      CriterionResult c;
      c.name = o.at("name").get<std::string>();
      c.value = o.at("value").is_null() ? std::nan("") : o["value"].get<double>();
      c.limit = o.at("limit").get<double>();
      c.pass = o.at("pass").get<bool>();
      r.criteria.push_back(c);
    }
    r.sim_time_s = j.at("sim_time_s").get<double>();
    r.wall_time_s = j.at("wall_time_s").get<double>();
    r.file = j.value("file", "");
    r.mujoco_warnings = j.value("mujoco_warnings", 0L);
    if (j.contains("stall_fraction") && j["stall_fraction"].is_number())
      r.stall_fraction = j["stall_fraction"].get<double>();
    if (j.contains("refused_fraction") && j["refused_fraction"].is_number())
      r.refused_fraction = j["refused_fraction"].get<double>();
    r.sweep_id = j.value("sweep_id", "");
    if (j.contains("hidden") && j["hidden"].is_object())
      for (const auto& [k, v] : j["hidden"].items())
        if (v.is_number()) r.hidden[k] = v.get<double>();
    if (j.contains("operator") && j["operator"].is_object())
      for (const auto& [k, v] : j["operator"].items())
        if (v.is_number()) r.operator_stats[k] = v.get<double>();
    return r;
  } catch (const json::exception& e) {
    throw InputError(file, 0, "", std::string("not a results file: ") + e.what());
  }
}

std::string verdictLine(const RunResult& r) {
  std::string s = std::string(r.success ? "PASS " : "FAIL ") + text::printable(r.scenario) + " seed " + std::to_string(r.seed) + ":";
  char buf[160];
  for (size_t i = 0; i < r.criteria.size(); ++i) {
    const CriterionResult& c = r.criteria[i];
    const char* op = c.min && c.max ? "in" : (c.min ? ">=" : "<=");
    if (c.min && c.max)
      std::snprintf(buf, sizeof buf, "%s %s %.4g in [%.4g, %.4g]%s", i ? "," : "", text::printable(c.name, 80).c_str(), c.value, *c.min,
                    *c.max, c.pass ? "" : " (FAIL)");
    else
      std::snprintf(buf, sizeof buf, "%s %s %.4g %s %.4g%s", i ? "," : "", text::printable(c.name, 80).c_str(), c.value, op, c.limit,
                    c.pass ? "" : " (FAIL)");
    s += buf;
  }
  std::snprintf(buf, sizeof buf, " [%.2f s simulated in %.2f s]", r.sim_time_s, r.wall_time_s);
  s += buf;
  if (r.mujoco_warnings > 0) s += " [" + std::to_string(r.mujoco_warnings) + " MuJoCo warnings: see stderr]";
  return s;
}

}  // namespace sticky::scenario
