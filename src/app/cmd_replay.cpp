// `sticky replay FILE.osc`: a recorded session through the same input path.
#include <cstdio>

#include "app/commands.h"
#include "app/input_options.h"
#include "app/monitor.h"
#include "touch/tuio/replay.h"

namespace sticky::app {

namespace {

struct ReplayOptions {
  InputOptions input;
  std::string path;
};

int runReplay(const ReplayOptions& o) {
  if (o.input.app_name != "monitor") {
    std::fprintf(stderr, "sticky replay: --app %s is not available yet (use --app monitor)\n",
                 o.input.app_name.c_str());
    return 2;
  }
  if (!o.input.video_path.empty()) {
    std::fprintf(stderr, "sticky replay: --video is not available yet\n");
    return 2;
  }
  const touch::tuio::ReplayResult r = touch::tuio::replayFile(o.path, o.input.tuio);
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
  addInputOptions(app, o->input);
  return [o] { return runReplay(*o); };
}

}  // namespace sticky::app
