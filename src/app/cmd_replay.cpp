// `sticky replay FILE.osc`: a recorded session through the same input path: the
// monitor, or the cloth or teleop application headless (with the session's hot-keys
// from its /sticky/key markers), optionally rendered to a video.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/input_options.h"
#include "app/live_options.h"
#include "app/monitor.h"
#include "live/key_log.h"
#include "live/replay_video.h"
#include "render/video_writer.h"
#include "session/run.h"
#include "touch/input_error.h"
#include "touch/tuio/replay.h"

namespace sticky::app {

namespace {

struct ReplayOptions {
  InputOptions input;
  SceneOptions scene;
  std::string path;
  double pace_hz = touch::tuio::kDefaultPaceHz;
  double max_duration_s = 86400;  // budget: longest session the apps simulate (docs/budgets.md)
  const CLI::App* app = nullptr;
};

// The recording read with its own receiver settings (unless overridden), its
// warnings (an incomplete last line; no time tags, so paced) printed.
touch::tuio::ReplayResult readReplay(ReplayOptions& o) {
  applyRecordedSettings(*o.app, o.path, o.input);
  touch::tuio::ReplayResult r = touch::tuio::replayFile(o.path, o.input.tuio, o.pace_hz);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "sticky replay: warning: %s\n", w.c_str());
  if (r.paced)
    std::fprintf(stderr,
                 "sticky replay: warning: %s has no time tags (its bundles are stamped \"immediately\"): paced at "
                 "%g Hz, one TUIO frame (fseq) per step; --pace HZ sets the rate\n",
                 o.path.c_str(), o.pace_hz);
  return r;
}

int runReplayApp(ReplayOptions& o) {
  const scenario::ScenarioDef def = loadLiveScene(o.scene, o.input.app_name);
  if (!o.input.video_path.empty()) render::checkVideoPath(o.input.video_path);
  const touch::tuio::ReplayResult r = readReplay(o);
  // Simulating a session is the costly part: a time tag days ahead would step for ever.
  if (r.end_s > o.max_duration_s)
    throw InputError(o.path, r.end_line, "time tag",
                     "the session lasts " + std::to_string(r.end_s) + " s, more than the replay budget of " +
                         std::to_string(o.max_duration_s) + " s (--max-duration)");
  std::unique_ptr<session::Session> scene = session::makeSession(def);  // def.app is o.input.app_name
  const std::vector<live::KeyEvent> keys = live::readKeyEvents(o.path);
  Monitor monitor(o.input.frames_path, false, o.input.maxOutputBytes());
  for (const auto& f : r.frames) monitor.onFrame(f);
  monitor.finish();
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
  Monitor monitor(o.input.frames_path, !o.input.quiet, o.input.maxOutputBytes());
  for (const auto& f : r.frames) monitor.onFrame(f);
  monitor.finish();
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
  app.add_option("--max-duration", o->max_duration_s,
                 "longest session (s) replayed through cloth or teleop; a later time tag is an error")
      ->check(CLI::Range(0.001, 1e9))
      ->capture_default_str();
  o->app = &app;
  return [o] { return runReplay(*o); };
}

}  // namespace sticky::app
