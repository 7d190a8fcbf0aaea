// Every measure a scenario criterion may name: where it applies and what the criterion
// must give with it (docs/scenarios.md's table says what each measures; a test keeps
// the two lists equal). The scenario reader accepts
// exactly these names and checks their needs; clothMeasure (cloth_measures.h) and the
// teleop runner compute them, and throw std::logic_error for a registered measure
// they do not know, so a name added here without its code fails the first run.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sticky::scenario {

enum class MeasureApp {
  Cloth,   // of a cloth world: the cloth application's, or a teleop scene's towel
  Teleop,  // of the robot scene: objects, the IK
  Both,    // either application
};

struct MeasureInfo {
  std::string_view name;
  MeasureApp app = MeasureApp::Both;
  bool needs_object = false;  // the criterion names `object: NAME`
  bool needs_goal = false;    // the criterion gives `goal: [x, y]`
  bool needs_along = false;   // the criterion gives `along: [x, y, z]`
  // Computed by the runner (session/run.cpp), which owns the watching operator, not by
  // a session: a session's measure() gives NaN for it.
  bool runners = false;
};

// In the order of docs/scenarios.md's table.
const std::vector<MeasureInfo>& measureRegistry();
// The entry of `name`, or nullptr.
const MeasureInfo* findMeasure(std::string_view name);
// The names, ", "-separated, for error messages.
std::string measureNames();

}  // namespace sticky::scenario
