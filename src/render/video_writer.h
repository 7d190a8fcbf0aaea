// Encodes RGB frames to an H.264 MP4 by piping raw video into FFmpeg (Debian's
// ffmpeg, libx264, yuv420p so every player opens it). FFmpeg is started with
// posix_spawnp (no shell: the path is one argument, given as "file:PATH" so a name
// starting with '-' or holding "://" is still a plain file). SIGPIPE is ignored, so
// an encoder that dies (a full disk, a bad path) is an error we report, not a signal
// that kills sticky.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace sticky::render {

struct VideoSettings {
  int width = 1280;
  int height = 720;
  int fps = 30;
  int crf = 20;                       // x264 quality (lower is better, 18..28 sensible)
  std::string preset = "veryfast";    // x264 speed/size trade-off
  // Frames carry their own times (writeAt): a variable-frame-rate video whose frames
  // show at those times (piped to ffmpeg as Matroska, mkv_frames.h; `fps` unused).
  // Otherwise frame k shows at k / fps (write).
  bool timestamped = false;
};

// Checks before anything runs that a video can be written at `path` (its folder
// exists and is writable, it is not a folder). Throws sticky::InputError naming
// `option` (e.g. "--video") otherwise.
void checkVideoPath(const std::string& path, const std::string& option = "--video");

class VideoWriter {
 public:
  // Starts ffmpeg writing `path`. Throws std::runtime_error if it cannot start.
  VideoWriter(const std::string& path, const VideoSettings& s);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame, top row first, width·height·3 bytes. Throws std::runtime_error
  // (with ffmpeg's exit status) if ffmpeg has stopped reading.
  void write(const std::uint8_t* rgb);
  // One frame shown from t_s (seconds from the video's start, rounded to 1 ms; a
  // time not after the previous frame's is moved 1 ms after it). Timestamped only.
  void writeAt(const std::uint8_t* rgb, double t_s);
  // Finishes the file; throws std::runtime_error if ffmpeg failed.
  void close();
  int frames() const { return frames_; }

 private:
  // Waits for ffmpeg; returns its status as text ("" when it exited 0).
  std::string reap();
  void writeBytes(const std::uint8_t* p, size_t n);

  int fd_ = -1;     // the write end of ffmpeg's stdin
  pid_t pid_ = -1;  // ffmpeg
  std::string path_;
  VideoSettings settings_;
  int frames_ = 0;
  long long last_ms_ = -1;  // writeAt: the previous frame's time
};

}  // namespace sticky::render
