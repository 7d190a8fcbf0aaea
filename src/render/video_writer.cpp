#include "render/video_writer.h"

#include <stdexcept>

namespace sticky::render {

namespace {
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

VideoWriter::VideoWriter(const std::string& path, const VideoSettings& s) : path_(path), settings_(s) {
  if (s.width % 2 || s.height % 2) throw std::invalid_argument("video width and height must be even (yuv420p)");
  if (s.fps < 1 || s.fps > 240) throw std::invalid_argument("video fps must be in 1..240");
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                          std::to_string(s.width) + "x" + std::to_string(s.height) + " -r " +
                          std::to_string(s.fps) + " -i - -c:v libx264 -preset " + s.preset +
                          " -crf " + std::to_string(s.crf) +
                          " -pix_fmt yuv420p -movflags +faststart " + shellQuote(path);
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error("cannot start ffmpeg for " + path);
}

VideoWriter::~VideoWriter() {
  if (pipe_) pclose(pipe_);
}

void VideoWriter::write(const std::uint8_t* rgb) {
  if (!pipe_) throw std::runtime_error("video " + path_ + " is closed");
  const size_t n = static_cast<size_t>(settings_.width) * static_cast<size_t>(settings_.height) * 3;
  if (std::fwrite(rgb, 1, n, pipe_) != n) throw std::runtime_error("ffmpeg stopped writing " + path_);
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) return;
  const int rc = pclose(pipe_);
  pipe_ = nullptr;
  if (rc != 0) throw std::runtime_error("ffmpeg failed writing " + path_);
}

}  // namespace sticky::render
