// Scripted touch tracks: touches and tilt as keyframes in pad coordinates, sampled at
// a fixed rate (60 Hz, like a tablet) with linear interpolation. A scripted run reads
// the same TouchFrames a live run does.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "touch/tilt.h"
#include "touch/touch_frame.h"

namespace sticky::touch {

struct TrackKey {
  double t_s = 0;        // time from the start of the script, seconds
  double u = 0, v = 0;   // pad position, [0, 1]
};

// One finger: down at keys.front().t_s, up after keys.back().t_s.
struct TrackTouch {
  std::int32_t id = 0;              // session id reported in frames; unique in the track
  std::vector<TrackKey> keys;       // at least one, strictly increasing t_s
  std::optional<double> area;       // constant contact area, if the script gives one
};

struct TiltKey {
  double t_s = 0;
  double pitch_rad = 0;             // raw device pitch; frames carry it filtered (eq. 3.6)
};

struct TrackDef {
  std::vector<TrackTouch> touches;
  std::vector<TiltKey> tilt;        // strictly increasing t_s; empty = no tilt
  double rate_hz = 60.0;            // sampling rate of the simulated pad
  double tilt_alpha = 0.1;          // eq. 3.6 filter applied to the sampled pitch
  std::string source = "script";
  // Constant contact ellipses by touch id, for the touches the script gives one:
  // width and height in pad units (width along its axis), angle in radians from +u
  // towards +v (Touch::width, height, angle). Kept apart from TrackTouch so that
  // brace-initialised TrackTouch values stay complete.
  std::map<std::int32_t, std::array<double, 3>> ellipse;
};

// Throws std::invalid_argument naming the touch and key when the def is unusable
// (no keys, times not increasing, coordinates outside [0, 1], non-finite values).
void validateTrack(const TrackDef& def);

// Every frame of the track, in order: one each time the sampled state changes.
// Sample k is at t = k / rate_hz. Touch uids are assigned in order of first sample.
std::vector<TouchFrame> sampleTrack(const TrackDef& def);

// Time of the last sample at which anything changes (end of the script).
double trackEnd(const TrackDef& def);
// How many samples sampleTrack takes: rate_hz x (end + tilt settling), + 1. A double:
// a hostile rate and length overflow any integer (callers check it against a budget).
double trackSamples(const TrackDef& def);

// A TouchSource over a pre-sampled track.
class ScriptedTrack : public TouchSource {
 public:
  explicit ScriptedTrack(const TrackDef& def);
  std::vector<TouchFrame> take(double t_s) override;
  bool finished(double t_s) const override;
  const std::vector<TouchFrame>& frames() const { return frames_; }

 private:
  std::vector<TouchFrame> frames_;
  size_t next_ = 0;
  double end_s_ = 0;
};

}  // namespace sticky::touch
