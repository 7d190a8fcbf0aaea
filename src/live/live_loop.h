// The live session: two threads.
//  - The physics thread (sim_thread.h) steps the scene at its fixed rate against the
//    wall clock, with every touch frame and hot-key action applied in time order
//    before the step that follows it, and after the steps that were due copies what
//    drawing needs (draw_state.h). Drawing never holds it up.
//  - This (main) thread polls the window (never waits on it), sends the mouse's
//    touches to the receiver over loopback, posts hot-keys to the physics thread,
//    and draws the newest copied state, with the window's own view (orbit, pan,
//    zoom: view_camera.h), at a quality stepped down when drawing is too slow
//    (quality.h). The live --video gets each shown (or, headless, rendered) frame
//    once, at the time it was shown: a variable-frame-rate file.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "live/bounded_samples.h"
#include "session/session.h"
#include "touch/tilt.h"
#include "touch/tuio/tuio_receiver.h"

namespace sticky::live {

struct LoopSettings {
  int width = 1280, height = 720;  // window and video size, px
  bool shadows = true;             // MuJoCo shadow pass (llvmpipe: a large part of a frame)
  // MuJoCo's 4x multisampling. Off by default in the window: on llvmpipe it costs 3.6x
  // a frame without shadows, which is latency (videos of `run` and `replay` keep it).
  bool multisample = false;
  double duration_s = 0;           // stop after this long (0 = until closed or interrupted)
  bool window = true;              // open a window when a display exists
  std::string video_path;          // record what the window shows (also headless)
  int video_fps = 30;              // the video's highest frame rate (frames closer than 1/fps are not written)
  double max_lag_s = 0.25;         // physics backlog beyond this (a stall) is dropped
  double max_display_fps = 60;     // never render faster than this
  double min_fps = 20;             // quality steps down below this drawing rate (0: never)
  double max_latency_ms = 60;      // ... and above this predicted touch-to-picture latency (0: not judged)
  std::string stats_path;          // JSON summary at the end (rates, latency, quality)
  std::string info_path;           // JSON: window size and the pad corners' pixels (rewritten on change)
  std::string screenshot_dir = ".";  // where Ctrl+P writes PNG files
  touch::TiltSettings tilt;        // the receiver's: the mouse's stand-in tilt is sent to match
};

// What a session measured.
struct LoopStats {
  bool windowed = false;
  double wall_s = 0;                   // session length
  double sim_s = 0;                    // simulated time at the end
  double dt_s = 0;                     // the scene's fixed step
  std::uint64_t steps = 0;             // fixed steps taken
  std::uint64_t steps_dropped = 0;     // steps skipped because the physics thread stalled past max_lag_s
  std::uint64_t frames_rendered = 0;
  std::uint64_t frames_presented = 0;  // shown in the window
  std::uint64_t video_frames = 0;
  std::uint64_t touch_frames = 0;      // frames taken from the receiver
  std::uint64_t actions = 0;           // hot-key actions applied by the physics thread
  double render_ms_mean = 0;           // render + read back (+ scale up), per frame
  double present_ms_mean = 0;          // XPutImage + XSync, per frame
  double capture_ms_mean = 0;          // copying the state for drawing, per copy (physics thread)
  // Input-to-photon: from a frame's arrival on the socket (the receiver's clock) to
  // the end of the first present of a state stepped after its ingestion, ms.
  // Bounded (bounded_samples.h): every sample up to its cap, then a thinned subsample.
  BoundedSamples<double> latency_ms{kLatencySamples};
  BoundedSamples<double> latency_wait_ms{kLatencySamples};  // of each latency sample: arrival -> the start of its render, ms
  bool shared_memory = false;          // frames went up through MIT-SHM
  BoundedSamples<float> lateness_ms{kLatenessSamples};  // per step: its start after its due time, ms
  struct QualityChange {
    double t_s;                        // session time of the change
    int level;
    double fps_before;                 // the drawing rate that led to it
  };
  std::vector<QualityChange> quality_changes;
  int quality_level = 0;               // at the end (quality.h)
  bool multisample = false;         // drawn with 4x multisampling (--multisample)
  std::vector<std::string> screenshots;  // PNG files written
  double presentFps() const { return wall_s > 0 ? static_cast<double>(frames_presented) / wall_s : 0; }
  // Steps taken x dt over wall time: 1 when physics kept pace with the clock.
  int width = 0, height = 0;           // the picture's size at the end (0: --size)
  double physics_wall_s = 0;           // the physics thread's run (its clock starts the step grid)
  // Steps taken over steps due: one at the grid's start and one every dt_s of the
  // physics thread's run (1 when it kept pace; dropped steps are due, not taken).
  double realTimeFactor() const {
    if (!(physics_wall_s > 0) || !(dt_s > 0)) return 0;
    return static_cast<double>(steps) / (std::floor(physics_wall_s / dt_s + 1e-9) + 1);
  }
  double latencyQuantile(double q) const;   // NaN when there is none
  double latenessQuantile(double q) const;  // NaN when there is none
  std::string summary() const;              // one line for the end of a session
  void writeJson(const std::string& path, const LoopSettings& s) const;  // --stats
};

// Runs the session until the duration passes, the window is closed (or q / Esc), or
// `stop` becomes true. on_frame sees every frame taken (the --frames writer), on the
// physics thread. Throws std::runtime_error if the renderer or the video cannot
// start, or the physics thread failed.
LoopStats runLiveLoop(session::Session& scene, touch::tuio::TuioReceiver& rx, const LoopSettings& s,
                      const std::function<void(const touch::TouchFrame&)>& on_frame,
                      const std::atomic<bool>& stop);

// The window's help block: every key of the scene and of the window and what it does.
std::vector<std::pair<std::string, std::string>> helpLines(const std::vector<session::KeyBinding>& scene_keys);

}  // namespace sticky::live
