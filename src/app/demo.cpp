// The default demo: a pick-and-place scenario (the pill bottle: two-finger pinch,
// tilt to lift, carry, set down; 19 of seeds 0..19 succeed) rendered to out/demo.mp4.
// It says what it runs, shows progress (a bar on a terminal, lines elsewhere) and
// where the video went.
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "data/data_dir.h"
#include "session/run.h"
#include "scenario/scenario_file.h"

namespace sticky::app {

int runDefaultDemo() {
  const std::string path = dataPath("scenarios/teleop/pick_place_pill_bottle.yaml");
  std::filesystem::create_directories("out");
  scenario::RunOptions opt;
  opt.video_path = "out/demo.mp4";
  opt.progress = isatty(STDERR_FILENO) ? scenario::ProgressMode::bar : scenario::ProgressMode::lines;
  const scenario::ScenarioDef def = scenario::loadScenario(path);
  std::printf("sticky demo: the Shadow Hand on the SDA10 arm, teleoperated by a scripted operator's touches.\n"
              "  scenario %s (%s)\n  %s\n  %.1f s simulated, rendered %dx%d at %d fps to %s"
              " (software rendering: progress below)\n",
              def.name.c_str(), path.c_str(), def.description.c_str(), def.time_limit_s, opt.width, opt.height,
              opt.fps, opt.video_path.c_str());
  std::fflush(stdout);
  const scenario::RunResult r = session::runScenario(def, opt);
  std::printf("%s\n", scenario::verdictLine(r).c_str());
  std::printf("sticky demo: wrote %s (%d frames). Next: `sticky run --help`, docs/cli.md, docs/scenarios.md\n",
              opt.video_path.c_str(), r.video_frames);
  return r.success ? 0 : 1;
}

}  // namespace sticky::app
