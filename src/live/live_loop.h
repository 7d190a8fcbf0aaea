// The live loop: one thread that polls the window (never waits), sends the mouse's
// touches to the receiver over loopback, takes the receiver's frames (never waits on
// the network), steps the scene at its fixed rate from a wall-clock accumulator, and
// renders the newest state when a step or an input changed it. Rendering is what is
// slow (OSMesa): a slow frame only means fewer frames shown; the steps catch up on
// the next pass, so simulated time keeps pace with the clock. Only if the loop falls
// more than max_lag_s behind (a stall) is the backlog dropped, and counted.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "live/live_scene.h"
#include "touch/tilt.h"
#include "touch/tuio/tuio_receiver.h"

namespace sticky::live {

struct LoopSettings {
  int width = 1280, height = 720;  // window and video size, px
  bool shadows = true;             // MuJoCo shadow pass (llvmpipe: a large part of a frame)
  double duration_s = 0;           // stop after this long (0 = until closed or interrupted)
  bool window = true;              // open a window when a display exists
  std::string video_path;          // record what the window shows (also headless)
  int video_fps = 30;              // video frames per second of wall (= simulated) time
  double max_lag_s = 0.25;         // accumulator cap: a larger backlog of steps is dropped
  double max_display_fps = 60;     // never render faster than this
  std::string stats_path;          // JSON summary at the end (rates, latency)
  std::string info_path;           // JSON: window size and the pad corners' pixels (rewritten on change)
  touch::TiltSettings tilt;        // the receiver's: the mouse's stand-in tilt is sent to match
};

// What a session measured.
struct LoopStats {
  bool windowed = false;
  double wall_s = 0;                   // session length
  double sim_s = 0;                    // simulated time at the end
  std::uint64_t steps = 0;             // fixed steps taken
  std::uint64_t steps_dropped = 0;     // steps skipped because the loop fell behind max_lag_s
  std::uint64_t frames_rendered = 0;
  std::uint64_t frames_presented = 0;  // shown in the window
  std::uint64_t video_frames = 0;
  std::uint64_t touch_frames = 0;      // frames taken from the receiver
  double render_ms_mean = 0;           // render + read back, per frame
  double present_ms_mean = 0;          // XPutImage + XSync, per frame
  // Input-to-photon: from a frame's arrival on the socket (the receiver's clock) to
  // the end of the first present after a step that followed its ingestion, ms.
  std::vector<double> latency_ms;
  double presentFps() const { return wall_s > 0 ? static_cast<double>(frames_presented) / wall_s : 0; }
  double latencyQuantile(double q) const;  // NaN when there is none
  std::string summary() const;             // one line for the end of a session
};

// Runs the session until the duration passes, the window is closed (or q / Esc), or
// `stop` becomes true. on_frame sees every frame taken (the --frames writer).
// Throws std::runtime_error if the renderer or the video cannot start.
LoopStats runLiveLoop(LiveScene& scene, touch::tuio::TuioReceiver& rx, const LoopSettings& s,
                      const std::function<void(const touch::TouchFrame&)>& on_frame,
                      const std::atomic<bool>& stop);

// The window's help block: every key of the scene and what it does.
std::vector<std::pair<std::string, std::string>> helpLines(const LiveScene& scene);

}  // namespace sticky::live
