// A run's offscreen video: an OSMesa context, MuJoCo's renderer over the run's model,
// an FFmpeg writer, and the video clock (one frame every 1/fps simulated seconds,
// the first at t = 0). Used by the scenario runner (session/run.h).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/offscreen_context.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "scenario/run_options.h"

namespace sticky::scenario {

class VideoOut {
 public:
  // Starts the video opt.video_path of `m` (never written; must outlive this) seen
  // from `camera`. Throws std::runtime_error if the GL context or FFmpeg cannot start.
  VideoOut(const mjModel* m, const RunOptions& opt, const render::CameraDef& camera);
  // True when a frame is due at simulated time t_s.
  bool due(double t_s) const { return t_s >= next_t_s_ - 1e-9; }
  // Renders state d with the overlay, encodes it and advances the clock.
  void frame(const mjData* d, const render::Overlay& overlay);
  // Holds state d under `overlay` for `seconds` of frames (the closing verdict).
  void hold(const mjData* d, const render::Overlay& overlay, double seconds);
  // Finishes the file; returns the number of frames written.
  int close();

 private:
  render::OffscreenContext gl_;  // first: the renderer's GL objects live in it
  render::SceneRenderer renderer_;
  render::VideoWriter writer_;
  double period_s_;
  double next_t_s_ = 0;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace sticky::scenario
