// Replays a recorded session headless through a session (session/session.h) at its fixed rate:
// before the step at time t, every hot-key and touch frame up to t (keys first on a
// tie), and a video frame whenever one is due. Deterministic: no clock, no threads.
#pragma once

#include <string>
#include <vector>

#include "live/key_log.h"
#include "session/session.h"
#include "touch/tuio/replay.h"

namespace sticky::live {

struct ReplayVideoSettings {
  std::string video_path;  // empty: simulate only
  int width = 1280, height = 720;
  int fps = 30;
  bool shadows = true;
};

struct ReplayVideoResult {
  long steps = 0;
  int video_frames = 0;
  double sim_s = 0;
};

// Runs until the recording's end. Throws std::runtime_error if the video cannot start.
ReplayVideoResult replayScene(session::Session& scene, const touch::tuio::ReplayResult& rec,
                              const std::vector<KeyEvent>& keys, const ReplayVideoSettings& s);

}  // namespace sticky::live
