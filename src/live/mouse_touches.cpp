#include "live/mouse_touches.h"

#include <algorithm>
#include <cmath>

namespace sticky::live {

namespace {
double clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }
}  // namespace

int MouseTouches::nearestHeld(double u, double v) const {
  int best = -1;
  double best_d = s_.pick_radius;
  for (size_t i = 0; i < cursors_.size(); ++i) {
    if (!cursors_[i].held) continue;
    const double d = std::hypot(cursors_[i].u - u, cursors_[i].v - v);
    if (d <= best_d) best = static_cast<int>(i), best_d = d;
  }
  return best;
}

void MouseTouches::press(double u, double v, bool modifier, double t_s) {
  u = clamp01(u), v = clamp01(v);
  const int near = nearestHeld(u, v);
  if (near >= 0) {
    grabbed_ = near;
    return;  // picked up where it is: no change until it moves
  }
  MouseCursor c;
  c.id = next_id_++;
  c.u = u, c.v = v;
  c.held = modifier;
  c.t_s = t_s;
  cursors_.push_back(c);
  grabbed_ = static_cast<int>(cursors_.size()) - 1;
  ++version_;
}

void MouseTouches::move(double u, double v, double t_s) {
  if (grabbed_ < 0) return;
  u = clamp01(u), v = clamp01(v);
  MouseCursor& c = cursors_[static_cast<size_t>(grabbed_)];
  if (u == c.u && v == c.v) return;
  const double dt = t_s - c.t_s;
  c.du = dt > 1e-4 ? (u - c.u) / dt : 0.0;
  c.dv = dt > 1e-4 ? (v - c.v) / dt : 0.0;
  c.u = u, c.v = v, c.t_s = t_s;
  ++version_;
}

void MouseTouches::release(double) {
  if (grabbed_ < 0) return;
  MouseCursor& c = cursors_[static_cast<size_t>(grabbed_)];
  c.du = c.dv = 0;
  if (!c.held) cursors_.erase(cursors_.begin() + grabbed_);
  grabbed_ = -1;
  ++version_;
}

void MouseTouches::lift(double u, double v) {
  const int near = nearestHeld(clamp01(u), clamp01(v));
  if (near < 0) return;
  if (grabbed_ == near) grabbed_ = -1;
  else if (grabbed_ > near) --grabbed_;
  cursors_.erase(cursors_.begin() + near);
  ++version_;
}

void MouseTouches::clear() {
  if (cursors_.empty()) return;
  cursors_.clear();
  grabbed_ = -1;
  ++version_;
}

}  // namespace sticky::live
