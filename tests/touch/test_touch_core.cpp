// Touch core: region mapping, tilt pitch/filter/deadzone, scripted tracks.
#include <catch2/catch.hpp>

#include <cmath>

#include "touch/region.h"
#include "touch/tilt.h"
#include "touch/track.h"

using namespace sticky::touch;

TEST_CASE("region: pad corners map to the rectangle, up on the pad is +y", "[touch][region]") {
  Region r;
  r.center = {1.0, 2.0, 0.75};
  r.half_x = 0.4;
  r.half_y = 0.3;
  auto p = padToWorld(r, 0.0, 0.0);  // top-left of the pad: far-left in the world
  CHECK(p[0] == Approx(0.6));
  CHECK(p[1] == Approx(2.3));
  CHECK(p[2] == 0.75);
  p = padToWorld(r, 1.0, 1.0);
  CHECK(p[0] == Approx(1.4));
  CHECK(p[1] == Approx(1.7));
  p = padToWorld(r, 0.5, 0.5);
  CHECK(p[0] == Approx(1.0));
  CHECK(p[1] == Approx(2.0));
  const auto uv = worldToPad(r, 0.7, 2.1);
  const auto back = padToWorld(r, uv[0], uv[1]);
  CHECK(back[0] == Approx(0.7));
  CHECK(back[1] == Approx(2.1));
  const auto v = padVelocityToWorld(r, 0.5, 0.5);  // moving down-right on the pad
  CHECK(v[0] == Approx(0.4));
  CHECK(v[1] == Approx(-0.3));
  clampToPadAspect(r, 4.0 / 3.0);
  CHECK(r.half_y == Approx(0.3));
}

TEST_CASE("tilt: pitch is the same in g and in m/s^2, and follows axis and sign", "[touch][tilt]") {
  TiltSettings s;
  const double a = pitchFromAccel(s, 0.0, 0.5, -0.5);
  const double b = pitchFromAccel(s, 0.0, 4.905, -4.905);
  CHECK(a == Approx(M_PI / 4));
  CHECK(a == Approx(b));
  s.sign = -1;
  CHECK(pitchFromAccel(s, 0.0, 0.5, -0.5) == Approx(-M_PI / 4));
  s.sign = 1;
  s.axis = 0;
  CHECK(pitchFromAccel(s, 1.0, 0.0, 0.0) == Approx(M_PI / 2));
  CHECK(std::isnan(pitchFromAccel(s, 0, 0, 0)));
}

TEST_CASE("tilt: the eq. 3.6 filter converges geometrically to a step", "[touch][tilt]") {
  TiltFilter f(0.1);
  CHECK(f.update(0.0) == 0.0);
  double g = 0;
  for (int k = 1; k <= 10; ++k) {
    g = f.update(1.0);
    CHECK(g == Approx(1.0 - std::pow(0.9, k)));  // closed form of g_k = 0.1 + 0.9 g_{k-1}
  }
}

TEST_CASE("tilt: deadzone of eq. 3.7", "[touch][tilt]") {
  const double theta = 0.1;
  CHECK(tiltDirection(0.0, theta) == 0);
  CHECK(tiltDirection(0.1, theta) == 0);  // the boundary is inside the deadzone
  CHECK(tiltDirection(-0.1, theta) == 0);
  CHECK(tiltDirection(0.1001, theta) == 1);
  CHECK(tiltDirection(-0.2, theta) == -1);
}

