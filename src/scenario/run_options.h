// How a scenario is run: outputs asked for on the command line.
#pragma once

#include <string>

#include "scenario/progress.h"

namespace sticky::scenario {

struct RunOptions {
  std::string video_path;     // --video: MP4 to write ("" = none)
  int width = 1280, height = 720, fps = 30;
  bool shadows = true;        // --no-shadows: about 3x faster frames on a software renderer
  std::string trace_path;     // --trace: JSON lines, one per control step / cloth frame
  std::string save_scene_path;  // --save-scene: the composed MJCF posed at the start (teleop), the backdrop (cloth)
  ProgressMode progress = ProgressMode::off;  // progress on stderr (progress.h)
};

}  // namespace sticky::scenario
