// The mouse as a touch source (pad coordinates): a left drag is one finger; a click
// with the modifier held leaves a finger down, so several can be held; pressing on a
// held finger picks it up and moves it (it stays down on release); a right click on
// a held finger lifts it. Pure state: the live loop feeds it window events and sends
// its cursors on as TUIO (loopback_sender.h).
#pragma once

#include <cstdint>
#include <vector>

namespace sticky::live {

struct MouseCursor {
  std::int32_t id = 0;    // TUIO session id (unique within the mouse source)
  double u = 0, v = 0;    // pad position, [0, 1]^2, v down
  double du = 0, dv = 0;  // pad velocity, pad units / s (from the last two moves)
  bool held = false;      // stays down when the button is released
  double t_s = 0;         // time of the last move, s
};

struct MouseSettings {
  double pick_radius = 0.03;  // pad units: a press this close to a held finger grabs it
};

class MouseTouches {
 public:
  explicit MouseTouches(const MouseSettings& s = {}) : s_(s) {}

  // Left button down at (u, v); `modifier` held (Ctrl) makes a new finger stay down.
  void press(double u, double v, bool modifier, double t_s);
  // Cursor moved: moves the grabbed finger if the button is down.
  void move(double u, double v, double t_s);
  // Left button up: the grabbed finger lifts unless it is held.
  void release(double t_s);
  // Right click: lifts the held finger nearest (u, v) within the pick radius.
  void lift(double u, double v);
  void clear();  // lifts every finger

  const std::vector<MouseCursor>& cursors() const { return cursors_; }
  bool dragging() const { return grabbed_ >= 0; }
  // Increments whenever the cursors change (the sender sends a frame then).
  std::uint64_t version() const { return version_; }

 private:
  int nearestHeld(double u, double v) const;  // index into cursors_, or -1
  MouseSettings s_;
  std::vector<MouseCursor> cursors_;
  int grabbed_ = -1;  // index of the finger the button moves, -1 = none
  std::int32_t next_id_ = 1;
  std::uint64_t version_ = 0;
};

}  // namespace sticky::live
