// The live window's parts on their own: the quality governor on made-up frame times,
// the view camera's orbit / pan / zoom, the timestamped (variable-frame-rate) video
// read back with ffprobe, the PNG writer read back with ffmpeg.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "live/live_fixture.h"
#include "live/live_loop.h"
#include "live/png_file.h"
#include "live/quality.h"
#include "live/view_camera.h"
#include "render/video_writer.h"

using namespace sticky;
using namespace sticky::live;

namespace {

// Feeds frames of cost(level) seconds each, back to back, for `seconds`; returns the
// time at the end.
template <class Cost>
double feed(QualityGovernor& g, double t, double seconds, Cost&& cost) {
  const double end = t + seconds;
  while (t < end) {
    const double c = cost(g.level());
    t += c;
    g.onFrame(t, c);
  }
  return t;
}

}  // namespace

TEST_CASE("quality steps down while drawing is slower than min_fps, and back up when it has headroom", "[live]") {
  QualitySettings s;  // min_fps 20
  s.max_latency_s = 0;  // the frame-rate rule alone (the latency rule: its own test)
  QualityGovernor g(s);
  CHECK(g.quality().shadows);
  CHECK(g.quality().divisor == 1);
  // Loaded: 80 ms full, 60 ms without shadows, 10 ms at half size.
  auto loaded = [](int level) { return level == 0 ? 0.08 : level == 1 ? 0.06 : 0.01; };
  double t = feed(g, 0, 20, loaded);
  CHECK(g.level() == 2);
  CHECK(g.changes() == 2);
  CHECK_FALSE(g.quality().shadows);
  CHECK(g.quality().divisor == 2);
  // Staying loaded it stays down: the level above is predicted at 100 / 6 fps.
  t = feed(g, t, 60, loaded);
  CHECK(g.level() == 2);
  CHECK(g.changes() == 2);
  // The load goes: 30 / 15 / 4 ms. Back to full, one level at a time.
  auto quiet = [](int level) { return level == 0 ? 0.03 : level == 1 ? 0.015 : 0.004; };
  t = feed(g, t, 30, quiet);
  CHECK(g.level() == 0);
  CHECK(g.changes() == 4);
  CHECK(g.quality().shadows);
  // And stays there (33 fps >= 20).
  feed(g, t, 30, quiet);
  CHECK(g.changes() == 4);
}

TEST_CASE("quality steps down while the latency it allows is above max_latency_s, though the frame rate is enough",
          "[live]") {
  // 36 ms full (28 fps: the frame rate rule keeps it), 15 ms without shadows, 5 ms at
  // half size; a 1/60 s step. Full allows 2 x 36 + 16.7 = 89 ms: above 60.
  auto cost = [](int level) { return level == 0 ? 0.036 : level == 1 ? 0.015 : 0.005; };
  QualitySettings s;
  s.step_dt_s = 1.0 / 60;
  QualityGovernor g(s);
  double t = feed(g, 0, 20, cost);
  CHECK(g.level() == 1);  // 2 x 15 + 16.7 = 47 ms: stays, and full is not tried again
  t = feed(g, t, 60, cost);
  CHECK(g.level() == 1);
  CHECK(g.changes() == 1);
  // Not judged (0), or a budget full meets: full stays.
  QualitySettings off = s;
  off.max_latency_s = 0;
  QualityGovernor g0(off);
  feed(g0, 0, 20, cost);
  CHECK(g0.level() == 0);
  QualitySettings wide = s;
  wide.max_latency_s = 0.1;
  QualityGovernor g80(wide);
  feed(g80, 0, 20, cost);
  CHECK(g80.level() == 0);
}

TEST_CASE("quality: a level that was left right after stepping up into it waits longer before the next try", "[live]") {
  QualitySettings s;
  QualityGovernor g(s);
  // Half size is cheap enough to predict 'no shadows' fast, but 'no shadows' is slow
  // (the cost ratio is unknown at first: the default guess of 4 is wrong here, 8).
  auto cost = [](int level) { return level == 0 ? 0.2 : level == 1 ? 0.064 : 0.008; };
  double t = feed(g, 0, 10, cost);
  REQUIRE(g.level() == 2);
  const int after_first = g.changes();
  // With measured ratios it predicts 'no shadows' at 15.6 fps: it stays at half size.
  feed(g, t, 120, cost);
  CHECK(g.level() == 2);
  CHECK(g.changes() - after_first <= 2);  // at most one try up and back
}

