#include "scenario/video_out.h"

namespace sticky::scenario {

namespace {
render::RendererSettings rendererSettings(const RunOptions& opt) {
  render::RendererSettings rs;
  rs.width = opt.width;
  rs.height = opt.height;
  rs.shadows = opt.shadows;
  return rs;
}
render::VideoSettings videoSettings(const RunOptions& opt) {
  render::VideoSettings vs;
  vs.width = opt.width;
  vs.height = opt.height;
  vs.fps = opt.fps;
  return vs;
}
}  // namespace

VideoOut::VideoOut(const mjModel* m, const RunOptions& opt, const render::CameraDef& camera)
    : gl_(64, 64),
      renderer_(m, rendererSettings(opt)),
      writer_(opt.video_path, videoSettings(opt)),
      period_s_(1.0 / opt.fps) {
  renderer_.setCamera(camera);
}

void VideoOut::frame(const mjData* d, const render::Overlay& overlay) {
  renderer_.render(d, overlay);
  renderer_.readRgb(rgb_);
  writer_.write(rgb_.data());
  next_t_s_ += period_s_;
}

void VideoOut::hold(const mjData* d, const render::Overlay& overlay, double seconds) {
  const int n = static_cast<int>(seconds / period_s_ + 0.5);
  for (int i = 0; i < n; ++i) frame(d, overlay);
}

int VideoOut::close() {
  writer_.close();
  return writer_.frames();
}

}  // namespace sticky::scenario
