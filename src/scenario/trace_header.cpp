#include "scenario/trace_header.h"

#include <nlohmann/json.hpp>

#include "version/version.h"

namespace sticky::scenario {

std::vector<std::string> qposNames(const mjModel* m) {
  std::vector<std::string> out;
  for (int j = 0; j < m->njnt; ++j) {
    const char* n = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string name = n && *n ? n : "joint" + std::to_string(j);
    switch (m->jnt_type[j]) {
      case mjJNT_FREE:
        for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz"}) out.push_back(name + ":" + c);
        break;
      case mjJNT_BALL:
        for (const char* c : {"qw", "qx", "qy", "qz"}) out.push_back(name + ":" + c);
        break;
      default: out.push_back(name);
    }
  }
  return out;
}

std::string traceHeader(const ScenarioDef& def, const mjModel* m) {
  nlohmann::ordered_json j;
  j["header"] = "sticky trace";
  j["app"] = def.app;
  j["scenario"] = def.name;
  j["file"] = def.file;
  j["seed"] = def.seed;
  if (m) {
    j["qpos"] = qposNames(m);
  } else {
    std::vector<std::string> measures;
    for (const Criterion& c : def.criteria) measures.push_back(c.name);
    measures.push_back("fingers");
    j["measures"] = measures;
  }
  j["sticky_version"] = kVersion;
  j["sticky_commit"] = kGitCommit;
  return j.dump();
}

}  // namespace sticky::scenario