TEST_CASE("quality: without shadows asked for, level 1 is skipped; min_fps 0 never steps", "[live]") {
  QualitySettings s;
  s.shadows = false;
  QualityGovernor g(s);
  feed(g, 0, 10, [](int level) { return level == 0 ? 0.1 : 0.02; });
  CHECK(g.level() == 2);
  CHECK(g.changes() == 1);
  QualitySettings off;
  off.min_fps = 0;
  QualityGovernor g0(off);
  feed(g0, 0, 10, [](int) { return 0.5; });
  CHECK(g0.level() == 0);
  CHECK(QualityGovernor::levelName(1) == "no shadows");
}

TEST_CASE("view: right drag orbits, Shift + right or middle drag pans, the wheel zooms, a still click is a click", "[live]") {
  render::CameraDef scene;
  scene.lookat = {0.1, 0.2, 0.3};
  scene.distance = 2;
  scene.azimuth_deg = 90;
  scene.elevation_deg = -45;
  ViewOffset v;
  ViewDrag d;
  REQUIRE_FALSE(d.press(GLFW_MOUSE_BUTTON_LEFT, false, 0, 0));  // the left button is the touch
  REQUIRE(d.press(GLFW_MOUSE_BUTTON_RIGHT, false, 100, 100));
  CHECK(d.mode() == ViewDrag::Mode::Orbit);
  CHECK(d.move(100 + 360, 100 + 72, 720, scene, v));  // half the height across, a tenth down
  CHECK_FALSE(d.release(GLFW_MOUSE_BUTTON_RIGHT, 460, 172));
  render::CameraDef c = applyView(scene, v);
  CHECK(c.azimuth_deg == Approx(90 - 90));
  CHECK(c.elevation_deg == Approx(-45 - 18));
  CHECK(c.lookat == scene.lookat);
  // Elevation stops at -90 however far it is dragged.
  d.press(GLFW_MOUSE_BUTTON_RIGHT, false, 0, 0);
  d.move(0, 720, 720, scene, v);
  d.release(GLFW_MOUSE_BUTTON_RIGHT, 0, 720);
  CHECK(applyView(scene, v).elevation_deg == Approx(-90));
  // Pan at azimuth 0, elevation 0 (camera looking along +x): right is -y, up is +z.
  ViewOffset p;
  render::CameraDef level = scene;
  level.azimuth_deg = 0, level.elevation_deg = 0;
  REQUIRE(d.press(GLFW_MOUSE_BUTTON_MIDDLE, false, 0, 0));
  CHECK(d.mode() == ViewDrag::Mode::Pan);
  d.move(72, 0, 720, level, p);  // a tenth of the height to the right
  const double view_h = 2 * 2 * std::tan(22.5 * 3.14159265358979 / 180);
  CHECK(p.lookat[0] == Approx(0).margin(1e-12));
  CHECK(p.lookat[1] == Approx(0.1 * view_h));  // the lookat moves left (+y) so the scene follows the cursor right
  CHECK(p.lookat[2] == Approx(0).margin(1e-12));
  d.release(GLFW_MOUSE_BUTTON_MIDDLE, 72, 0);
  REQUIRE(d.press(GLFW_MOUSE_BUTTON_RIGHT, true, 0, 0));
  CHECK(d.mode() == ViewDrag::Mode::Pan);
  CHECK(d.release(GLFW_MOUSE_BUTTON_RIGHT, 2, 1));  // moved < 4 px: a click
  zoomView(p, 2);
  CHECK(applyView(level, p).distance == Approx(2 * 0.81));
  CHECK_FALSE(p.identity());
  CHECK(ViewOffset{}.identity());
}