TEST_CASE("track: linear interpolation at the sample rate, velocity of the segment", "[touch][track]") {
  TrackDef def;
  def.rate_hz = 10;
  def.touches.push_back({1, {{0.0, 0.2, 0.5}, {1.0, 0.6, 0.1}}, std::nullopt});
  const auto frames = sampleTrack(def);
  // Sample at t = 0.5: halfway.
  const TouchFrame* half = nullptr;
  for (const auto& f : frames)
    if (std::fabs(f.t_s - 0.5) < 1e-9) half = &f;
  REQUIRE(half);
  REQUIRE(half->touches.size() == 1);
  CHECK(half->touches[0].u == Approx(0.4));
  CHECK(half->touches[0].v == Approx(0.3));
  CHECK(half->touches[0].du == Approx(0.4));
  CHECK(half->touches[0].dv == Approx(-0.4));
  // Down from t = 0 to t = 1.0, lifted at the next sample.
  CHECK(frames.front().t_s == 0.0);
  CHECK(frames.back().touches.empty());
  CHECK(frames.back().t_s == Approx(1.1));
  CHECK(frames.size() == 12);  // 11 moving samples and the lift
}

TEST_CASE("track: frames only when the state changes, uids by first sighting", "[touch][track]") {
  TrackDef def;
  def.rate_hz = 60;
  def.touches.push_back({5, {{0.5, 0.3, 0.3}, {1.0, 0.3, 0.3}}, 0.01});  // still
  def.touches.push_back({2, {{0.2, 0.6, 0.6}}, std::nullopt});           // a tap
  const auto frames = sampleTrack(def);
  REQUIRE(frames.size() == 4);  // tap down, tap up, touch 5 down, touch 5 up
  CHECK(frames[0].touches.at(0).id == 2);
  CHECK(frames[0].touches[0].uid == 1);
  CHECK(frames[1].touches.empty());
  CHECK(frames[2].touches.at(0).id == 5);
  CHECK(frames[2].touches[0].uid == 2);
  CHECK(frames[2].touches[0].area == Approx(0.01));
  CHECK(frames[3].touches.empty());
}

TEST_CASE("track: tilt keys are interpolated and filtered", "[touch][track]") {
  TrackDef def;
  def.rate_hz = 50;
  def.tilt = {{0.0, 0.0}, {0.2, 0.2}};
  def.tilt_alpha = 1.0;  // no filtering: frames carry the interpolated pitch
  auto frames = sampleTrack(def);
  REQUIRE(frames.size() >= 10);
  CHECK(*frames[5].tilt_rad == Approx(0.1));  // t = 0.1
  def.tilt_alpha = 0.1;
  frames = sampleTrack(def);
  CHECK(*frames.back().tilt_rad == Approx(0.2).margin(1e-6));  // settles to the last key
  CHECK(*frames[5].tilt_rad < 0.1);                             // lags while ramping
}

TEST_CASE("track: ScriptedTrack hands out frames up to the asked time", "[touch][track]") {
  TrackDef def;
  def.touches.push_back({1, {{0.0, 0.1, 0.1}, {1.0, 0.9, 0.9}}, std::nullopt});
  ScriptedTrack src(def);
  const auto first = src.take(0.5);
  CHECK(first.size() == 31);  // samples 0..30 at 60 Hz
  CHECK_FALSE(src.finished(0.5));
  const auto rest = src.take(10.0);
  CHECK(first.size() + rest.size() == src.frames().size());
  CHECK(src.finished(10.0));
  CHECK(src.take(20.0).empty());
}

TEST_CASE("track: invalid defs are rejected with the field named", "[touch][track]") {
  TrackDef def;
  def.touches.push_back({1, {{0.0, 0.1, 0.1}, {0.0, 0.2, 0.2}}, std::nullopt});
  CHECK_THROWS_WITH(validateTrack(def), Catch::Contains("touches[0].keys[1].t"));
  def.touches[0].keys = {{0.0, 1.2, 0.1}};
  CHECK_THROWS_WITH(validateTrack(def), Catch::Contains("touches[0].keys[0].u"));
  def.touches[0].keys = {};
  CHECK_THROWS_WITH(validateTrack(def), Catch::Contains("at least one key"));
  def.touches[0].keys = {{0.0, 0.5, std::nan("")}};
  CHECK_THROWS_WITH(validateTrack(def), Catch::Contains("keys[0].v"));
}
