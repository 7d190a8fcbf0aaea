// The TUIO writer (touch/tuio/tuio_writer.h) against the project's own reader: what it
// encodes decodes to exactly the messages TUIO 1.1 orders, and its sender delivers
// them over real loopback UDP to a receiver, which turns them into touches.
#include <catch2/catch.hpp>

#include <cmath>

#include "touch/tilt.h"
#include "touch/tuio/osc.h"
#include "touch/tuio/tuio_writer.h"
#include "udp_helpers.h"

using namespace sticky::touch::tuio;
using sticky::touch::TiltSettings;

TEST_CASE("writer: a 2Dcur frame decodes to source, alive, one set per cursor, fseq", "[tuio]") {
  const std::vector<CursorOut> cs{{7, 0.25f, 0.75f, 0.5f, -0.125f, 0.0f}, {9, 0.5f, 0.5f}};
  const auto bytes = encodeCursorFrame("pad@10.0.0.2", 42, cs);
  std::vector<OscMessage> msgs;
  REQUIRE(decodePacket(bytes.data(), bytes.size(), msgs) == DecodeStatus::ok);
  REQUIRE(msgs.size() == 5);
  for (const OscMessage& m : msgs) CHECK(m.path == "/tuio/2Dcur");
  CHECK(msgs[0].args == std::vector<OscArg>{OscArg::str("source"), OscArg::str("pad@10.0.0.2")});
  CHECK(msgs[1].args == std::vector<OscArg>{OscArg::str("alive"), OscArg::i32(7), OscArg::i32(9)});
  CHECK(msgs[2].types() == "sifffff");
  CHECK(msgs[2].args == std::vector<OscArg>{OscArg::str("set"), OscArg::i32(7), OscArg::f32(0.25f), OscArg::f32(0.75f),
                                            OscArg::f32(0.5f), OscArg::f32(-0.125f), OscArg::f32(0.0f)});
  CHECK(msgs[3].args[1] == OscArg::i32(9));
  CHECK(msgs[4].args == std::vector<OscArg>{OscArg::str("fseq"), OscArg::i32(42)});
  SECTION("no source: the frame starts with alive; no cursors: alive alone") {
    msgs.clear();
    const auto b2 = encodeCursorFrame("", 3, {});
    REQUIRE(decodePacket(b2.data(), b2.size(), msgs) == DecodeStatus::ok);
    REQUIRE(msgs.size() == 2);
    CHECK(msgs[0].args == std::vector<OscArg>{OscArg::str("alive")});
    CHECK(msgs[1].args == std::vector<OscArg>{OscArg::str("fseq"), OscArg::i32(3)});
  }
}

TEST_CASE("writer: an accelerometer sample reads back as the pitch it was made for", "[tuio][tilt]") {
  for (int axis = 0; axis < 3; ++axis)
    for (const double sign : {1.0, -1.0})
      for (const double pitch : {-1.2, -0.3, 0.0, 0.1, 0.7, 1.5}) {
        TiltSettings s;
        s.axis = axis;
        s.sign = sign;
        const auto a = accelForPitch(pitch, axis, sign);
        INFO("axis " << axis << " sign " << sign << " pitch " << pitch);
        // float components: the pitch to float precision
        CHECK(sticky::touch::pitchFromAccel(s, a[0], a[1], a[2]) == Approx(pitch).margin(1e-6));
        std::vector<OscMessage> msgs;
        const auto bytes = encodeAccel(a);
        REQUIRE(decodePacket(bytes.data(), bytes.size(), msgs) == DecodeStatus::ok);
        REQUIRE(msgs.size() == 1);
        CHECK(msgs[0].path == "/acxyz");
        CHECK(msgs[0].types() == "fff");
        CHECK(msgs[0].args[static_cast<size_t>(axis)].d == Approx(sign * std::sin(pitch)).margin(1e-7));
      }
}

TEST_CASE("writer: the sender's frames and tilt reach a receiver over loopback UDP", "[tuio][udp]") {
  sticky::test::LoopbackRx rx;
  TuioSender tx(rx.rx.port());
  tx.sendFrame("writer@127.0.0.1", 1, {{3, 0.2f, 0.4f}, {4, 0.6f, 0.8f}});
  tx.sendAccel(accelForPitch(0.4, 1, 1.0));
  CHECK(tx.sent() == 2);
  rx.waitPackets(2);
  REQUIRE_FALSE(rx.frames.empty());
  const auto& f = rx.last();
  REQUIRE(f.touches.size() == 2);
  CHECK(f.touches[0].u == Approx(0.2));
  CHECK(f.touches[1].v == Approx(0.8));
  CHECK(f.touches[0].source == "writer@127.0.0.1");
  CHECK_THROWS_AS(TuioSender(0), std::runtime_error);
  CHECK_THROWS_AS(TuioSender(3333, "localhost"), std::runtime_error);
}
