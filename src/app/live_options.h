// Options shared by `live` and `replay` for the cloth and teleop applications: which
// scene to load (a scenario file's scene and camera; its operator and criteria are
// not used), the file's budgets (run's --max-... flags) and the picture size and
// video rate.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "scenario/budgets.h"
#include "scenario/scenario_def.h"

namespace sticky::app {

struct SceneOptions {
  std::string scene_path;      // --scene FILE.yaml; empty = the app's default scenario
  std::string size = "1280x720";
  int fps = 30;                // video frames per second
  bool no_shadows = false;     // skip the shadow pass (faster frames on a software renderer)
  int width = 1280, height = 720;  // parsed from size
  scenario::Budgets budgets;   // --max-...: the scene file is checked against them, as `run` does
};

void addSceneOptions(CLI::App& app, SceneOptions& o);

// Parses --size and loads the scene for app "cloth" or "teleop". Throws
// sticky::InputError naming the option or the file.
scenario::ScenarioDef loadLiveScene(SceneOptions& o, const std::string& app_name);

}  // namespace sticky::app
