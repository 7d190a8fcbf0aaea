// Fuzzes the live path after the socket: packet bytes -> OSC decode -> TUIO tracker
// -> frames. Input layout: byte 0 picks the sender (of 4), byte 1 the time step,
// the rest is one UDP packet. Checks that every frame is sane (finite, in range), and
// that every decoded message writes as one recording line that reads back the same.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "touch/tuio/osc.h"
#include "touch/tuio/oscdump_format.h"
#include "touch/tuio/tuio_tracker.h"

using namespace sticky::touch::tuio;

static TuioTracker* tracker() {
  static TuioSettings s = [] {
    TuioSettings t;
    t.touch_timeout_s = 0.5;
    return t;
  }();
  static TuioTracker tr(s);
  return &tr;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  static double t = 0;
  const std::string sender = "127.0.0." + std::to_string(data[0] % 4) + ":3333";
  t += data[1] / 256.0;
  std::vector<OscMessage> msgs;
  if (decodePacket(data + 2, size - 2, msgs) != DecodeStatus::ok) return 0;
  TuioTracker* tr = tracker();
  for (const OscMessage& m : msgs) {
    const std::string line = formatOscdumpLine(0x0000000100000000ull, m);
    if (line.find_first_of("\n\r") != std::string::npos) std::abort();
    std::string err;
    const auto back = parseOscdumpLine(line, err);
    // NaN never compares equal: compare what the line reads back as, written again.
    if (!back || formatOscdumpLine(0x0000000100000000ull, back->message) != line) std::abort();
    tr->handle(sender, t, m);
  }
  for (const auto& f : tr->takeFrames()) {
    if (!std::isfinite(f.t_s)) std::abort();
    if (f.tilt_rad && !std::isfinite(*f.tilt_rad)) std::abort();
    for (const auto& touch : f.touches)
      if (!(touch.u >= 0 && touch.u <= 1 && touch.v >= 0 && touch.v <= 1) ||
          !std::isfinite(touch.du) || !std::isfinite(touch.dv))
        std::abort();
  }
  return 0;
}
