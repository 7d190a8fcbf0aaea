#include "render/video_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "render/mkv_frames.h"
#include "touch/input_error.h"
#include "touch/text.h"

extern char** environ;

namespace sticky::render {

namespace {

// The path without a leading "file:" (which ffmpeg is given in any case).
std::string plainPath(const std::string& path) { return path.rfind("file:", 0) == 0 ? path.substr(5) : path; }

// The container: from the extension for the ones libx264 output suits, else MP4
// (a name without one, such as a device, still gets a format).
std::string muxerFor(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "mkv") return "matroska";
  if (ext == "mov") return "mov";
  if (ext == "avi") return "avi";
  return "mp4";
}

}  // namespace

void checkVideoPath(const std::string& path, const std::string& option) {
  const std::string p = plainPath(path);
  const std::string shown = "'" + text::printable(path, 120) + "'";
  if (p.empty()) throw InputError("", 0, option, "empty path");
  const auto slash = p.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : p.substr(0, slash));
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw InputError("", 0, option, shown + ": folder '" + text::printable(dir, 120) + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0 && ::access(p.c_str(), W_OK) != 0)
    throw InputError("", 0, option, shown + ": folder '" + text::printable(dir, 120) + "' is not writable");
  if (::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw InputError("", 0, option, shown + " is a folder");
}

VideoWriter::VideoWriter(const std::string& path, const VideoSettings& s) : path_(path), settings_(s) {
  if (s.width % 2 || s.height % 2) throw std::invalid_argument("video width and height must be even (yuv420p)");
  if (s.fps < 1 || s.fps > 240) throw std::invalid_argument("video fps must be in 1..240");
  // A write to a pipe whose reader died must fail with EPIPE, not kill the process.
  std::signal(SIGPIPE, SIG_IGN);
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-loglevel", "error", "-y"};
  const std::vector<std::string> input =
      // Timestamped: the encoder keeps the input's 1 ms time base (-enc_time_base -1);
      // by default it takes one from a guessed frame rate (~1/120 s here), and two
      // frames closer than that came out with the same time.
      s.timestamped ? std::vector<std::string>{"-f", "matroska", "-i", "pipe:0", "-fps_mode", "passthrough",
                                               "-enc_time_base", "-1"}
                    : std::vector<std::string>{"-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
                                               std::to_string(s.width) + "x" + std::to_string(s.height), "-r",
                                               std::to_string(s.fps), "-i", "pipe:0"};
  args.insert(args.end(), input.begin(), input.end());
  for (const std::string& a : {std::string("-c:v"), std::string("libx264"), std::string("-preset"), s.preset,
                               std::string("-crf"), std::to_string(s.crf), std::string("-pix_fmt"),
                               std::string("yuv420p"), std::string("-movflags"), std::string("+faststart"),
                               std::string("-f"), muxerFor(path), "file:" + plainPath(path)})
    args.push_back(a);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], STDIN_FILENO);  // dup2 clears CLOEXEC
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t dflt;
  sigemptyset(&dflt);
  sigaddset(&dflt, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &dflt);  // ffmpeg gets the default SIGPIPE back
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  const int rc = posix_spawnp(&pid_, "ffmpeg", &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw std::runtime_error("cannot start ffmpeg for " + path + ": " + std::strerror(rc));
  }
  fd_ = fds[1];
  if (s.timestamped) {
    const std::string h = mkv::header(s.width, s.height);
    writeBytes(reinterpret_cast<const std::uint8_t*>(h.data()), h.size());
  }
}

VideoWriter::~VideoWriter() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  reap();
}

std::string VideoWriter::reap() {
  if (pid_ < 0) return "";
  int status = 0;
  pid_t r;
  do r = ::waitpid(pid_, &status, 0);
  while (r < 0 && errno == EINTR);
  pid_ = -1;
  if (r < 0) return std::string("waitpid: ") + std::strerror(errno);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status)) return "ffmpeg exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
  return "ffmpeg ended abnormally";
}

void VideoWriter::write(const std::uint8_t* rgb) {
  if (settings_.timestamped) throw std::logic_error("VideoWriter::write on a timestamped video (use writeAt)");
  writeBytes(rgb, static_cast<size_t>(settings_.width) * static_cast<size_t>(settings_.height) * 3);
  ++frames_;
}

void VideoWriter::writeAt(const std::uint8_t* rgb, double t_s) {
  if (!settings_.timestamped) throw std::logic_error("VideoWriter::writeAt on a fixed-rate video (use write)");
  const size_t n = static_cast<size_t>(settings_.width) * static_cast<size_t>(settings_.height) * 3;
  long long t_ms = std::isfinite(t_s) ? std::llround(t_s * 1000) : 0;
  if (t_ms <= last_ms_) t_ms = last_ms_ + 1;
  last_ms_ = t_ms;
  const std::string prefix = mkv::framePrefix(t_ms, n);
  writeBytes(reinterpret_cast<const std::uint8_t*>(prefix.data()), prefix.size());
  writeBytes(rgb, n);
  ++frames_;
}

void VideoWriter::writeBytes(const std::uint8_t* rgb, size_t left) {
  if (fd_ < 0) throw std::runtime_error("video " + path_ + " is closed");
  while (left > 0) {
    const ssize_t n = ::write(fd_, rgb, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      const std::string status = reap();
      throw std::runtime_error("ffmpeg stopped writing " + path_ + " (" + (status.empty() ? why : status) + ")");
    }
    rgb += n;
    left -= static_cast<size_t>(n);
  }
}

void VideoWriter::close() {
  if (fd_ < 0 && pid_ < 0) return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  const std::string status = reap();
  if (!status.empty()) throw std::runtime_error("ffmpeg failed writing " + path_ + " (" + status + ")");
}

}  // namespace sticky::render