TEST_CASE("a timestamped video holds each frame once at its time (variable frame rate, read back by ffprobe)", "[live]") {
  const std::string dir = test::tempDir();
  render::VideoSettings vs;
  vs.width = 64, vs.height = 48, vs.timestamped = true;
  const std::vector<double> times = {0, 0.1, 0.15, 0.5, 1.2};
  {
    render::VideoWriter w(dir + "/vfr.mp4", vs);
    std::vector<std::uint8_t> rgb(64 * 48 * 3);
    for (size_t k = 0; k < times.size(); ++k) {
      std::fill(rgb.begin(), rgb.end(), static_cast<std::uint8_t>(40 * k));
      w.writeAt(rgb.data(), times[k]);
    }
    CHECK_THROWS_AS(w.write(rgb.data()), std::logic_error);
    w.close();
    CHECK(w.frames() == 5);
  }
  REQUIRE(test::runCommand({"sh", "-c", "ffprobe -v error -select_streams v -show_entries frame=pts_time -of csv=p=0 " +
                                            dir + "/vfr.mp4 | grep . > " + dir + "/pts.txt"}) == 0);
  std::vector<double> pts;
  for (std::string line : {test::slurp(dir + "/pts.txt")}) {
    std::stringstream ss(line);
    for (std::string l; std::getline(ss, l);)
      if (!l.empty() && l.find_first_not_of("0123456789.,") == std::string::npos) pts.push_back(std::stod(l));
  }
  REQUIRE(pts.size() == times.size());
  for (size_t k = 0; k < times.size(); ++k) CHECK(pts[k] == Approx(times[k]).margin(0.0015));
}

TEST_CASE("a PNG screenshot decodes to the picture written", "[live]") {
  const std::string dir = test::tempDir();
  std::vector<std::uint8_t> rgb(32 * 16 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 7);
  writePng(dir + "/a.png", rgb.data(), 32, 16);
  REQUIRE(test::runCommand({"sh", "-c", "ffmpeg -loglevel error -y -i " + dir + "/a.png -f rawvideo -pix_fmt rgb24 " +
                                            dir + "/a.rgb"}) == 0);
  const std::string back = test::slurp(dir + "/a.rgb");
  REQUIRE(back.size() == rgb.size());
  CHECK(std::equal(rgb.begin(), rgb.end(), reinterpret_cast<const std::uint8_t*>(back.data())));
  CHECK_THROWS_AS(writePng(dir + "/no/such/dir/a.png", rgb.data(), 32, 16), std::runtime_error);
}

TEST_CASE("live stats: the real-time factor is steps taken over steps due", "[live]") {
  LoopStats st;
  st.dt_s = 0.02;
  st.physics_wall_s = 1.0;  // due: the step at the start and 50 more
  st.steps = 51;
  CHECK(st.realTimeFactor() == Approx(1.0));
  st.steps = 41;  // 10 dropped or not yet taken
  CHECK(st.realTimeFactor() == Approx(41.0 / 51));
  st.physics_wall_s = 0.999;  // 49.95 steps in: the 50th is not due yet
  st.steps = 50;
  CHECK(st.realTimeFactor() == Approx(1.0));
  st.physics_wall_s = 0;
  CHECK(st.realTimeFactor() == 0);
}

TEST_CASE("live stats: samples are bounded, a systematic subsample past the cap, count and max exact", "[live]") {
  BoundedSamples<int> b(8);
  for (int i = 0; i < 8; ++i) b.push(i);
  CHECK(b.stride() == 1);
  CHECK(b.values() == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
  b.push(8);  // the ninth: thinned to every 2nd, the new one is index 8
  CHECK(b.stride() == 2);
  CHECK(b.values() == std::vector<int>{0, 2, 4, 6, 8});
  for (int i = 9; i < 100; ++i) b.push(i == 37 ? 1000 : i);  // index 37 is not kept (stride 16)
  CHECK(b.count() == 100);
  CHECK(b.values().size() <= 8);
  for (size_t k = 0; k < b.values().size(); ++k)  // exactly the indices that are multiples of the stride
    CHECK(b.values()[k] == static_cast<int>(k * b.stride()));
  CHECK(b.max() == 1000);
  CHECK(b.last() == 99);

  // A long session's lateness: memory stays at the cap, and the quantiles of a ramp
  // 0..n-1 agree with the whole session's to a stride, the max exactly.
  LoopStats st;
  const int n = 3'000'000;
  for (int i = 0; i < n; ++i) st.lateness_ms.push(static_cast<float>(i) * 1e-3f);
  CHECK(st.lateness_ms.values().size() <= kLatenessSamples);
  CHECK(st.lateness_ms.count() == static_cast<std::uint64_t>(n));
  CHECK(st.latenessQuantile(0.5) == Approx(0.5 * (n - 1) * 1e-3).margin(st.lateness_ms.stride() * 1e-3));
  CHECK(st.latenessQuantile(1.0) == Approx((n - 1) * 1e-3));
}
