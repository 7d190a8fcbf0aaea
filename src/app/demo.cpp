// The default demo: a pick-and-place scenario (the pill bottle: two-finger pinch,
// tilt to lift, carry, set down; 19 of seeds 0..19 succeed) rendered to out/demo.mp4.
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "scenario/run.h"
#include "scenario/scenario_file.h"

#ifndef STICKY_SOURCE_DIR
#define STICKY_SOURCE_DIR "."
#endif

namespace sticky::app {

int runDefaultDemo() {
  const std::string path = std::string(STICKY_SOURCE_DIR) + "/scenarios/teleop/pick_place_pill_bottle.yaml";
  std::filesystem::create_directories("out");
  scenario::RunOptions opt;
  opt.video_path = "out/demo.mp4";
  std::printf("sticky demo: %s -> %s\n", path.c_str(), opt.video_path.c_str());
  std::fflush(stdout);
  const scenario::RunResult r = scenario::runScenario(scenario::loadScenario(path), opt);
  std::printf("%s\n", scenario::verdictLine(r).c_str());
  std::printf("sticky demo: wrote %s (%d frames); try `tools/sticky run --help`\n", opt.video_path.c_str(),
              r.video_frames);
  return r.success ? 0 : 1;
}

}  // namespace sticky::app
