#include "scenario/scripted_operator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scenario/operator_pad.h"
#include "touch/region.h"

namespace sticky::scenario {

namespace {
double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

const char* kStrokeFinger = "__stroke";
const char* kTapFinger = "__tap";
}  // namespace

ScriptedOperator::ScriptedOperator(const std::vector<Step>& steps, double rate_hz, double tilt_alpha,
                                   ObjectLocator locate, EdgeScrollSettings edge)
    : steps_(steps), locate_(std::move(locate)), edge_(edge), dt_s_(1.0 / rate_hz),
      tilt_filter_(tilt_alpha) {}

std::map<std::string, std::array<double, 2>> ScriptedOperator::moveTargets(
    const touch::Region& region) const {
  std::map<std::string, std::array<double, 2>> out;
  for (const auto& [name, w] : motion_.target_world) {
    // A lifted finger stays lifted: the world target is on the floor plane, the height
    // the finger was raised to is kept as the same pad-v offset.
    const auto p = touch::worldToPad(region, w[0], w[1]);
    out[name] = {p[0], p[1] + fingers_.at(name).raise_dv};
  }
  return out;
}

bool ScriptedOperator::holdForScroll(double t, const touch::Region& region) {
  if (motion_.reach >= 1) return false;  // every target was on the pad from the start
  if (!motion_.scrolling) {
    motion_.scrolling = true;
    motion_.scroll_t0 = t;
  }
  const auto targets = moveTargets(region);
  bool clear = true;
  for (const auto& [name, p] : targets) clear = clear && insideBy(p, edge_.clear);
  if (!clear) return t - motion_.scroll_t0 < edge_.timeout_s;  // on timeout: left at the hold line
  for (const auto& [name, p] : targets) {  // one sample's jump out of the margin, onto the targets
    fingers_[name].u = p[0];
    fingers_[name].v = p[1];
  }
  return false;
}

void ScriptedOperator::press(const std::string& name, double u, double v) {
  Finger f;
  auto it = fingers_.find(name);
  if (it != fingers_.end()) f = it->second;  // pressing again moves it
  else {
    f.uid = next_uid_++;
    f.id = next_id_++;
  }
  f.u = clamp01(u);
  f.v = clamp01(v);
  fingers_[name] = f;
}

// A step's first sample: instantaneous steps act here; timed ones note where their
// fingers start and where they go.
void ScriptedOperator::begin(const Step& s, double t, const touch::Region& region,
                             std::vector<OperatorEvent>& out) {
  motion_ = Motion{};
  // World xy of a step point: as given, or relative to where its object is now.
  auto world = [&](const std::string& finger, const std::array<double, 2>& p) {
    auto on = s.on_object.find(finger);
    if (on == s.on_object.end()) return p;
    const auto at = locate_ ? locate_(on->second) : std::nullopt;
    if (!at) throw std::runtime_error("the operator cannot find object '" + on->second + "'");
    return std::array<double, 2>{(*at)[0] + p[0], (*at)[1] + p[1]};
  };
  auto pad = [&](const std::array<double, 2>& w) {
    const auto p = touch::worldToPad(region, w[0], w[1]);
    return std::array<double, 2>{clamp01(p[0]), clamp01(p[1])};
  };
  switch (s.kind) {
    case Step::Down:
      for (const auto& [name, w] : s.points) {
        const auto p = pad(world(name, w));
        press(name, p[0], p[1]);
      }
      break;
    case Step::Up:
      for (const auto& name : s.fingers) fingers_.erase(name);
      break;
    case Step::Move: {
      for (const auto& [name, w] : s.points) {
        auto it = fingers_.find(name);
        if (it == fingers_.end()) continue;  // not down: nothing to move
        motion_.from[name] = {it->second.u, it->second.v};
        motion_.target_world[name] = world(name, w);
      }
      // Without edge scrolling a target beyond the pad is clamped to the edge. With it,
      // the fingers go straight toward their targets and stop together where the first
      // of them meets the hold line; holdForScroll then waits for the region.
      const auto targets = moveTargets(region);
      motion_.reach = 1;
      if (edge_.enabled)
        for (const auto& [name, p] : targets)
          motion_.reach = std::min(motion_.reach, fractionInside(motion_.from[name], p, edge_.hold));
      for (const auto& [name, p] : targets) {
        const auto& a = motion_.from[name];
        const double k = motion_.reach;
        motion_.to[name] = k < 1 ? std::array<double, 2>{clamp01(a[0] + k * (p[0] - a[0])),
                                                         clamp01(a[1] + k * (p[1] - a[1]))}
                                 : std::array<double, 2>{clamp01(p[0]), clamp01(p[1])};
      }
      break;
    }
    case Step::Raise:
      for (const auto& name : s.fingers) {
        auto it = fingers_.find(name);
        if (it == fingers_.end()) continue;
        motion_.from[name] = {it->second.u, it->second.v};
        // Up on the pad (smaller v) raises: dz metres is dz / (2 b) pad units.
        const double v = clamp01(it->second.v - s.dz_m / (2.0 * region.half_y));
        it->second.raise_dv += v - it->second.v;
        motion_.to[name] = {it->second.u, v};
      }
      break;
    case Step::Rotate:
      for (const auto& name : s.fingers) {
        auto it = fingers_.find(name);
        if (it == fingers_.end()) continue;
        motion_.from[name] = {it->second.u, it->second.v};
      }
      break;
    case Step::Tap: {
      const auto p = pad(s.path[0]);
      press(kTapFinger, p[0], p[1]);
      break;
    }
    case Step::Stroke: {
      const auto p = pad(s.path[0]);
      press(kStrokeFinger, p[0], p[1]);
      break;
    }
    case Step::Mode:
      out.push_back({t, std::nullopt, "mode:" + s.mode, true});
      break;
    case Step::Hotkey:
      out.push_back({t, std::nullopt, "hotkey:" + s.hotkey, s.on});
      break;
    case Step::Tilt:
      tilt_from_ = tilt_raw_.value_or(0.0);
      break;
    case Step::Wait:
      break;
  }
}

// The running step at fraction `frac` in [0, 1] of its duration.
void ScriptedOperator::apply(const Step& s, double frac, const touch::Region& region) {
  switch (s.kind) {
    case Step::Move:
    case Step::Raise:
      for (const auto& [name, from] : motion_.from) {
        Finger& f = fingers_[name];
        const auto& to = motion_.to[name];
        f.u = from[0] + (to[0] - from[0]) * frac;
        f.v = from[1] + (to[1] - from[1]) * frac;
      }
      break;
    case Step::Rotate: {
      const double a = s.angle_rad * frac, ca = std::cos(a), sa = std::sin(a);
      for (const auto& [name, from] : motion_.from) {
        const auto w = touch::padToWorld(region, from[0], from[1]);
        const double x = w[0] - s.about[0], y = w[1] - s.about[1];
        const auto p = touch::worldToPad(region, s.about[0] + ca * x - sa * y, s.about[1] + sa * x + ca * y);
        Finger& f = fingers_[name];
        f.u = clamp01(p[0]);
        f.v = clamp01(p[1]);
      }
      break;
    }
    case Step::Stroke: {
      // Constant speed along the polyline (world length).
      double total = 0;
      std::vector<double> seg;
      for (size_t i = 0; i + 1 < s.path.size(); ++i) {
        seg.push_back(std::hypot(s.path[i + 1][0] - s.path[i][0], s.path[i + 1][1] - s.path[i][1]));
        total += seg.back();
      }
      double d = frac * total;
      std::array<double, 2> w = s.path.back();
      for (size_t i = 0; i < seg.size(); ++i) {
        if (d <= seg[i] || i + 1 == seg.size()) {
          const double k = seg[i] > 0 ? std::min(d / seg[i], 1.0) : 1.0;
          w = {s.path[i][0] + (s.path[i + 1][0] - s.path[i][0]) * k,
               s.path[i][1] + (s.path[i + 1][1] - s.path[i][1]) * k};
          break;
        }
        d -= seg[i];
      }
      const auto p = touch::worldToPad(region, w[0], w[1]);
      Finger& f = fingers_[kStrokeFinger];
      f.u = clamp01(p[0]);
      f.v = clamp01(p[1]);
      break;
    }
    case Step::Tilt:
      tilt_raw_ = *tilt_from_ + (s.pitch_rad - *tilt_from_) * frac;
      break;
    default:
      break;
  }
}

touch::TouchFrame ScriptedOperator::snapshot(double t) const {
  std::vector<PadFinger> fingers;
  for (const auto& [name, f] : fingers_) fingers.push_back({f.uid, f.id, f.u, f.v, f.du, f.dv});
  return operatorFrame(t, fingers, tilt_);
}

std::vector<OperatorEvent> ScriptedOperator::advance(double t_s, const touch::Region& region) {
  std::vector<OperatorEvent> out;
  for (;;) {
    const double t = static_cast<double>(sample_) * dt_s_;
    if (t > t_s + 1e-12) break;
    ++sample_;
    std::map<std::string, std::array<double, 2>> before;
    for (const auto& [n, f] : fingers_) before[n] = {f.u, f.v};
    // Run every step that starts or continues at this sample.
    while (step_ < steps_.size()) {
      const Step& s = steps_[step_];
      if (!step_started_) {
        step_started_ = true;
        step_t0_ = t;
        begin(s, t, region, out);
      }
      const double dur = s.duration_s;
      const double frac = dur > 0 ? std::min((t - step_t0_) / dur, 1.0) : 1.0;
      apply(s, frac, region);
      if (frac < 1.0 - 1e-12) break;  // continues at the next sample
      if (s.kind == Step::Move && holdForScroll(t, region)) break;
      // A tap and a stroke end by lifting their finger at the step's end.
      if (s.kind == Step::Tap) fingers_.erase(kTapFinger);
      if (s.kind == Step::Stroke) fingers_.erase(kStrokeFinger);
      ++step_;
      step_started_ = false;
      end_s_ = t;
      if (dur > 0) break;  // the next step starts at the next sample
    }
    for (auto& [n, f] : fingers_) {
      auto it = before.find(n);
      if (it == before.end()) continue;
      f.du = (f.u - it->second[0]) / dt_s_;
      f.dv = (f.v - it->second[1]) / dt_s_;
    }
    if (tilt_raw_) tilt_ = tilt_filter_.update(*tilt_raw_);
    pushIfChanged(out, last_, snapshot(t));
  }
  return out;
}

}  // namespace sticky::scenario
