#include "scenario/watching_operator.h"

#include <algorithm>
#include <cmath>

#include "scenario/operator_pad.h"

namespace sticky::scenario {

namespace {

// The operator's habits: what a person at the screen does without thinking.
constexpr double kSettleS = 0.8;        // let fingers come down before judging them
constexpr double kTiltRad = 18 * M_PI / 180;  // a firm tilt: past the deadzone (eq. 3.7)
constexpr double kFeltTiltSpeed = 0.05; // m/s the region is felt to rise per second of tilt
constexpr double kLookS = 0.5;          // after a tilt pulse: look before the next one
constexpr double kHeightTolM = 0.006;   // grasp height close enough
constexpr int kMaxPulses = 6;
constexpr double kProgressWindowS = 2.0;  // a push must gain this much in that time...
constexpr double kProgressMinM = 0.005;   // ...or the fingers are re-placed
constexpr double kTurnLimitRad = 35 * M_PI / 180;  // push direction turned this far: re-place...
constexpr double kTurnCheckM = 0.06;                // ...while the goal is farther than this
constexpr double kMisregSettleM = 0.04; // a fingertip this far from its touch's point once
                                        // the fingers came down: re-register
constexpr double kMisregM = 0.06;       // later (a push or a squeeze holds tips back), this far...
constexpr double kMisregS = 0.5;        // ...for this long
constexpr double kSteerRad = 20 * M_PI / 180;  // a push steers at most this far from where it began
constexpr double kSlipM = 0.02;         // fingertips rose this much more than the object: slipped
constexpr double kDropM = 0.02;         // carried object below this rise: dropped
constexpr double kLostM = 0.025;        // carried object this far (xy) from where it sat among
                                        // the fingertips: it left the grip
constexpr double kSetDownM = 0.004;     // lowered object this near its resting height: down
constexpr double kUprightM = 0.009;     // standing: its origin within this of its resting height
constexpr double kCloseSpeed = 0.03;    // m/s when closing and opening a pinch
constexpr double kReleaseWaitS = 1.0;   // after lifting the fingers: look again
constexpr double kCenterTimeoutS = 8.0; // longest centring scroll (0.8 m at the app's 0.1 m/s)
constexpr double kOnPadMargin = 0.05;   // touch-down points this far inside the pad's edges: on the pad

const char* kOrder[] = {"thumb", "index", "middle", "ring", "little"};

int robotFinger(const std::string& name) {
  for (int i = 0; i < 5; ++i)
    if (name == kOrder[i]) return i;
  return 0;
}

// v turned by a radians about z.
std::array<double, 2> turned(std::array<double, 2> v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

std::array<double, 2> unit(std::array<double, 2> v) {
  const double n = std::hypot(v[0], v[1]);
  return n > 1e-12 ? std::array<double, 2>{v[0] / n, v[1] / n} : std::array<double, 2>{1, 0};
}

}  // namespace

WatchingOperator::WatchingOperator(const TaskDef& task, double pad_rate_hz, EdgeScrollSettings edge,
                                   double tilt_alpha)
    : task_(task), edge_(edge), dt_s_(1.0 / pad_rate_hz), speed_m_s_(task.speed_m_s), tilt_filter_(tilt_alpha),
      squeeze_m_(task.squeeze_m) {}

const char* WatchingOperator::phaseName() const {
  static const char* names[] = {"wait", "center", "rise", "place", "settle", "push", "height", "close", "lift",
                                "carry", "lower", "open", "withdraw", "release", "check", "done"};
  return names[static_cast<int>(phase_)];
}

void WatchingOperator::enter(Phase p, double t) {
  phase_ = p;
  phase_t0_ = t;
}

bool WatchingOperator::retry(double t, int& count) {
  ++corrections_;
  if (++count > task_.retries) {
    gave_up_ = true;
    liftAll();
    tilt_raw_ = 0;
    enter(Phase::Done, t);
    return false;
  }
  return true;
}

std::map<std::string, std::array<double, 2>> WatchingOperator::slidePoints(const SeenPose& o, std::array<double, 2> d,
                                                                           double along) const {
  std::map<std::string, std::array<double, 2>> out;
  for (const auto& [name, f] : task_.fingers) {
    const double x = f[0] + along, y = f[1];
    out[name] = {o.x + d[0] * x - d[1] * y, o.y + d[1] * x + d[0] * y};
  }
  return out;
}

std::map<std::string, std::array<double, 2>> WatchingOperator::pinchPoints(const SeenPose& o, double out_m) const {
  // In the object's frame: turned by the yaw seen now, or from the close on by the yaw
  // seen as the fingers closed.
  const bool closed = phase_ >= Phase::Close && phase_ != Phase::Done;
  const double a = task_.fingers_in_object_frame ? (closed ? grip_yaw_ : o.yaw) : 0.0;
  const auto centre = turned(task_.grasp_center, a);
  std::map<std::string, std::array<double, 2>> out;
  for (const auto& [name, given] : task_.fingers) {
    const auto f = turned(given, a);
    const auto n = unit(f);
    out[name] = {o.x + centre[0] + f[0] + out_m * n[0], o.y + centre[1] + f[1] + out_m * n[1]};
  }
  return out;
}

std::array<double, 3> WatchingOperator::meanTip(const Observation& seen) const {
  std::array<double, 3> m{0, 0, 0};
  for (const auto& [name, f] : task_.fingers)
    for (size_t i = 0; i < 3; ++i) m[i] += seen.tips[static_cast<size_t>(robotFinger(name))][i];
  for (double& v : m) v /= static_cast<double>(task_.fingers.size());
  return m;
}

std::array<double, 2> WatchingOperator::offsetAmongTips(const SeenPose& o, const Observation& seen) const {
  const auto m = meanTip(seen);
  return {o.x - m[0], o.y - m[1]};
}

double WatchingOperator::tipHeight(const Observation& seen) const { return meanTip(seen)[2]; }

void WatchingOperator::beginCarry(double t, const SeenPose& o, const Observation& seen) {
  grip_offset_ = offsetAmongTips(o, seen);  // read by the lost-grip check (slides)
  near_since_ = -1;
  speed_m_s_ = task_.speed_m_s;
  phase_retries_ = 0;
  enter(Phase::Carry, t);
}

bool WatchingOperator::misregistered(const touch::Region& region, const Observation& seen, double limit_m) const {
  for (const auto& [name, f] : fingers_) {
    const auto w = touch::padToWorld(region, f.u, f.v);
    const auto& tip = seen.tips[static_cast<size_t>(f.robot)];
    if (std::sqrt((tip[0] - w[0]) * (tip[0] - w[0]) + (tip[1] - w[1]) * (tip[1] - w[1]) +
                  (tip[2] - w[2]) * (tip[2] - w[2])) > limit_m)
      return true;
  }
  return false;
}

void WatchingOperator::pressAll(const std::map<std::string, std::array<double, 2>>& world,
                                const touch::Region& region) {
  for (const char* name : kOrder) {  // registration order: thumb first
    auto it = world.find(name);
    if (it == world.end()) continue;
    Finger& f = fingers_[name];
    if (f.uid == 0) {
      f.uid = next_uid_++;
      f.id = next_id_++;
      f.robot = robotFinger(name);
      const auto p = touch::worldToPad(region, it->second[0], it->second[1]);
      f.u = std::clamp(p[0], 0.0, 1.0);
      f.v = std::clamp(p[1], 0.0, 1.0);
    }
    f.target = it->second;
  }
}

// Each finger steps toward its world target at the current speed; the fingers move
// together, by the largest common fraction that keeps every one inside the hold line.
void WatchingOperator::moveFingers(const touch::Region& region) {
  std::map<std::string, std::array<double, 2>> from, to;
  double k = 1;
  for (auto& [name, f] : fingers_) {
    const auto w = touch::padToWorld(region, f.u, f.v);
    const double dx = f.target[0] - w[0], dy = f.target[1] - w[1], dist = std::hypot(dx, dy);
    const double step = dist > 0 ? std::min(1.0, speed_m_s_ * dt_s_ / dist) : 0.0;
    from[name] = {f.u, f.v};
    to[name] = touch::worldToPad(region, w[0] + dx * step, w[1] + dy * step);
    if (edge_.enabled) k = std::min(k, fractionInside(from[name], to[name], edge_.hold));
  }
  for (auto& [name, f] : fingers_) {
    const auto& a = from[name];
    const auto& b = to[name];
    const double u = std::clamp(a[0] + k * (b[0] - a[0]), 0.0, 1.0), v = std::clamp(a[1] + k * (b[1] - a[1]), 0.0, 1.0);
    f.du = (u - f.u) / dt_s_;
    f.dv = (v - f.v) / dt_s_;
    f.u = u;
    f.v = v;
  }
}

// Presses the re-register hot-key and looks again only after wait_s.
void WatchingOperator::reregister(double t, double wait_s, std::vector<OperatorEvent>& out) {
  out.push_back({t, std::nullopt, "hotkey:reregister", true});
  ++reregistrations_;
  reregister_wait_ = t + wait_s;
}

// Opens each finger straight out from where it is, along its side of the pinch: the
// object may sit off its centre in the grip, and opening about its centre would sweep it.
void WatchingOperator::openFromHere(const touch::Region& region) {
  speed_m_s_ = kCloseSpeed;
  std::map<std::string, std::array<double, 2>> targets;
  for (const auto& [name, f] : fingers_) {
    const auto w = touch::padToWorld(region, f.u, f.v);
    // Along the finger's offset as it closed (turned by the yaw seen then, in the object frame).
    const auto n = unit(turned(task_.fingers.at(name), task_.fingers_in_object_frame ? grip_yaw_ : 0.0));
    const double out_m = task_.open_m + squeeze_m_;
    targets[name] = {w[0] + out_m * n[0], w[1] + out_m * n[1]};
  }
  pressAll(targets, region);
}

void WatchingOperator::decide(double t, const touch::Region& region, const Observation& seen,
                              std::vector<OperatorEvent>& out) {
  if (seen.t_s < 0 || phase_ == Phase::Done) return;
  const auto it = seen.objects.find(task_.object);
  if (it == seen.objects.end()) return;
  const SeenPose& o = it->second;
  const bool fresh = seen.t_s != seen_t_;
  seen_t_ = seen.t_s;
  const std::array<double, 2> to_goal{task_.goal[0] - o.x, task_.goal[1] - o.y};
  const double remaining = std::hypot(to_goal[0], to_goal[1]);
  // A slide pushes (fingers behind the object) or drags in a pinch along the table
  // (grip: pinch; grip: pin is a pinch pressed on the object's top that does not
  // close); a pick-and-place pinches and lifts.
  const bool slide = task_.kind == "slide";
  const bool push = slide && task_.grip == "push";

  // A finger not where its touch puts it (an errant touch took its place in the
  // registration): press the re-register hot-key, then give the hand time.
  if (!fingers_.empty() && phase_ != Phase::Place && phase_ != Phase::Settle && t > reregister_wait_ && fresh) {
    if (misregistered(region, seen, kMisregM)) {
      if (misreg_since_ < 0) misreg_since_ = t;
      if (t - misreg_since_ >= kMisregS) {
        reregister(t, 1.5, out);
        misreg_since_ = -1;
      }
    } else {
      misreg_since_ = -1;
    }
  }

  const Look l{t, region, seen, o, fresh, to_goal, remaining, slide, push, out};
  switch (phase_) {
    case Phase::Wait: onWait(l); break;
    case Phase::Center: onCenter(l); break;
    case Phase::Place: onPlace(l); break;
    case Phase::Settle: onSettle(l); break;
    case Phase::Push: onPush(l); break;
    case Phase::Height: onHeight(l); break;
    case Phase::Close: onClose(l); break;
    case Phase::Lift: onLift(l); break;
    case Phase::Carry: onCarry(l); break;
    case Phase::Lower: onLower(l); break;
    case Phase::Open: onOpen(l); break;
    case Phase::Withdraw: onWithdraw(l); break;
    case Phase::Release: onRelease(l); break;
    case Phase::Check: onCheck(l); break;
    case Phase::Rise: onRise(l); break;
    case Phase::Done: break;
  }
}

void WatchingOperator::onWait(const Look& l) {
  rest_z_ = l.o.z;
  enter(Phase::Center, l.t);
}

void WatchingOperator::onCenter(const Look& l) {
  // Bring the work onto the pad first, by edge scrolling with one finger (§3.5.3):
  // scroll toward the middle of the box round the object and the fingers' touch-down
  // points until every one of those lies well inside the pad. The finger moves in
  // the region's plane: the scene's region starts above the object.
  auto down = l.push ? slidePoints(l.o, unit(l.to_goal), -task_.approach_m) : pinchPoints(l.o, task_.open_m);
  down["__object"] = {l.o.x, l.o.y};
  std::array<double, 2> lo{1e9, 1e9}, hi{-1e9, -1e9};
  bool centred = true;
  for (const auto& [name, w] : down) {
    const auto q = touch::worldToPad(l.region, w[0], w[1]);
    centred = centred && insideBy(q, kOnPadMargin);
    for (size_t i = 0; i < 2; ++i) lo[i] = std::min(lo[i], q[i]), hi[i] = std::max(hi[i], q[i]);
  }
  const double du = 0.5 * (lo[0] + hi[0]) - 0.5, dv = 0.5 * (lo[1] + hi[1]) - 0.5;
  if (fingers_.empty()) {
    if (centred) {
      enter(Phase::Place, l.t);
      return;
    }
    if (!retry(l.t)) return;
    // Down near where the thumb is seen (the first touch drives the thumb, §3.3.1),
    // so it rises to the region's plane instead of sweeping across the scene; but
    // well inside the pad, so that only the drag reaches the edge margin.
    const auto q = touch::worldToPad(l.region, l.seen.tips[0][0], l.seen.tips[0][1]);
    const auto at = touch::padToWorld(l.region, std::clamp(q[0], 0.25, 0.75), std::clamp(q[1], 0.25, 0.75));
    pressAll({{"thumb", {at[0], at[1]}}}, l.region);
    center_dir_ = unit({du, dv});
    speed_m_s_ = task_.speed_m_s;
    return;
  }
  // Drag toward the edge the work lies beyond (the finger stops at the hold line and
  // dwells there while the region scrolls); lift once it is on the pad.
  // Also stop once the work's middle has passed the pad's (the box may not fit).
  const bool passed = du * center_dir_[0] + dv * center_dir_[1] <= 0;
  if (((centred || passed) && l.fresh) || l.t - phase_t0_ > kCenterTimeoutS) {
    liftAll();
    phase_retries_ = 0;
    enter(Phase::Place, l.t);
    return;
  }
  Finger& f = fingers_.begin()->second;
  const auto far = touch::padToWorld(l.region, 0.5 + center_dir_[0], 0.5 + center_dir_[1]);
  f.target = {far[0], far[1]};
}

void WatchingOperator::onPlace(const Look& l) {
  speed_m_s_ = task_.speed_m_s;
  if (l.push) {
    push_dir_ = unit(l.to_goal);
    pressAll(slidePoints(l.o, push_dir_, -task_.approach_m), l.region);
  } else {
    pressAll(pinchPoints(l.o, task_.open_m), l.region);
  }
  enter(Phase::Settle, l.t);
}

void WatchingOperator::onSettle(const Look& l) {
  if (!l.push && l.fresh) pressAll(pinchPoints(l.o, task_.open_m), l.region);
  if (l.t - phase_t0_ < kSettleS || !l.fresh) return;
  if (misregistered(l.region, l.seen, kMisregSettleM) && l.t > reregister_wait_) {
    reregister(l.t, kSettleS, l.out);
    phase_t0_ = l.t;  // settle again
    return;
  }
  pulses_ = 0;
  pulse_end_s_ = -1;
  enter(Phase::Height, l.t);
}

void WatchingOperator::onPush(const Look& l) {
  if (!l.fresh) return;
  const auto want = unit(l.to_goal);
  const double cross = push_dir_[0] * want[1] - push_dir_[1] * want[0];
  const double turn_rad = std::atan2(cross, push_dir_[0] * want[0] + push_dir_[1] * want[1]);
  // Near the goal a small sideways offset is a large angle: only far from it does a
  // turned direction mean the object got away from the fingers.
  if (l.remaining <= task_.stop_m || (std::abs(turn_rad) > kTurnLimitRad && l.remaining > kTurnCheckM)) {
    enter(Phase::Release, l.t);
    return;
  }
  // Steer toward the goal, but keep the hand's line of fingers near where it began.
  const double a = std::clamp(turn_rad, -kSteerRad, kSteerRad);
  const std::array<double, 2> d{push_dir_[0] * std::cos(a) - push_dir_[1] * std::sin(a),
                                push_dir_[0] * std::sin(a) + push_dir_[1] * std::cos(a)};
  speed_m_s_ = std::min(task_.speed_m_s, std::max(0.01, 2.0 * l.remaining));
  pressAll(slidePoints(l.o, d, std::min(task_.lead_m, l.remaining)), l.region);
  if (l.t - progress_t_ > kProgressWindowS) {
    if (progress_ref_ - l.remaining < kProgressMinM) {
      enter(Phase::Release, l.t);
      return;
    }
    progress_ref_ = l.remaining;
    progress_t_ = l.t;
  }
}

// Height: tilt pulses until the fingertips are at the grasp (push) height.
void WatchingOperator::onHeight(const Look& l) {
  if (l.fresh) pressAll(l.push ? slidePoints(l.o, push_dir_, -task_.approach_m) : pinchPoints(l.o, task_.open_m), l.region);
  if (l.t < pulse_end_s_) return;
  tilt_raw_ = 0;
  if (l.t < pulse_end_s_ + kLookS || !l.fresh) return;
  const double dz = task_.table_z_m + task_.grasp_z_m - tipHeight(l.seen);
  // Fingertips resting on the table are as low as they get (the region stops at
  // the table top, control_region.h z_min).
  const bool floor = dz < 0 && tipHeight(l.seen) < task_.table_z_m + 0.012;
  if (std::abs(dz) <= kHeightTolM || floor || pulses_ >= kMaxPulses) {
    if (l.push) {
      progress_ref_ = l.remaining;
      progress_t_ = l.t + task_.approach_m / task_.speed_m_s;  // the fingers first reach the object
      phase_retries_ = 0;
      enter(Phase::Push, l.t);
      return;
    }
    grip_yaw_ = l.o.yaw;  // the fingers close in the frame they have now
    enter(Phase::Close, l.t);
    pressAll(pinchPoints(l.o, -squeeze_m_), l.region);
    speed_m_s_ = kCloseSpeed;
    return;
  }
  tilt_raw_ = dz > 0 ? kTiltRad : -kTiltRad;
  pulse_end_s_ = l.t + std::max(0.08, std::abs(dz) / kFeltTiltSpeed);
  ++pulses_;
}

void WatchingOperator::onClose(const Look& l) {
  if (l.t - phase_t0_ < (task_.open_m + squeeze_m_) / kCloseSpeed + 0.4 || !l.fresh) return;
  grip_tip_z_ = tipHeight(l.seen);
  grip_obj_z_ = l.o.z;
  if (l.slide) {  // a pinch slide drags along the table: no lift
    beginCarry(l.t, l.o, l.seen);
    return;
  }
  tilt_raw_ = kTiltRad;
  enter(Phase::Lift, l.t);
}

void WatchingOperator::onLift(const Look& l) {
  if (!l.fresh) return;
  const double rise_o = l.o.z - grip_obj_z_, rise_t = tipHeight(l.seen) - grip_tip_z_;
  if (rise_o >= task_.lift_m) {
    tilt_raw_ = 0;
    beginCarry(l.t, l.o, l.seen);
  } else if (rise_t - rise_o > kSlipM || l.t - phase_t0_ > 5.0) {  // slipped: open, lower, grip deeper
    tilt_raw_ = 0;
    if (!retry(l.t)) return;
    squeeze_m_ += task_.squeeze_step_m;
    speed_m_s_ = kCloseSpeed;
    pressAll(pinchPoints(l.o, task_.open_m), l.region);
    pulses_ = 0;
    pulse_end_s_ = l.t + 0.6;  // let the fingers open before judging the height
    enter(Phase::Height, l.t);
  }
}

void WatchingOperator::onCarry(const Look& l) {
  if (!l.fresh) return;
  if (!l.slide && l.o.z - rest_z_ < kDropM) {  // dropped: let go and start again where it lies
    enter(Phase::Release, l.t);
    return;
  }
  // A dragged object no longer sits where it sat among the fingertips: it slid or
  // rolled out of the grip (the carry's targets follow the object seen, so a hand
  // that carried on would run away from it). Open, withdraw, let go and start
  // again. (A lifted object that slips falls: the drop check above. Its origin, at
  // its base, swings as it turns in the pinch, which this check would take for a
  // slip: on the pill-bottle pick-and-place it cost 7 of its 100 tuning seeds.)
  if (l.slide) {
    const auto now = offsetAmongTips(l.o, l.seen);
    if (std::hypot(now[0] - grip_offset_[0], now[1] - grip_offset_[1]) > kLostM) {
      tilt_raw_ = 0;
      openFromHere(l.region);
      enter(Phase::Open, l.t);
      return;
    }
  }
  if (l.remaining <= task_.stop_m) {
    if (near_since_ < 0) near_since_ = l.t;
    if (l.t - near_since_ >= 0.3 && l.slide) {
      openFromHere(l.region);
      enter(Phase::Open, l.t);
      return;
    }
    if (l.t - near_since_ >= 0.3) {
      tilt_raw_ = -kTiltRad;
      lower_last_z_ = l.o.z;
      enter(Phase::Lower, l.t);
      return;
    }
  } else {
    near_since_ = -1;
  }
  speed_m_s_ = std::min(task_.speed_m_s, std::max(0.01, 1.5 * l.remaining));
  std::map<std::string, std::array<double, 2>> targets;
  for (const auto& [name, f] : fingers_) {
    const auto w = touch::padToWorld(l.region, f.u, f.v);
    targets[name] = {w[0] + l.to_goal[0], w[1] + l.to_goal[1]};
  }
  pressAll(targets, l.region);
}

void WatchingOperator::onLower(const Look& l) {
  if (!l.fresh) return;
  // Down when near its resting height, or when it stops sinking near it (it stands
  // on the table, perhaps leaning on a finger).
  const bool stopped = lower_last_z_ - l.o.z < 0.0005 && l.o.z - rest_z_ < kUprightM;
  lower_last_z_ = l.o.z;
  if (l.o.z - rest_z_ <= kSetDownM || stopped || l.t - phase_t0_ > 4.0) {
    tilt_raw_ = 0;
    openFromHere(l.region);
    enter(Phase::Open, l.t);
  }
}

// Open (the fingers open from where they are), then up and away before letting go:
// lifted touches curl the fingers to their rest posture, which would sweep the object.
void WatchingOperator::onOpen(const Look& l) {
  if (l.t - phase_t0_ >= (task_.open_m + squeeze_m_) / kCloseSpeed + 0.2) {
    tilt_raw_ = kTiltRad;
    enter(Phase::Withdraw, l.t);
  }
}

void WatchingOperator::onWithdraw(const Look& l) {
  if (l.region.center[2] >= task_.table_z_m + task_.clear_z_m || l.t - phase_t0_ > 4.0) enter(Phase::Release, l.t);
}

void WatchingOperator::onRelease(const Look& l) {
  liftAll();
  tilt_raw_ = 0;
  enter(Phase::Check, l.t);
}

void WatchingOperator::onCheck(const Look& l) {
  if (l.t - phase_t0_ < kReleaseWaitS || !l.fresh) return;
  const bool upright = l.push || std::abs(l.o.z - rest_z_) < kUprightM;
  if (l.remaining <= task_.done_m && upright) {
    enter(Phase::Done, l.t);
    return;
  }
  if (!retry(l.t, restarts_)) return;
  // Start again from above: a region near the table would bring the fingers down
  // sideways into the object.
  if (l.region.center[2] < task_.table_z_m + task_.clear_z_m) {
    tilt_raw_ = kTiltRad;
    enter(Phase::Rise, l.t);
  } else {
    enter(Phase::Place, l.t);
  }
}

void WatchingOperator::onRise(const Look& l) {
  if (l.region.center[2] >= task_.table_z_m + task_.clear_z_m || l.t - phase_t0_ > 4.0) {
    tilt_raw_ = 0;
    enter(Phase::Place, l.t + 0.3);
  }
}

touch::TouchFrame WatchingOperator::snapshot(double t) const {
  std::vector<PadFinger> fingers;
  for (const auto& [name, f] : fingers_) fingers.push_back({f.uid, f.id, f.u, f.v, f.du, f.dv});
  return operatorFrame(t, fingers, tilt_);
}

std::vector<OperatorEvent> WatchingOperator::advance(double t_s, const touch::Region& region,
                                                     const Observation& seen) {
  std::vector<OperatorEvent> out;
  for (;;) {
    const double t = static_cast<double>(sample_) * dt_s_;
    if (t > t_s + 1e-12) break;
    ++sample_;
    decide(t, region, seen, out);
    moveFingers(region);
    tilt_ = tilt_filter_.update(tilt_raw_);
    pushIfChanged(out, last_, snapshot(t));
  }
  return out;
}

}  // namespace sticky::scenario
