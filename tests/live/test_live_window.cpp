// Live windows on a private Xvfb: TUIO touches on loopback and synthetic mouse
// events (xdotool) drag the cloth, checked on real window captures (xwd) against a
// capture before the touch; the session's recording replays headless to a video
// that ends the same way; teleop shows its touch and targets; headless --video.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "live/live_fixture.h"
#include "touch/udp_helpers.h"

using namespace sticky::test;

namespace {

// Four fingers around the cloth's middle (a diamond 0.1 m from it, as in the
// translate scenario) moved by du pad units along +u over `moves` frames at 60 Hz,
// then lifted. The translate scene's cloth spans pad u 0.3..0.7 (world x -0.2..0.2
// in the default capture region, 1 m by 0.75 m).
void tuioDrag(TestSender& s, double du, int moves) {
  int fseq = 10;
  auto at = [&](float d) {
    return std::vector<TestSender::Cur>{{1, 0.4f + d, 0.5f}, {2, 0.6f + d, 0.5f}, {3, 0.5f + d, 0.3667f},
                                        {4, 0.5f + d, 0.6333f}};
  };
  for (int k = 0; k < 10; ++k, sleepS(1.0 / 60)) s.frame(fseq++, at(0));
  for (int k = 1; k <= moves; ++k, sleepS(1.0 / 60)) s.frame(fseq++, at(static_cast<float>(du * k / moves)));
  for (int k = 0; k < 10; ++k, sleepS(1.0 / 60)) s.frame(fseq++, at(static_cast<float>(du)));
  s.frame(fseq++, {});
}

// Checks a drag of the cloth by du (pad units, +u) on captures before and after:
// the pad point just right of the cloth became cloth, the point at its left edge
// became floor, and the cloth's pixel centroid moved right by about the drag.
void checkDragged(const LiveSession& ls, const Image& before, const Image& after, double du) {
  writePpm(before, ls.path("before.ppm"));
  writePpm(after, ls.path("after.ppm"));
  INFO("captures in " << ls.dir);
  const auto a = ls.pixel(0.7 + du * 0.5, 0.5);  // right of the cloth before, under it after
  const auto b = ls.pixel(0.32, 0.5);            // its left edge before, floor after
  CHECK_FALSE(isCloth(before.at(a[0], a[1])));
  CHECK(isCloth(after.at(a[0], a[1])));
  CHECK(isCloth(before.at(b[0], b[1])));
  CHECK_FALSE(isCloth(after.at(b[0], b[1])));
  const Blob b0 = clothBlob(before), b1 = clothBlob(after);
  const double expected = ls.pixel(0.5 + du, 0.5)[0] - ls.pixel(0.5, 0.5)[0];
  INFO("cloth centroid x " << b0.x << " -> " << b1.x << ", the fingers moved " << expected << " px");
  REQUIRE(b0.n > 10000);
  CHECK(b1.x - b0.x > 0.6 * expected);
  CHECK(b1.x - b0.x < 1.3 * expected);
  CHECK(std::abs(b1.y - b0.y) < 0.25 * expected);
}

}  // namespace

