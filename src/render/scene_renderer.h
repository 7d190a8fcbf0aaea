// Draws a MuJoCo scene with MuJoCo's own renderer into its offscreen framebuffer,
// adds the overlay (touch disks, region outlines and target markers as MuJoCo decor
// geoms; meshes as lit two-sided triangles in the same camera; text), and reads
// the pixels back. Needs a current GL context (OffscreenContext or a window's).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/overlay.h"

namespace sticky::render {

struct CameraDef {
  Vec3 lookat{0, 0, 0};      // world point the camera looks at
  double distance = 2.0;     // metres from lookat
  double azimuth_deg = 90;   // MuJoCo's free-camera angles
  double elevation_deg = -45;
};

struct RendererSettings {
  int width = 1280;
  int height = 720;
  int max_geoms = 6000;      // mjvScene capacity, including overlay decor
  bool shadows = true;
  bool reflections = false;  // floor reflections cost a second pass on llvmpipe
  // The model's multisampling (vis.quality.offsamples, MuJoCo's default 4) or none.
  // On llvmpipe 4x costs 3.6x a 1280x720 frame without shadows (27 vs 7.5 ms).
  bool multisample = true;
};

class SceneRenderer {
 public:
  // Renders model `m` (which must outlive the renderer; it is never written) at the
  // settings' frame size. Throws std::invalid_argument for a size outside 16..8192,
  // std::runtime_error without an offscreen framebuffer.
  SceneRenderer(const mjModel* m, const RendererSettings& s);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  void setCamera(const CameraDef& c);
  // Renders state `d` of the model with the overlay.
  void render(const mjData* d, const Overlay& overlay);
  // The last frame as RGB bytes, top row first (width·height·3).
  void readRgb(std::vector<std::uint8_t>& rgb) const;
  // Projects a world point to pixel coordinates (x right, y down) with the camera
  // of the last render; false if behind the camera.
  bool project(const Vec3& p, double& x_px, double& y_px) const;
  // Text: the width of s in the normal font (px); how many lines a column of the text
  // block holds in this frame; and where pages of (name, value) lines start, each page
  // as many columns as fit the frame's width, each column textRows() - reserve lines
  // (starts[0] = 0; page p is lines [starts[p], starts[p + 1] or the end)).
  int textWidth(const std::string& s) const;
  size_t textRows() const;
  std::vector<size_t> textPages(const std::vector<std::pair<std::string, std::string>>& lines, size_t reserve = 0) const;
  int width() const { return settings_.width; }
  int height() const { return settings_.height; }

 private:
  void addDecor(const Overlay& overlay);
  // The overlay's text block at the top left, in as many columns as its lines need.
  void drawText(const Overlay& overlay, const mjrRect& viewport);
  int textPitch() const;                      // px between text lines
  int columnWidth(const std::vector<std::pair<std::string, std::string>>& lines, size_t from, size_t to) const;
  void drawMeshes(const Overlay& overlay);

  const mjModel* model_;
  RendererSettings settings_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  mjvGLCamera gl_camera_{};  // the averaged eye camera of the last render
  std::vector<float> normals_;  // scratch for mesh vertex normals
};

}  // namespace sticky::render
