// `sticky replay FILE.osc`: a recorded session through the same input path: the
// monitor, or the cloth or teleop application headless (with the session's hot-keys
// from its /sticky/key markers), optionally rendered to a video.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/input_options.h"
#include "app/live_options.h"
#include "app/monitor.h"
#include "live/cloth_scene.h"
#include "live/key_log.h"
#include "live/replay_video.h"
#include "live/teleop_scene.h"
#include "touch/tuio/replay.h"

namespace sticky::app {

namespace {

struct ReplayOptions {
  InputOptions input;
  SceneOptions scene;
  std::string path;
  double pace_hz = touch::tuio::kDefaultPaceHz;
};

// Reads the recording; warns when it had no time and was paced.
touch::tuio::ReplayResult readReplay(const ReplayOptions& o) {
  touch::tuio::ReplayResult r = touch::tuio::replayFile(o.path, o.input.tuio, o.pace_hz);
  if (r.paced)
    std::fprintf(stderr,
                 "sticky replay: warning: %s has no time tags (its bundles are stamped \"immediately\"): paced at "
                 "%g Hz, one TUIO frame (fseq) per step; --pace HZ sets the rate\n",
                 o.path.c_str(), o.pace_hz);
  return r;
}

int runReplayApp(ReplayOptions& o) {
  const scenario::ScenarioDef def = loadLiveScene(o.scene, o.input.app_name);
  std::unique_ptr<live::LiveScene> scene;
  if (o.input.app_name == "cloth") scene = std::make_unique<live::ClothScene>(def);
  else scene = std::make_unique<live::TeleopScene>(def);
  const touch::tuio::ReplayResult r = readReplay(o);
  const std::vector<live::KeyEvent> keys = live::readKeyEvents(o.path);
  Monitor monitor(o.input.frames_path, false);
  for (const auto& f : r.frames) monitor.onFrame(f);
  monitor.flush();
  live::ReplayVideoSettings vs;
  vs.video_path = o.input.video_path;
  vs.width = o.scene.width, vs.height = o.scene.height, vs.fps = o.scene.fps;
  vs.shadows = !o.scene.no_shadows;
  const live::ReplayVideoResult out = live::replayScene(*scene, r, keys, vs);
  std::fprintf(stderr, "sticky replay: %s %.3f s, %ld steps, %zu frames, %zu hot-keys, %d video frames, %s\n",
               o.input.app_name.c_str(), out.sim_s, out.steps, r.frames.size(), keys.size(), out.video_frames,
               r.stats.summary().c_str());
  return 0;
}

int runReplay(ReplayOptions& o) {
  if (o.input.app_name != "monitor") return runReplayApp(o);
  if (!o.input.video_path.empty()) {
    std::fprintf(stderr, "sticky replay: --video needs --app cloth or teleop\n");
    return 2;
  }
  const touch::tuio::ReplayResult r = readReplay(o);
  Monitor monitor(o.input.frames_path, !o.input.quiet);
  for (const auto& f : r.frames) monitor.onFrame(f);
  monitor.flush();
  std::fprintf(stderr, "sticky replay: %.3f s, %s\n", r.end_s, r.stats.summary().c_str());
  return 0;
}

}  // namespace

Runner addReplay(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  app.add_option("FILE", o->path, "recording: sticky's --record output or an oscdump capture")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--pace", o->pace_hz,
                 "frames per second for a recording without time tags (bundles stamped \"immediately\")")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  addInputOptions(app, o->input);
  addSceneOptions(app, o->scene);
  return [o] { return runReplay(*o); };
}

}  // namespace sticky::app