TEST_CASE("live cloth window: TUIO touches on loopback drag the cloth - latency and frame rate at 1280x720", "[live][xvfb]") {
  REQUIRE(Xvfb::available());
  Xvfb x;
  LiveSession ls(x, "cloth");
  sleepS(0.8);  // let the cloth settle and a frame be shown
  const Image before = ls.capture();
  REQUIRE(before.width == 1280);
  REQUIRE(before.height == 720);
  TestSender s(ls.port);
  // Input-to-photon from outside: one touch-down packet, then window captures until
  // one shows the finger's disk (blue) where the touch is.
  const auto f0 = ls.pixel(0.4, 0.5);
  auto blue = [](const std::array<int, 3>& p) { return p[2] > p[0] + 80 && p[2] > p[1] + 30; };
  REQUIRE_FALSE(blue(before.at(f0[0], f0[1])));
  const auto t_send = std::chrono::steady_clock::now();
  s.frame(1, {{1, 0.4f, 0.5f}});
  double seen_ms = -1, capture_start_ms = -1;
  while (seen_ms < 0) {
    const auto c0 = std::chrono::steady_clock::now();
    const Image img = ls.capture();
    const auto c1 = std::chrono::steady_clock::now();
    if (blue(img.at(f0[0], f0[1]))) {
      capture_start_ms = std::chrono::duration<double, std::milli>(c0 - t_send).count();
      seen_ms = std::chrono::duration<double, std::milli>(c1 - t_send).count();
    }
    if (std::chrono::duration<double>(c1 - t_send).count() > 3) break;
  }
  REQUIRE(seen_ms > 0);
  std::printf("cloth window 1280x720 under Xvfb: external input-to-photon (packet sent -> xwd capture shows it): "
              "between %.0f and %.0f ms\n", capture_start_ms, seen_ms);
  s.frame(2, {});
  sleepS(0.3);
  tuioDrag(s, 0.15, 60);
  sleepS(0.8);
  const Image after = ls.capture();
  checkDragged(ls, before, after, 0.15);
  const auto st = ls.finish();
  CHECK(st["windowed"].get<bool>());
  CHECK(st["touch_frames"].get<int>() >= 60);  // one per changed state
  REQUIRE(st["latency_ms"].size() >= 3);
  const double p50 = st["latency_p50_ms"].get<double>(), p95 = st["latency_p95_ms"].get<double>();
  std::printf("cloth window 1280x720 under Xvfb: %.1f fps presented, render %.1f ms, present %.1f ms, "
              "input-to-photon p50 %.1f ms p95 %.1f ms (%zu samples), %d steps dropped\n",
              st["present_fps"].get<double>(), st["render_ms_mean"].get<double>(), st["present_ms_mean"].get<double>(),
              p50, p95, st["latency_ms"].size(), st["steps_dropped"].get<int>());
  CHECK(p50 < 500);
  CHECK(st["present_fps"].get<double>() > 2);
  // Simulated time kept pace with the clock: every step taken or (under load) dropped,
  // up to the steps due during the last frame's render.
  CHECK(st["sim_s"].get<double>() + st["steps_dropped"].get<double>() / 60 == Approx(st["wall_s"].get<double>()).margin(0.4));
}

TEST_CASE("live cloth window: the mouse (xdotool) holds and drags fingers and presses hot-keys - the recording replays to a video",
          "[live][xvfb]") {
  REQUIRE(Xvfb::available());
  REQUIRE(onPath("xdotool"));
  Xvfb x;
  LiveSession ls(x, "cloth");
  sleepS(0.8);
  const Image before = ls.capture();
  auto px = [&](double u, double v) {
    const auto p = ls.pixel(u, v);
    return std::to_string(p[0]) + " " + std::to_string(p[1]);
  };
  // Larger fingers (6 x '=': 3 cm -> 9 cm), then Ctrl-click a finger that stays down on
  // the floor, then drag the cloth's middle right by 0.15 pad units with the left button.
  std::string cmd = "xdotool mousemove " + px(0.5, 0.9) + " sleep 0.1";
  for (int k = 0; k < 6; ++k) cmd += " key equal";
  cmd += " sleep 0.1 mousemove " + px(0.1, 0.1) + " keydown ctrl click 1 keyup ctrl sleep 0.2";
  cmd += " mousemove " + px(0.5, 0.5) + " sleep 0.1 mousedown 1 sleep 0.2";
  for (int k = 1; k <= 40; ++k) cmd += " mousemove " + px(0.5 + 0.15 * k / 40, 0.5) + " sleep 0.025";
  cmd += " sleep 0.3 mouseup 1 sleep 0.2 mousemove " + px(0.1, 0.1) + " click 3";
  REQUIRE(runCommand({"sh", "-c", cmd}, {x.env()}) == 0);
  sleepS(0.8);
  const Image after = ls.capture();
  // One finger drags the middle and the cloth creases behind it. How far the crease
  // reaches depends on how many steps the loop took during the drag (under load it
  // drops steps: 1 of 11 runs beside two busy processes ended short of pad u 0.73), so
  // the move is checked by the centroid and by the left edge leaving u 0.32.
  const auto b = ls.pixel(0.32, 0.5);
  writePpm(before, ls.path("before.ppm"));
  writePpm(after, ls.path("after.ppm"));
  INFO("captures in " << ls.dir);
  CHECK(isCloth(before.at(b[0], b[1])));
  CHECK_FALSE(isCloth(after.at(b[0], b[1])));
  const Blob b0 = clothBlob(before), b1 = clothBlob(after);
  const double expected = ls.pixel(0.65, 0.5)[0] - ls.pixel(0.5, 0.5)[0];
  INFO("cloth centroid x " << b0.x << " -> " << b1.x << ", the cursor moved " << expected << " px");
  CHECK(b1.x - b0.x > 0.4 * expected);
  ls.finish();

  // The frames: mouse touches, at one time two of them (the held one and the drag).
  const std::string frames = slurp(ls.path("frames.jsonl"));
  CHECK(frames.find("\"source\":\"mouse\"") != std::string::npos);
  bool two = false;
  std::stringstream fs(frames);
  for (std::string line; std::getline(fs, line);) {
    const auto j = nlohmann::json::parse(line);
    two = two || j["touches"].size() == 2;
  }
  CHECK(two);
  const auto last = nlohmann::json::parse(frames.substr(frames.rfind('\n', frames.size() - 2) + 1));
  CHECK(last["touches"].empty());  // the right click lifted the held finger
  // The recording: TUIO from the "mouse" source and the hot-keys.
  const std::string rec = slurp(ls.path("rec.osc"));
  CHECK(rec.find("\"mouse\"") != std::string::npos);
  CHECK(rec.find("/sticky/key ") != std::string::npos);
  CHECK(rec.find("\"finger_up\"") != std::string::npos);

  // Headless replay to a video: the same frames, and its last frame shows the cloth moved.
  REQUIRE(runCommand({STICKY_BINARY, "replay", ls.path("rec.osc"), "--app", "cloth", "--video", ls.path("replay.mp4"),
                      "--frames", ls.path("replay_frames.jsonl"), "--size", "640x360", "--fps", "10"},
                     {"DISPLAY="}) == 0);
  CHECK(slurp(ls.path("replay_frames.jsonl")) == frames);
  REQUIRE(runCommand({"sh", "-c", "ffmpeg -loglevel error -y -sseof -0.2 -i " + ls.path("replay.mp4") +
                                      " -update 1 -f image2 -vcodec ppm " + ls.path("replay_last.ppm")}) == 0);
  const std::string ppm = slurp(ls.path("replay_last.ppm"));
  REQUIRE(ppm.rfind("P6\n640 360\n255\n", 0) == 0);
  Image last_frame;
  last_frame.width = 640, last_frame.height = 360;
  last_frame.rgb.assign(ppm.begin() + 15, ppm.end());
  REQUIRE(last_frame.rgb.size() == 640u * 360u * 3u);
  // Half size: the same picture at half the pixels. The replay steps at the frames'
  // times (the live loop at its passes), so the crease may differ, not the move.
  const Blob br = clothBlob(last_frame, 150, 170);
  INFO("replay: cloth centroid x (full-size pixels) " << b0.x << " -> " << 2 * br.x);
  CHECK(2 * br.x - b0.x > 0.4 * expected);
  CHECK_FALSE(isCloth(last_frame.at(b[0] / 2, b[1] / 2)));
}

