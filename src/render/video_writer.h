// Encodes RGB frames to an H.264 MP4 by piping raw video into FFmpeg (Debian's
// ffmpeg, libx264, yuv420p so every player opens it).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace sticky::render {

struct VideoSettings {
  int width = 1280;
  int height = 720;
  int fps = 30;
  int crf = 20;                       // x264 quality (lower is better, 18..28 sensible)
  std::string preset = "veryfast";    // x264 speed/size trade-off
};

class VideoWriter {
 public:
  // Starts ffmpeg writing `path`. Throws std::runtime_error if it cannot start.
  VideoWriter(const std::string& path, const VideoSettings& s);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame, top row first, width·height·3 bytes.
  void write(const std::uint8_t* rgb);
  // Finishes the file; throws std::runtime_error if ffmpeg failed.
  void close();
  int frames() const { return frames_; }

 private:
  std::FILE* pipe_ = nullptr;
  std::string path_;
  VideoSettings settings_;
  int frames_ = 0;
};

}  // namespace sticky::render
