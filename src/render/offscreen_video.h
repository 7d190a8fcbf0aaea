// A video drawn offscreen: an OSMesa context, MuJoCo's renderer with our overlay, an
// FFmpeg writer, and the video clock (one frame every 1/fps simulated seconds, the
// first at t = 0). The scenario runner and headless replay both write through it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/offscreen_context.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace sticky::render {

class OffscreenVideo {
 public:
  // Starts the video `path` of model `m` (never written; must outlive this or the
  // next setModel) at rs's size, at fps frames per simulated second, seen from
  // `camera`. Throws std::runtime_error if the GL context or FFmpeg cannot start.
  OffscreenVideo(const std::string& path, const mjModel* m, const RendererSettings& rs, int fps,
                 const CameraDef& camera);
  // Draws model m from now on (a reset that made a new model); nothing if it is the same.
  void setModel(const mjModel* m);
  void setCamera(const CameraDef& camera);
  // True when a frame is due at simulated time t_s.
  bool due(double t_s) const { return t_s >= next_t_s_ - 1e-9; }
  // Renders state d with the overlay, encodes it and advances the clock.
  void frame(const mjData* d, const Overlay& overlay);
  // Holds state d under `overlay` for `seconds` of frames (a closing verdict).
  void hold(const mjData* d, const Overlay& overlay, double seconds);
  // Finishes the file; returns the number of frames written.
  int close();

 private:
  OffscreenContext gl_;  // first: the renderer's GL objects live in it
  RendererSettings settings_;
  const mjModel* model_;
  CameraDef camera_;
  std::unique_ptr<SceneRenderer> renderer_;
  VideoWriter writer_;
  double period_s_;
  double next_t_s_ = 0;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace sticky::render