TEST_CASE("live teleop window: a TUIO touch shows on the control region and the hand moves to it - h shows the help",
          "[live][xvfb]") {
  REQUIRE(Xvfb::available());
  Xvfb x;
  LiveSession ls(x, "teleop");
  sleepS(0.5);
  const Image before = ls.capture();
  TestSender s(ls.port);
  // Near the pad's far corner, off the book (the default scene's book lies under the
  // pad's middle; the IK does not know it, so a thumb sent into it stops on it with the
  // touch disk hidden inside the book), and ~30 cm from the thumb: after the 1 s of
  // touch the hand is on its way, the disk not yet under the thumb.
  const float u0 = 0.95f, v0 = 0.9f;
  for (int k = 0; k < 60; ++k, sleepS(1.0 / 60)) s.frame(k + 1, {{1, u0, v0}});
  const Image during = ls.capture();
  s.frame(100, {});
  writePpm(before, ls.path("before.ppm"));
  writePpm(during, ls.path("during.ppm"));
  INFO("captures in " << ls.dir);
  // The touch disk (light blue, unlike the book's darker blue) appears at the touch,
  // and the hand moves to put the thumb's tip on its target there.
  const auto c = ls.pixel(u0, v0);
  auto count = [&](const Image& img, auto&& pred) {
    int n = 0;
    for (int y = std::max(0, c[1] - 80); y < std::min(img.height, c[1] + 80); ++y)
      for (int xx = std::max(0, c[0] - 80); xx < std::min(img.width, c[0] + 80); ++xx) n += pred(xx, y) ? 1 : 0;
    return n;
  };
  auto disk = [](const Image& img) {
    return [&img](int xx, int y) {
      const auto p = img.at(xx, y);
      return p[0] < 110 && p[1] > 120 && p[2] > 200;
    };
  };
  auto changed = [&](int xx, int y) {
    const auto p = before.at(xx, y), q = during.at(xx, y);
    return std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 60;
  };
  CHECK(count(before, disk(before)) < 5);
  CHECK(count(during, disk(during)) > 5);
  CHECK(count(during, changed) > 1000);
  // 'h' shows the help overlay: a wider text block over the top left of the picture.
  if (onPath("xdotool")) {
    const Image no_help = ls.capture();
    REQUIRE(runCommand({"xdotool", "mousemove", "640", "600", "key", "h"}, {x.env()}) == 0);
    // Under load the window presents a frame every ~0.7 s (1.3 fps measured beside a
    // full ctest -j2), so look for up to 5 s rather than once after 1 s.
    int darker = 0;
    for (int tries = 0; tries < 10 && darker <= 2000; ++tries) {
      sleepS(0.5);
      const Image help = ls.capture();
      darker = 0;
      for (int y = 40; y < 360; y += 2)
        for (int xx = 320; xx < 460; xx += 2) {
          const auto p = no_help.at(xx, y), q = help.at(xx, y);
          darker += (q[0] + q[1] + q[2]) + 30 < (p[0] + p[1] + p[2]) || (q[0] > 200 && q[1] > 200 && q[2] > 200) ? 1 : 0;
        }
    }
    CHECK(darker > 2000);  // of 11200 samples
  }
  const auto st = ls.finish();
  CHECK(st["touch_frames"].get<int>() >= 1);
  CHECK(st["latency_ms"].size() >= 1);
  // The recording replays headless through the teleop app to a video.
  REQUIRE(runCommand({STICKY_BINARY, "replay", ls.path("rec.osc"), "--app", "teleop", "--video", ls.path("replay.mp4"),
                      "--size", "320x180", "--fps", "10", "--no-shadows", "--frames", ls.path("replay_frames.jsonl")},
                     {"DISPLAY="}) == 0);
  CHECK(slurp(ls.path("replay_frames.jsonl")) == slurp(ls.path("frames.jsonl")));
  CHECK(slurp(ls.path("replay.mp4")).size() > 1000);
  std::printf("teleop window 1280x720 under Xvfb: %.1f fps presented, render %.1f ms, input-to-photon p50 %.1f ms\n",
              st["present_fps"].get<double>(), st["render_ms_mean"].get<double>(),
              st["latency_p50_ms"].is_null() ? -1.0 : st["latency_p50_ms"].get<double>());
}

