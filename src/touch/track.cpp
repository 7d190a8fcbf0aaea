#include "touch/track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sticky::touch {

namespace {

bool finite(double x) { return std::isfinite(x); }

// Index of the key segment holding t: keys[i].t <= t <= keys[i+1].t.
size_t segmentAt(const std::vector<TrackKey>& keys, double t) {
  size_t i = 0;
  while (i + 2 < keys.size() && keys[i + 1].t_s < t) ++i;
  return i;
}

}  // namespace

void validateTrack(const TrackDef& def) {
  if (!(def.rate_hz > 0) || !finite(def.rate_hz) || def.rate_hz > 10000)
    throw std::invalid_argument("rate_hz must be in (0, 10000]");
  if (!(def.tilt_alpha > 0 && def.tilt_alpha <= 1))
    throw std::invalid_argument("tilt_alpha must be in (0, 1]");
  for (size_t i = 0; i < def.touches.size(); ++i) {
    const TrackTouch& tt = def.touches[i];
    const std::string where = "touches[" + std::to_string(i) + "]";
    if (tt.keys.empty()) throw std::invalid_argument(where + ".keys: needs at least one key");
    for (size_t k = 0; k < tt.keys.size(); ++k) {
      const TrackKey& key = tt.keys[k];
      const std::string kw = where + ".keys[" + std::to_string(k) + "]";
      if (!finite(key.t_s) || key.t_s < 0) throw std::invalid_argument(kw + ".t: must be >= 0");
      if (!finite(key.u) || key.u < 0 || key.u > 1)
        throw std::invalid_argument(kw + ".u: must be in [0, 1]");
      if (!finite(key.v) || key.v < 0 || key.v > 1)
        throw std::invalid_argument(kw + ".v: must be in [0, 1]");
      if (k > 0 && !(key.t_s > tt.keys[k - 1].t_s))
        throw std::invalid_argument(kw + ".t: times must increase");
    }
    if (tt.area && (!finite(*tt.area) || *tt.area < 0 || *tt.area > 1))
      throw std::invalid_argument(where + ".area: must be in [0, 1]");
    if (auto e = def.ellipse.find(tt.id); e != def.ellipse.end() &&
        (!finite(e->second[0]) || e->second[0] <= 0 || e->second[0] > 1 || !finite(e->second[1]) ||
         e->second[1] <= 0 || e->second[1] > 1 || !finite(e->second[2])))
      throw std::invalid_argument(where + ".ellipse: width and height must be in (0, 1], the angle finite");
    for (size_t j = 0; j < i; ++j)
      if (def.touches[j].id == tt.id)
        throw std::invalid_argument(where + ".id: duplicate id " + std::to_string(tt.id));
  }
  for (size_t k = 0; k < def.tilt.size(); ++k) {
    const std::string kw = "tilt[" + std::to_string(k) + "]";
    if (!finite(def.tilt[k].t_s) || def.tilt[k].t_s < 0)
      throw std::invalid_argument(kw + ".t: must be >= 0");
    if (!finite(def.tilt[k].pitch_rad) || std::fabs(def.tilt[k].pitch_rad) > M_PI)
      throw std::invalid_argument(kw + ".pitch: must be in [-pi, pi]");
    if (k > 0 && !(def.tilt[k].t_s > def.tilt[k - 1].t_s))
      throw std::invalid_argument(kw + ".t: times must increase");
  }
}

double trackEnd(const TrackDef& def) {
  double end = 0;
  for (const TrackTouch& tt : def.touches) end = std::max(end, tt.keys.back().t_s);
  if (!def.tilt.empty()) end = std::max(end, def.tilt.back().t_s);
  // The state changes once more at the first sample after the last key (lift-off),
  // and the tilt filter keeps settling; a few samples past the end cover the former.
  return end + 2.0 / def.rate_hz;
}

