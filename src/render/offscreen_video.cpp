#include "render/offscreen_video.h"

namespace sticky::render {

namespace {
VideoSettings videoSettings(const RendererSettings& rs, int fps) {
  VideoSettings vs;
  vs.width = rs.width;
  vs.height = rs.height;
  vs.fps = fps;
  return vs;
}
}  // namespace

OffscreenVideo::OffscreenVideo(const std::string& path, const mjModel* m, const RendererSettings& rs, int fps,
                               const CameraDef& camera)
    : gl_(64, 64),
      settings_(rs),
      model_(m),
      camera_(camera),
      renderer_(std::make_unique<SceneRenderer>(m, rs)),
      writer_(path, videoSettings(rs, fps)),
      period_s_(1.0 / fps) {
  renderer_->setCamera(camera);
}

void OffscreenVideo::setModel(const mjModel* m) {
  if (m == model_) return;
  renderer_.reset();  // its GL objects go before the new renderer's are made
  renderer_ = std::make_unique<SceneRenderer>(m, settings_);
  renderer_->setCamera(camera_);
  model_ = m;
}

void OffscreenVideo::setCamera(const CameraDef& camera) {
  camera_ = camera;
  renderer_->setCamera(camera);
}

void OffscreenVideo::frame(const mjData* d, const Overlay& overlay) {
  renderer_->render(d, overlay);
  renderer_->readRgb(rgb_);
  writer_.write(rgb_.data());
  next_t_s_ += period_s_;
}

void OffscreenVideo::hold(const mjData* d, const Overlay& overlay, double seconds) {
  const int n = static_cast<int>(seconds / period_s_ + 0.5);
  for (int i = 0; i < n; ++i) frame(d, overlay);
}

int OffscreenVideo::close() {
  writer_.close();
  return writer_.frames();
}

}  // namespace sticky::render