TEST_CASE("live without a display runs headless and --video records each rendered frame once, at its time", "[live]") {
  const std::string dir = tempDir();
  const int port = freeUdpPort();
  Child c({STICKY_BINARY, "live", "--app", "cloth", "--port", std::to_string(port), "--duration", "2", "--video",
           dir + "/headless.mp4", "--size", "320x180", "--stats", dir + "/stats.json"},
          {"DISPLAY="}, dir + "/stderr.txt");
  REQUIRE(c.waitFor(30) == 0);
  CHECK(slurp(dir + "/stderr.txt").find("running headless") != std::string::npos);
  const auto st = nlohmann::json::parse(slurp(dir + "/stats.json"));
  CHECK_FALSE(st["windowed"].get<bool>());
  CHECK(st["frames_presented"].get<int>() == 0);
  CHECK(st["video_timing"] == "vfr");
  // Headless, every rendered frame goes to the video (at most --fps 30 a second), none twice.
  const int frames = st["video_frames"].get<int>();
  CHECK(frames == st["frames_rendered"].get<int>());
  CHECK(frames >= 2);
  CHECK(frames <= 61);
  // Simulated time kept pace with the clock: every step taken or (a stall) dropped.
  CHECK(st["sim_s"].get<double>() + st["steps_dropped"].get<double>() / 60 == Approx(st["wall_s"].get<double>()).margin(0.4));
  CHECK(st["sim_s"].get<double>() > 1.0);
  // The file holds exactly those frames, at increasing times within the session.
  REQUIRE(runCommand({"sh", "-c", "ffprobe -v error -select_streams v -show_entries frame=pts_time -of csv=p=0 " + dir +
                                      "/headless.mp4 | grep '^[0-9]' > " + dir + "/pts.txt"}) == 0);
  std::stringstream ss(slurp(dir + "/pts.txt"));
  std::vector<double> pts;
  for (std::string l; std::getline(ss, l);) pts.push_back(std::stod(l));
  CHECK(static_cast<int>(pts.size()) == frames);
  for (size_t k = 1; k < pts.size(); ++k) CHECK(pts[k] > pts[k - 1]);
  REQUIRE_FALSE(pts.empty());
  CHECK(pts.back() <= st["wall_s"].get<double>() + 0.05);
}

