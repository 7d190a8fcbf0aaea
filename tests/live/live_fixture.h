// A live cloth or teleop session in a window on a private Xvfb, as a test sees it:
// the sticky process, its files in a fresh directory, its pad-to-pixel mapping (from
// --info) and its stats (from --stats, after it ends).
#pragma once

#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "live/pad_view.h"
#include "live/x_session.h"

namespace sticky::test {

inline int freeUdpPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(fd);
  return ntohs(a.sin_port);
}

inline std::string tempDir() {
  char tmpl[] = "/tmp/sticky_live_test_XXXXXX";
  const char* d = ::mkdtemp(tmpl);
  if (!d) throw std::runtime_error("mkdtemp failed");
  return d;
}

struct LiveSession {
  // Starts `sticky live --app APP` on display x with --info, --stats, --frames and
  // --record in a fresh directory, plus `extra` options; waits for the first frame.
  LiveSession(const Xvfb& x, const std::string& app, std::vector<std::string> extra = {})
      : xvfb(x), dir(tempDir()), port(freeUdpPort()) {
    std::vector<std::string> argv{STICKY_BINARY, "live", "--app", app, "--port", std::to_string(port),
                                  "--info", path("info.json"), "--stats", path("stats.json"),
                                  "--frames", path("frames.jsonl"), "--record", path("rec.osc")};
    for (auto& e : extra) argv.push_back(e);
    child = std::make_unique<Child>(argv, std::vector<std::string>{x.env()}, path("stderr.txt"));
    if (!waitForFile(path("info.json"), 20)) throw std::runtime_error("no first frame: " + slurp(path("stderr.txt")));
    const auto j = nlohmann::json::parse(slurp(path("info.json")));
    std::array<std::array<double, 2>, 4> c{};
    for (size_t i = 0; i < 4; ++i) c[i] = {j["pad_corners_px"][i][0].get<double>(), j["pad_corners_px"][i][1].get<double>()};
    pad.fromCorners(c);
  }
  std::string path(const std::string& name) const { return dir + "/" + name; }
  Image capture() { return captureWindow(xvfb, "sticky live", path("cap.xwd")); }
  // Ends the session (SIGTERM) and reads its stats.
  nlohmann::json finish() {
    const int rc = child->terminate(10);
    if (rc != 0) throw std::runtime_error("sticky live exit " + std::to_string(rc) + ": " + slurp(path("stderr.txt")));
    return nlohmann::json::parse(slurp(path("stats.json")));
  }
  std::array<int, 2> pixel(double u, double v) const {
    const auto p = pad.toPixel(u, v);
    return {static_cast<int>(std::lround(p[0])), static_cast<int>(std::lround(p[1]))};
  }

  const Xvfb& xvfb;
  std::string dir;
  int port;
  std::unique_ptr<Child> child;
  live::PadView pad;
};

}  // namespace sticky::test