double trackSamples(const TrackDef& def) {
  const double dt = 1.0 / def.rate_hz;
  // Samples run to the end plus time for the tilt filter to settle within 1e-6 rad.
  double settle_s = 0;
  if (!def.tilt.empty() && def.tilt_alpha < 1)
    settle_s = std::ceil(std::log(1e-6) / std::log1p(-def.tilt_alpha)) * dt;
  return std::ceil((trackEnd(def) + settle_s) / dt) + 1;
}

std::vector<TouchFrame> sampleTrack(const TrackDef& def) {
  validateTrack(def);
  const double dt = 1.0 / def.rate_hz;
  const double samples = trackSamples(def);
  // A last guard for callers that skipped the budget check (scenario files check it).
  if (!(samples <= 1e9)) throw std::invalid_argument("the track needs more than 1e9 samples");
  const long n_samples = static_cast<long>(samples);

  std::vector<std::int64_t> uid(def.touches.size(), -1);
  std::int64_t next_uid = 1;
  TiltFilter filter(def.tilt_alpha);
  std::vector<TouchFrame> frames;
  TouchFrame prev;
  for (long k = 0; k < n_samples; ++k) {
    const double t = static_cast<double>(k) * dt;
    TouchFrame f;
    f.t_s = t;
    // Touch ordering by uid = order of first sighting; ties by position in the def.
    for (size_t i = 0; i < def.touches.size(); ++i) {
      const TrackTouch& tt = def.touches[i];
      if (t < tt.keys.front().t_s || t > tt.keys.back().t_s + 1e-12) continue;
      if (uid[i] < 0) uid[i] = next_uid++;
      Touch touch;
      touch.uid = uid[i];
      touch.id = tt.id;
      touch.source = def.source;
      touch.area = tt.area;
      if (auto e = def.ellipse.find(tt.id); e != def.ellipse.end()) {
        touch.width = e->second[0];
        touch.height = e->second[1];
        touch.angle = e->second[2];
      }
      if (tt.keys.size() == 1) {
        touch.u = tt.keys[0].u;
        touch.v = tt.keys[0].v;
      } else {
        const size_t s = segmentAt(tt.keys, t);
        const TrackKey& a = tt.keys[s];
        const TrackKey& b = tt.keys[s + 1];
        const double span = b.t_s - a.t_s;
        const double w = std::clamp((t - a.t_s) / span, 0.0, 1.0);
        touch.u = a.u + (b.u - a.u) * w;
        touch.v = a.v + (b.v - a.v) * w;
        touch.du = (b.u - a.u) / span;
        touch.dv = (b.v - a.v) / span;
      }
      f.touches.push_back(touch);
    }
    std::sort(f.touches.begin(), f.touches.end(),
              [](const Touch& a, const Touch& b) { return a.uid < b.uid; });
    if (!def.tilt.empty() && t >= def.tilt.front().t_s) {
      double raw = def.tilt.back().pitch_rad;
      for (size_t j = 0; j + 1 < def.tilt.size(); ++j) {
        if (t <= def.tilt[j + 1].t_s) {
          const double w = (t - def.tilt[j].t_s) / (def.tilt[j + 1].t_s - def.tilt[j].t_s);
          raw = def.tilt[j].pitch_rad + (def.tilt[j + 1].pitch_rad - def.tilt[j].pitch_rad) * w;
          break;
        }
      }
      f.tilt_rad = filter.update(raw);
    }
    if (frames.empty() ? (!f.touches.empty() || f.tilt_rad) : !f.sameState(prev)) {
      frames.push_back(f);
      prev = f;
    }
  }
  return frames;
}

ScriptedTrack::ScriptedTrack(const TrackDef& def) : frames_(sampleTrack(def)) {
  end_s_ = frames_.empty() ? 0.0 : frames_.back().t_s;
}

std::vector<TouchFrame> ScriptedTrack::take(double t_s) {
  std::vector<TouchFrame> out;
  while (next_ < frames_.size() && frames_[next_].t_s <= t_s) out.push_back(frames_[next_++]);
  return out;
}

bool ScriptedTrack::finished(double t_s) const { return next_ >= frames_.size() && t_s >= end_s_; }

}  // namespace sticky::touch
