#include "app/live_options.h"

#include "app/budget_options.h"
#include "app/cli_checks.h"
#include "data/data_dir.h"
#include "scenario/scenario_file.h"
#include "touch/input_error.h"

namespace sticky::app {

void addSceneOptions(CLI::App& app, SceneOptions& o) {
  app.add_option("--scene", o.scene_path,
                 "take the scene and camera from this scenario file (default: scenarios/cloth/translate.yaml "
                 "or scenarios/teleop/gather_push_book.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--size", o.size, "window and video size WxH")->check(frameSizeCheck())->capture_default_str();
  app.add_option("--fps", o.fps, "video frames per second (live: the highest rate; frames are written as shown, each at its time)")->check(CLI::Range(1, 240))->capture_default_str();
  app.add_flag("--no-shadows", o.no_shadows, "draw without shadows (faster on a software renderer)");
  addBudgetOptions(app, o.budgets);
}

scenario::ScenarioDef loadLiveScene(SceneOptions& o, const std::string& app_name) {
  const auto size = parseFrameSize(o.size);  // checked by frameSizeCheck() when parsed
  if (!size) throw InputError("", 0, "--size", "expected WxH with even sizes in 16..8192, got '" + o.size + "'");
  o.width = size->width, o.height = size->height;
  std::string path = o.scene_path;
  if (path.empty())
    path = dataPath(app_name == "cloth" ? "scenarios/cloth/translate.yaml" : "scenarios/teleop/gather_push_book.yaml");
  scenario::ScenarioDef def = scenario::loadScenario(path, std::nullopt, o.budgets);
  if (def.app != app_name)
    throw InputError(path, 0, "app", "the scene is a " + def.app + " scenario, not " + app_name);
  return def;
}

}  // namespace sticky::app
