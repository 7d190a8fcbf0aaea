// Helpers for tests of live windows: a private Xvfb on a free display number, a
// child process (sticky) with DISPLAY set, window captures with xwd (a real capture of
// the X server's pixels, parsed here), and synthetic mouse and keys with xdotool.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace sticky::test {

inline bool fileExists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

inline bool onPath(const std::string& exe) {
  std::stringstream ss(std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
  for (std::string d; std::getline(ss, d, ':');)
    if (!d.empty() && ::access((d + "/" + exe).c_str(), X_OK) == 0) return true;
  return false;
}

// A child process; killed (SIGTERM, then SIGKILL) if still running at destruction.
class Child {
 public:
  // argv[0] is looked up on PATH. extra_env entries ("K=V") are added to the environment.
  Child(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env = {},
        const std::string& stderr_path = "") {
    std::vector<std::string> env_s;
    for (char** e = environ; *e; ++e) {
      bool replaced = false;
      for (const auto& x : extra_env)
        if (std::string(*e).rfind(x.substr(0, x.find('=') + 1), 0) == 0) replaced = true;
      if (!replaced) env_s.emplace_back(*e);
    }
    for (const auto& x : extra_env) env_s.push_back(x);
    std::vector<char*> av, ev;
    for (const auto& a : argv) av.push_back(const_cast<char*>(a.c_str()));
    av.push_back(nullptr);
    for (const auto& e : env_s) ev.push_back(const_cast<char*>(e.c_str()));
    ev.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, stderr_path.empty() ? "/dev/null" : stderr_path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawnp(&pid_, av[0], &fa, nullptr, av.data(), ev.data()) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
    if (pid_ < 0) throw std::runtime_error("cannot start " + argv[0]);
  }
  ~Child() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGTERM);
      for (int i = 0; i < 100 && !poll(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!done_) ::kill(pid_, SIGKILL), wait();
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool poll() {  // true once exited
    if (done_) return true;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) done_ = true, status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
    return done_;
  }
  int wait() {
    if (!done_) {
      int st = 0;
      ::waitpid(pid_, &st, 0);
      done_ = true;
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
    }
    return status_;
  }
  // Waits up to timeout_s for exit; returns the exit status or -1 if still running.
  int waitFor(double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!poll() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return done_ ? status_ : -1;
  }
  pid_t pid() const { return pid_; }
  // SIGTERM (sticky ends its session cleanly) and wait up to timeout_s.
  int terminate(double timeout_s = 5) {
    if (!done_) ::kill(pid_, SIGTERM);
    return waitFor(timeout_s);
  }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
  int status_ = -1;
};

// Runs a command to completion; returns its exit status.
inline int runCommand(const std::vector<std::string>& argv, const std::vector<std::string>& env = {}) {
  Child c(argv, env);
  return c.wait();
}

// A private X server: Xvfb on the first display number from 50 with no lock file.
class Xvfb {
 public:
  static bool available() { return onPath("Xvfb"); }
  Xvfb(int width = 1280, int height = 720) {
    for (int n = 50 + static_cast<int>(::getpid() % 100); n < 400; ++n) {
      if (fileExists("/tmp/.X" + std::to_string(n) + "-lock") || fileExists("/tmp/.X11-unix/X" + std::to_string(n)))
        continue;
      display_ = ":" + std::to_string(n);
      server_ = std::make_unique<Child>(std::vector<std::string>{"Xvfb", display_, "-screen", "0",
                                                                 std::to_string(width) + "x" + std::to_string(height) + "x24",
                                                                 "-nolisten", "tcp"});
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (std::chrono::steady_clock::now() < until && !server_->poll()) {
        if (fileExists("/tmp/.X11-unix/X" + std::to_string(n))) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      server_.reset();  // lost a race for this number: try the next
    }
    throw std::runtime_error("cannot start Xvfb");
  }
  const std::string& display() const { return display_; }
  std::string env() const { return "DISPLAY=" + display_; }

 private:
  std::string display_;
  std::unique_ptr<Child> server_;
};

// An RGB image, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::array<int, 3> at(int x, int y) const {
    const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// Captures the window named `name` with xwd and parses the XWD (ZPixmap, 32 bits per
// pixel, TrueColor) file.
inline Image captureWindow(const Xvfb& x, const std::string& name, const std::string& tmp_path) {
  const std::string cmd = "xwd -display " + x.display() + " -name '" + name + "' -silent > " + tmp_path;
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("xwd failed");
  std::ifstream in(tmp_path, std::ios::binary);
  std::vector<std::uint8_t> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto be32 = [&](size_t k) {
    return (std::uint32_t{d[4 * k]} << 24) | (std::uint32_t{d[4 * k + 1]} << 16) | (std::uint32_t{d[4 * k + 2]} << 8) |
           std::uint32_t{d[4 * k + 3]};
  };
  if (d.size() < 100) throw std::runtime_error("xwd: short file");
  const std::uint32_t header = be32(0), format = be32(2), w = be32(4), h = be32(5), order = be32(7), bpp = be32(11),
                      bpl = be32(12), ncolors = be32(19);
  if (format != 2 || bpp != 32) throw std::runtime_error("xwd: not a 32-bit ZPixmap");
  const size_t off = header + 12 * static_cast<size_t>(ncolors);
  if (d.size() < off + static_cast<size_t>(bpl) * h) throw std::runtime_error("xwd: truncated");
  Image img;
  img.width = static_cast<int>(w), img.height = static_cast<int>(h);
  img.rgb.resize(3 * static_cast<size_t>(w) * h);
  for (size_t y = 0; y < h; ++y)
    for (size_t xx = 0; xx < w; ++xx) {
      const std::uint8_t* p = d.data() + off + y * bpl + 4 * xx;
      const std::uint32_t v = order == 0 ? (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16)
                                         : (std::uint32_t{p[3]} | std::uint32_t{p[2]} << 8 | std::uint32_t{p[1]} << 16);
      std::uint8_t* o = img.rgb.data() + 3 * (y * w + xx);
      o[0] = static_cast<std::uint8_t>(v >> 16), o[1] = static_cast<std::uint8_t>(v >> 8), o[2] = static_cast<std::uint8_t>(v);
    }
  return img;
}

// Writes an image as binary PPM (to look at a failing capture).
inline void writePpm(const Image& img, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  out << "P6 " << img.width << ' ' << img.height << " 255\n";
  out.write(reinterpret_cast<const char*>(img.rgb.data()), static_cast<std::streamsize>(img.rgb.size()));
}

// The drawn cloth (the first cloth's colour, lit): clearly red over green and blue.
inline bool isCloth(const std::array<int, 3>& c) { return c[0] > c[1] + 50 && c[0] > c[2] + 50; }

// Centroid (x, y) and count of cloth pixels, ignoring the text block at top left
// (skip_w x skip_h pixels; the defaults fit a 1280x720 window).
struct Blob {
  double x = 0, y = 0;
  long n = 0;
};
inline Blob clothBlob(const Image& img, int skip_w = 300, int skip_h = 340) {
  Blob b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (x < skip_w && y < skip_h) continue;
      if (!isCloth(img.at(x, y))) continue;
      b.x += x, b.y += y, ++b.n;
    }
  if (b.n) b.x /= static_cast<double>(b.n), b.y /= static_cast<double>(b.n);
  return b;
}

// Reads a whole file ("" if missing).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Waits until `path` exists and is non-empty (up to timeout_s).
inline bool waitForFile(const std::string& path, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    if (!slurp(path).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

inline void sleepS(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace sticky::test