namespace {
// Pixels (of every 4th in each direction) that differ by more than 60 in RGB sum.
int changedPixels(const Image& a, const Image& b) {
  int n = 0;
  for (int y = 0; y < a.height; y += 4)
    for (int x = 0; x < a.width; x += 4) {
      const auto p = a.at(x, y), q = b.at(x, y);
      n += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 60 ? 1 : 0;
    }
  return n;
}
std::array<std::array<double, 2>, 4> padCorners(const LiveSession& ls) {
  const auto j = nlohmann::json::parse(slurp(ls.path("info.json")));
  std::array<std::array<double, 2>, 4> c{};
  for (size_t i = 0; i < 4; ++i) c[i] = {j["pad_corners_px"][i][0].get<double>(), j["pad_corners_px"][i][1].get<double>()};
  return c;
}
double cornerShift(const std::array<std::array<double, 2>, 4>& a, const std::array<std::array<double, 2>, 4>& b) {
  double m = 0;
  for (size_t i = 0; i < 4; ++i) m = std::max(m, std::hypot(a[i][0] - b[i][0], a[i][1] - b[i][1]));
  return m;
}
}  // namespace

TEST_CASE("live window: right drag orbits the view (no touch), the pad mapping follows it, Ctrl+R resets it, Ctrl+P writes a PNG",
          "[live][xvfb]") {
  REQUIRE(Xvfb::available());
  REQUIRE(onPath("xdotool"));
  Xvfb x;
  LiveSession ls(x, "cloth", {"--screenshot-dir", tempDir()});
  sleepS(0.8);
  const Image before = ls.capture();
  const auto corners0 = padCorners(ls);
  std::string cmd = "xdotool mousemove 640 400 sleep 0.1 mousedown 3";
  for (int k = 1; k <= 20; ++k) cmd += " mousemove " + std::to_string(640 + 10 * k) + " " + std::to_string(400 + 3 * k) + " sleep 0.02";
  cmd += " mouseup 3";
  REQUIRE(runCommand({"sh", "-c", cmd}, {x.env()}) == 0);
  sleepS(1.0);
  const Image orbited = ls.capture();
  const auto corners1 = padCorners(ls);
  writePpm(before, ls.path("before.ppm"));
  writePpm(orbited, ls.path("orbited.ppm"));
  INFO("captures in " << ls.dir);
  CHECK(changedPixels(before, orbited) > 2000);  // of 57600 samples
  CHECK(cornerShift(corners0, corners1) > 20);   // the pad is drawn elsewhere: clicks map there
  // The wheel zooms: the pad's corners spread apart.
  REQUIRE(runCommand({"xdotool", "click", "4", "click", "4", "click", "4"}, {x.env()}) == 0);
  sleepS(1.0);
  const auto corners2 = padCorners(ls);
  CHECK(std::hypot(corners2[1][0] - corners2[0][0], corners2[1][1] - corners2[0][1]) >
        1.1 * std::hypot(corners1[1][0] - corners1[0][0], corners1[1][1] - corners1[0][1]));
  // Ctrl+R: the scene's camera again, the pad where it was.
  REQUIRE(runCommand({"xdotool", "key", "ctrl+r"}, {x.env()}) == 0);
  sleepS(1.0);
  CHECK(cornerShift(corners0, padCorners(ls)) < 1.0);
  // Ctrl+P: a PNG of the window's picture.
  REQUIRE(runCommand({"xdotool", "key", "ctrl+p"}, {x.env()}) == 0);
  sleepS(0.5);
  const auto st = ls.finish();
  // Neither the drag nor the keys touched the scene: no touch frame, no hot-key action.
  CHECK(st["touch_frames"].get<int>() == 0);
  CHECK(st["actions"].get<int>() == 0);
  REQUIRE(st["screenshots"].size() == 1);
  const std::string png = st["screenshots"][0].get<std::string>();
  REQUIRE(fileExists(png));
  CHECK(slurp(png).rfind("\x89PNG", 0) == 0);
  REQUIRE(runCommand({"sh", "-c", "ffprobe -v error -show_entries stream=width,height -of csv=p=0 " + png + " > " +
                                      ls.path("png_size.txt")}) == 0);
  CHECK(slurp(ls.path("png_size.txt")).rfind("1280,720", 0) == 0);
  REQUIRE(runCommand({"sh", "-c", "ffmpeg -loglevel error -y -i " + png + " -f rawvideo -pix_fmt rgb24 " + ls.path("png.rgb")}) == 0);
  Image shot;
  shot.width = 1280, shot.height = 720;
  const std::string raw = slurp(ls.path("png.rgb"));
  shot.rgb.assign(raw.begin(), raw.end());
  REQUIRE(shot.rgb.size() == 1280u * 720u * 3u);
  // It shows the scene as the window did after the reset: the cloth, where it was.
  const Blob b0 = clothBlob(before), b1 = clothBlob(shot);
  CHECK(b1.n > 0.8 * static_cast<double>(b0.n));
  CHECK(std::abs(b1.x - b0.x) < 10);
}

