// Replays a recording (sticky's own, or an `oscdump` capture) through the same
// TuioTracker the live receiver uses, giving the same frames.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "touch/touch_frame.h"
#include "touch/tuio/tuio_tracker.h"

namespace sticky::touch::tuio {

// The rate at which a capture without any time (every bundle stamped "immediately",
// as most TUIO senders do) is paced: one TUIO frame (an fseq message) per 1/60 s,
// the rate of common trackers (TuioPad, TUIOdroid, reacTIVision at 60 fps).
constexpr double kDefaultPaceHz = 60;

// Reads a recording line by line, on the session clock every reader must share:
// seconds from the /sticky/start tag if present, else from the first real time tag; a
// message tagged "immediately" (or 0) takes the previous message's time; time never
// runs backwards. A file with no real time tag at all is paced instead: time advances
// 1/pace_hz after each TUIO fseq message (*paced is set when given). Calls
// fn(t_s, message, line) for every message but /sticky/start; fn returns false to
// stop. Throws sticky::InputError (file, line, field) on a line
// that is not oscdump text.
// A last line cut short (a session killed mid-write: no newline at the end of the
// file) is skipped with a warning in `notes`, so the complete lines still replay.
// Lines longer than kMaxRecordingLine bytes are errors (memory stays bounded).
struct RecordingNotes {
  std::vector<std::string> warnings;  // "file:line: ..." for what was skipped
  int last_time_line = 0;             // line of the latest time tag (the session's end)
};
constexpr std::size_t kMaxRecordingLine = 1 << 20;
void readRecording(const std::string& path,
                   const std::function<bool(double t_s, const OscMessage& m, int line)>& fn,
                   RecordingNotes* notes = nullptr, double pace_hz = kDefaultPaceHz,
                   bool* paced = nullptr);

// The receiver settings a session ran with, as the /sticky/settings marker its
// recording keeps after /sticky/start: pairs of (name s, value i|d) for
// touch_timeout_s, flip_u, flip_v, swap_uv, tilt_axis, tilt_sign, tilt_alpha.
OscMessage settingsMarker(const TuioSettings& s);
// The settings of a recording's /sticky/settings marker applied over `base`
// (names it does not know are ignored), or nullopt when the recording has none.
// Throws sticky::InputError (file, line, field) on a malformed marker.
std::optional<TuioSettings> recordedSettings(const std::string& path, const TuioSettings& base);

struct ReplayResult {
  std::vector<TouchFrame> frames;
  TuioStats stats;
  double end_s = 0;  // session length: /sticky/end, else last message + touch timeout
  int end_line = 0;  // the line whose time tag sets end_s (for a budget error)
  std::vector<std::string> warnings;  // lines skipped (an incomplete last line)
  bool paced = false;   // the file had no time: frames paced at pace_hz (readRecording)
};

// Reads and replays `path`. Throws sticky::InputError (file, line, field) on a
// line that is not oscdump text. Times: from the /sticky/start tag if present,
// else from the first real time tag; a message tagged "immediately" (or 0, as
// oscdump prints bundles sent without a time) takes the previous message's time.
ReplayResult replayFile(const std::string& path, const TuioSettings& settings, double pace_hz = kDefaultPaceHz);

// A TouchSource over a replayed recording.
class ReplaySource : public TouchSource {
 public:
  explicit ReplaySource(ReplayResult r) : r_(std::move(r)) {}
  std::vector<TouchFrame> take(double t_s) override;
  bool finished(double t_s) const override { return next_ >= r_.frames.size() && t_s >= r_.end_s; }
  const ReplayResult& result() const { return r_; }

 private:
  ReplayResult r_;
  size_t next_ = 0;
};

}  // namespace sticky::touch::tuio
