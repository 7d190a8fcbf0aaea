// The mouse as a touch source: drag, held fingers, pick-up, lift; and its loopback
// TUIO sender: mouse touches reach a real receiver with source "mouse", merged with
// another sender's touches under distinct uids.
#include <catch2/catch.hpp>

#include "live/loopback_sender.h"
#include "live/mouse_touches.h"
#include "touch/udp_helpers.h"

using sticky::live::MouseTouches;

TEST_CASE("mouse: a left drag is one finger that lifts on release", "[live]") {
  MouseTouches m;
  m.press(0.2, 0.3, false, 0.0);
  REQUIRE(m.cursors().size() == 1);
  m.move(0.4, 0.3, 0.1);
  CHECK(m.cursors()[0].u == Approx(0.4));
  CHECK(m.cursors()[0].du == Approx(2.0));  // 0.2 pad units in 0.1 s
  const auto v = m.version();
  m.release(0.2);
  CHECK(m.cursors().empty());
  CHECK(m.version() > v);
  m.move(0.9, 0.9, 0.3);  // no button: nothing moves
  CHECK(m.cursors().empty());
}

TEST_CASE("mouse: modifier clicks leave fingers down - each can be picked up and moved or lifted", "[live]") {
  MouseTouches m;
  m.press(0.2, 0.5, true, 0.0);
  m.release(0.05);
  m.press(0.6, 0.5, true, 0.1);
  m.release(0.15);
  REQUIRE(m.cursors().size() == 2);
  const int id_first = m.cursors()[0].id;
  // Press on the first without the modifier: it is picked up, moved, and stays down.
  m.press(0.21, 0.5, false, 0.2);
  CHECK(m.cursors().size() == 2);
  m.move(0.3, 0.4, 0.3);
  m.release(0.35);
  REQUIRE(m.cursors().size() == 2);
  CHECK(m.cursors()[0].id == id_first);
  CHECK(m.cursors()[0].u == Approx(0.3));
  CHECK(m.cursors()[1].u == Approx(0.6));
  // A plain drag elsewhere adds a third finger for as long as the button is down.
  m.press(0.8, 0.8, false, 0.4);
  CHECK(m.cursors().size() == 3);
  m.release(0.5);
  CHECK(m.cursors().size() == 2);
  m.lift(0.6, 0.5);
  REQUIRE(m.cursors().size() == 1);
  CHECK(m.cursors()[0].id == id_first);
  m.clear();
  CHECK(m.cursors().empty());
}

TEST_CASE("mouse: positions are clamped to the pad", "[live]") {
  MouseTouches m;
  m.press(-0.5, 1.7, false, 0);
  CHECK(m.cursors()[0].u == 0.0);
  CHECK(m.cursors()[0].v == 1.0);
}

TEST_CASE("loopback sender: mouse touches arrive as TUIO source 'mouse', merged with a device's touches", "[live]") {
  sticky::test::LoopbackRx rx;
  sticky::live::LoopbackSender mouse(rx.rx.port());
  sticky::test::TestSender device(rx.rx.port(), "ipad@10.0.0.2");
  device.frame(1, {{7, 0.1f, 0.1f}});
  MouseTouches m;
  m.press(0.5, 0.25, true, 0);
  m.release(0);
  m.press(0.75, 0.5, true, 0);
  m.release(0);
  mouse.sendFrame(m.cursors());
  mouse.sendTilt(0.3, 1, 1.0);
  rx.waitPackets(3);
  const auto& f = rx.last();
  REQUIRE(f.touches.size() == 3);
  CHECK(f.touches[0].source == "ipad@10.0.0.2");
  CHECK(f.touches[1].source == "mouse");
  CHECK(f.touches[2].source == "mouse");
  CHECK(f.touches[1].u == Approx(0.5));
  CHECK(f.touches[1].v == Approx(0.25));
  CHECK(f.touches[2].u == Approx(0.75));
  CHECK(f.touches[0].uid != f.touches[1].uid);
  CHECK(f.touches[1].uid != f.touches[2].uid);
  REQUIRE(f.tilt_rad.has_value());
  CHECK(*f.tilt_rad == Approx(0.3).margin(1e-6));  // the first sample initialises the filter
}