TEST_CASE("live window: drawing slower than --min-fps steps the quality down to half size - the picture keeps its size and its pad mapping",
          "[live][xvfb]") {
  REQUIRE(Xvfb::available());
  Xvfb x;
  // No machine draws 1280x720 at 1000 fps: both steps must come (each after 2 s).
  LiveSession ls(x, "cloth", {"--min-fps", "1000"});
  sleepS(0.5);
  const Image before = ls.capture();
  const auto corners0 = padCorners(ls);
  sleepS(9);
  const Image after = ls.capture();
  const auto corners1 = padCorners(ls);
  const auto st = ls.finish();
  writePpm(before, ls.path("before.ppm"));
  writePpm(after, ls.path("after.ppm"));
  INFO("captures in " << ls.dir << "; stats " << st.dump());
  CHECK(st["quality_level"] == 2);
  CHECK(st["quality"] == "half size");
  REQUIRE(st["quality_changes"].size() == 2);
  CHECK(st["quality_changes"][0]["level"] == 1);
  CHECK(st["quality_changes"][1]["level"] == 2);
  CHECK(st["quality_changes"][1]["t_s"].get<double>() > st["quality_changes"][0]["t_s"].get<double>());
  REQUIRE(after.width == 1280);
  REQUIRE(after.height == 720);
  // The same cloth in the same place, drawn at half the pixels and scaled up.
  const Blob b0 = clothBlob(before), b1 = clothBlob(after);
  CHECK(b1.n > 0.8 * static_cast<double>(b0.n));
  CHECK(std::abs(b1.x - b0.x) < 6);
  CHECK(std::abs(b1.y - b0.y) < 6);
  CHECK(cornerShift(corners0, corners1) < 2.0);
}

TEST_CASE("live window: resized, the picture, its text and the pad mapping follow the new size", "[live][xvfb]") {
  REQUIRE(Xvfb::available());
  REQUIRE(onPath("xdotool"));
  Xvfb x;
  LiveSession ls(x, "cloth");
  sleepS(0.8);
  const Image before = ls.capture();
  REQUIRE(before.width == 1280);
  const auto corners0 = padCorners(ls);
  REQUIRE(runCommand({"sh", "-c", "xdotool search --name 'sticky live' windowsize 800 600"}, {x.env()}) == 0);
  // Under load a frame can take ~0.7 s: look for up to 5 s.
  Image after;
  for (int tries = 0; tries < 10; ++tries) {
    sleepS(0.5);
    after = ls.capture();
    const auto j = nlohmann::json::parse(slurp(ls.path("info.json")));
    if (after.width == 800 && j["width"].get<int>() == 800) break;
  }
  REQUIRE(after.width == 800);
  REQUIRE(after.height == 600);
  const auto j = nlohmann::json::parse(slurp(ls.path("info.json")));
  CHECK(j["width"].get<int>() == 800);
  CHECK(j["height"].get<int>() == 600);
  // The whole window is drawn (its bottom-right corner is the floor, not black), the
  // cloth is in it, and the pad maps to the new picture (its corners moved).
  int black = 0;
  for (int y = 500; y < 600; y += 2)
    for (int xx = 700; xx < 800; xx += 2) {
      const auto p = after.at(xx, y);
      black += p[0] + p[1] + p[2] < 10;
    }
  CHECK(black < 100);  // of 2500
  CHECK(clothBlob(after).n > 0);
  CHECK(cornerShift(corners0, padCorners(ls)) > 20);
  // The status block is drawn at the top left at the new size (light text in its box).
  int text = 0;
  for (int y = 0; y < 120; ++y)
    for (int xx = 0; xx < 150; ++xx) {
      const auto p = after.at(xx, y);
      text += p[0] > 160 && p[1] > 160 && p[2] > 160;
    }
  CHECK(text > 100);
  ls.finish();
}
