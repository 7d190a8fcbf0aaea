// The default demo. Until scenarios exist it replays the bundled touch recording
// (a two-finger pinch and a tilt, recorded from a TUIO sender) and prints its frames.
#include <cstdio>

#include "app/commands.h"
#include "app/monitor.h"
#include "touch/tuio/replay.h"

#ifndef STICKY_SOURCE_DIR
#define STICKY_SOURCE_DIR "."
#endif

namespace sticky::app {

int runDefaultDemo() {
  const std::string path = std::string(STICKY_SOURCE_DIR) + "/scenarios/recordings/demo_pinch.osc";
  std::printf("sticky demo: replaying %s (scenarios and video are not built yet)\n", path.c_str());
  const touch::tuio::ReplayResult r = touch::tuio::replayFile(path, {});
  Monitor monitor("", true);
  for (const auto& f : r.frames) monitor.onFrame(f);
  monitor.flush();
  std::printf("sticky demo: %zu frames over %.2f s; %s\n", r.frames.size(), r.end_s,
              r.stats.summary().c_str());
  return 0;
}

}  // namespace sticky::app
