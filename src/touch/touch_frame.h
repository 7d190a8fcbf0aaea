// Touch frames: the one currency every touch source produces and every application
// reads. A frame is a snapshot of the touches alive at time t, in TUIO pad
// coordinates: (u, v) in [0, 1]^2, origin top-left, v downwards.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sticky::touch {

// One finger on the pad at the time of its frame.
struct Touch {
  std::int64_t uid = 0;   // unique over the whole session, in order of first sighting;
                          // applications key on it (registration order = uid order)
  std::int32_t id = 0;    // the sender's session id (TUIO "s"), unique per source only
  std::string source;     // where it came from: TUIO source name, sender address, "script"
  double u = 0, v = 0;    // position on the pad, [0, 1], origin top-left, v down
  double du = 0, dv = 0;  // velocity on the pad, pad units per second (TUIO X, Y)
  std::optional<double> area;    // contact area, fraction of the pad (TUIO 2Dblb), if known
  std::optional<double> width;   // contact width and height, pad units, if known
  std::optional<double> height;
  // Contact ellipse angle, radians: its width axis turned from +u towards +v (TUIO
  // 2Dblb "a", after the receiver's swap/flip), if known.
  std::optional<double> angle;

  bool operator==(const Touch& o) const {
    return uid == o.uid && id == o.id && source == o.source && u == o.u && v == o.v &&
           du == o.du && dv == o.dv && area == o.area && width == o.width &&
           height == o.height && angle == o.angle;
  }
  bool operator!=(const Touch& o) const { return !(*this == o); }
};

// The touches alive at t_s, sorted by uid, and the latest filtered tilt.
struct TouchFrame {
  double t_s = 0;                  // seconds from the session's start
  std::vector<Touch> touches;      // sorted by uid (first sighting first)
  std::optional<double> tilt_rad;  // filtered device pitch, radians; none until known

  // Same touches and tilt (the time is not compared).
  bool sameState(const TouchFrame& o) const {
    return touches == o.touches && tilt_rad == o.tilt_rad;
  }
  // The touch with this uid, or nullptr.
  const Touch* find(std::int64_t uid) const {
    for (const Touch& t : touches)
      if (t.uid == uid) return &t;
    return nullptr;
  }
};

// A source of frames for a simulation loop. `latest(t)` returns every frame whose
// time is <= t that the caller has not yet taken, oldest first (possibly none).
// Sources are deterministic given the same calls, except live ones.
class TouchSource {
 public:
  virtual ~TouchSource() = default;
  virtual std::vector<TouchFrame> take(double t_s) = 0;
  // True once no frame will ever come again (end of a script or recording).
  virtual bool finished(double t_s) const = 0;
};

}  // namespace sticky::touch
