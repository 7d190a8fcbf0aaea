#include "app/live_options.h"

#include <cstdio>

#include "scenario/scenario_file.h"
#include "touch/input_error.h"

namespace sticky::app {

void addSceneOptions(CLI::App& app, SceneOptions& o) {
  app.add_option("--scene", o.scene_path,
                 "take the scene and camera from this scenario file (default: scenarios/cloth/translate.yaml "
                 "or scenarios/teleop/gather_push_book.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--size", o.size, "window and video size WxH")->capture_default_str();
  app.add_option("--fps", o.fps, "video frames per second")->check(CLI::Range(1, 240))->capture_default_str();
  app.add_flag("--no-shadows", o.no_shadows, "draw without shadows (faster on a software renderer)");
}

scenario::ScenarioDef loadLiveScene(SceneOptions& o, const std::string& app_name) {
  int w = 0, h = 0;
  char rest = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d%c", &w, &h, &rest) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192 ||
      w % 2 || h % 2)
    throw InputError("", 0, "--size", "expected WxH with even sizes in 16..8192, got '" + o.size + "'");
  o.width = w, o.height = h;
  std::string path = o.scene_path;
  if (path.empty())
    path = std::string(STICKY_SOURCE_DIR) +
           (app_name == "cloth" ? "/scenarios/cloth/translate.yaml" : "/scenarios/teleop/gather_push_book.yaml");
  scenario::ScenarioDef def = scenario::loadScenario(path);
  if (def.app != app_name)
    throw InputError(path, 0, "app", "the scene is a " + def.app + " scenario, not " + app_name);
  return def;
}

}  // namespace sticky::app
