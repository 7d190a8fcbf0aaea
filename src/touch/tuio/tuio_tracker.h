// The TUIO 1.1 state machine: turns OSC messages from any number of senders into
// committed TouchFrames. It knows nothing of sockets or files: the live receiver
// and the replay of a recording both feed it (sender, arrival time, message), so a
// replay reproduces a live session's frames exactly.
//
// Semantics (TUIO 1.1, profiles /tuio/2Dcur and /tuio/2Dblb):
// - `source NAME` names the source of the sender's following messages; touches are
//   kept per (sender address, source name), so two senders' session ids never mix.
// - `alive s...` gives the full set of live session ids; `set s x y X Y m ...`
//   (2Dcur) or `set s x y a w h f X Y A m r` (2Dblb) updates one; `fseq f` commits
//   the frame. Touches appear and vanish by alive-list differences.
// - fseq order per source and profile, in 32-bit serial arithmetic (so order is still
//   checked after fseq wraps past 2^31 - 1): f at or after the last is accepted (equal
//   when a sender splits a frame), f = -1 is a redundant frame and accepted, a jump
//   back by more than `restart_jump` is a sender restart (accepted, counted); other
//   late frames are dropped with everything pending for them, and counted.
// - Any message from a sender is a sign of life for all its touches. A sender silent
//   for touch_timeout_s is forgotten at exactly last_seen + timeout: its touches are
//   removed (counted as timeouts), and its sources and frame order with them.
// - State is bounded: at most max_senders senders and max_sources sources. A new one
//   beyond the cap evicts the least recently heard one, preferring one without
//   touches (counted: senders_evicted, sources_evicted), so a flood of new senders
//   or sources never locks a real device out. Source names are made valid UTF-8
//   and cut to max_source_name_bytes.
// - Accelerometer messages (/msaremote/accelerometer, /accxyz, /acxyz: three
//   numbers) give the device pitch, low-pass filtered (eq. 3.6).
// A message with the wrong argument types, a non-finite number or a coordinate
// outside [0, 1] is dropped and counted; it never changes state.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "touch/tilt.h"
#include "touch/touch_frame.h"
#include "touch/tuio/osc.h"

namespace sticky::touch::tuio {

struct TuioSettings {
  double touch_timeout_s = 2.0;  // forget a sender (and its touches) after this long without
                                 // traffic; 0 = never (senders are then only evicted by the cap)
  bool flip_u = false;           // u -> 1 - u (after swap)
  bool flip_v = false;           // v -> 1 - v (after swap)
  bool swap_uv = false;          // exchange u and v (a pad mounted sideways)
  int restart_jump = 100;        // fseq falling back by more than this is a sender restart
  std::size_t max_sources = 64;  // (sender, source name) pairs kept; a new one evicts the oldest
  std::size_t max_senders = 1024;  // sender addresses kept; a new one evicts the oldest
  std::size_t max_touches = 64;  // per source and frame: longer alive lists are refused
  std::size_t max_source_name_bytes = 128;  // longer TUIO source names are cut
  double max_speed = 1000;       // |X|, |Y| above this (pad units/s) are bad arguments
  TiltSettings tilt;             // accelerometer axis, sign and filter factor
};

// Counts of everything that happened to the input, printed at the end of a session.
struct TuioStats {
  std::uint64_t packets = 0;             // UDP packets received (live only)
  std::uint64_t messages = 0;            // OSC messages handled
  std::uint64_t frames_committed = 0;    // fseq commits accepted
  std::uint64_t frames_emitted = 0;      // TouchFrames produced (state changes)
  std::uint64_t dropped_malformed = 0;   // packets that are not valid OSC
  std::uint64_t dropped_oversized = 0;   // packets larger than the receive limit
  std::uint64_t dropped_unsupported = 0; // packets with argument types TUIO never sends
  std::uint64_t dropped_bad_args = 0;    // messages with wrong types, NaN/inf, out-of-range values
  std::uint64_t dropped_unknown = 0;     // messages to addresses or commands we do not handle
  std::uint64_t dropped_sender = 0;      // packets from senders not on the allow list
  std::uint64_t dropped_late = 0;        // late frames (fseq order)
  std::uint64_t dropped_kernel = 0;      // packets the kernel dropped before they were read
                                         // (socket queue full; live only, SO_RXQ_OVFL; known
                                         // when the next packet arrives)
  std::uint64_t restarts = 0;            // sender restarts detected
  std::uint64_t timeouts = 0;            // touches removed because their sender went silent
  std::uint64_t tilt_samples = 0;        // accelerometer messages accepted
  std::uint64_t senders_expired = 0;     // senders forgotten after touch_timeout_s of silence
  std::uint64_t senders_evicted = 0;     // senders forgotten to make room (max_senders)
  std::uint64_t sources_evicted = 0;     // sources forgotten to make room (max_sources)
  std::uint64_t touches_evicted = 0;     // touches removed with an evicted sender or source
  std::uint64_t senders = 0;             // senders known now
  std::uint64_t sources = 0;             // sources known now

  std::uint64_t dropped() const {
    return dropped_malformed + dropped_oversized + dropped_unsupported + dropped_bad_args +
           dropped_unknown + dropped_sender + dropped_late + dropped_kernel;
  }
  std::string summary() const;  // one line, "key=value ..." for the end of a session
};

class TuioTracker {
 public:
  explicit TuioTracker(const TuioSettings& settings = {});

  // Handles one message that arrived from `sender` ("ip:port") at t_s (seconds from
  // the session's start, non-decreasing; an earlier t is treated as the latest t).
  // Runs expire(t_s) first.
  void handle(const std::string& sender, double t_s, const OscMessage& m);
  // Removes the touches of senders silent for longer than the timeout, as of t_s.
  void expire(double t_s);

  // Frames produced since the last call, oldest first.
  std::vector<TouchFrame> takeFrames();
  // The state the application sees now.
  const TouchFrame& current() const { return current_; }
  TuioStats& stats() { return stats_; }
  const TuioStats& stats() const { return stats_; }
  const TuioSettings& settings() const { return settings_; }

 private:
  struct Pending {  // what a profile's frame has collected before its fseq
    std::optional<std::vector<std::int32_t>> alive;
    std::map<std::int32_t, Touch> sets;  // cursor sets: position and velocity
    std::map<std::int32_t, std::array<double, 4>> blobs;  // blob sets: area, width, height, angle
  };
  struct Profile {
    Pending pending;
    std::optional<std::int32_t> last_fseq;
  };
  struct Source {
    std::string sender;
    std::string name;
    double last_seen_s = 0;
    Profile cur, blb;
    std::map<std::int32_t, Touch> touches;     // committed, by session id (position known)
    std::vector<std::int32_t> alive_no_pos;    // alive ids not yet given a position
    std::map<std::int32_t, std::array<double, 4>> blob_info;  // area, width, height, angle
  };
  struct Sender {
    double last_seen_s = 0;
    std::string source_name;  // current source name for this sender's messages
    std::vector<std::string> source_keys;  // keys of its entries in sources_
  };
  using SourceMap = std::map<std::string, Source>;

  // The sender's entry, made (evicting if full) when new; marks it seen at t_s.
  Sender& touchSender(const std::string& addr, double t_s);
  // The source entry for the sender's current source name, made (evicting if full).
  SourceMap::iterator touchSource(const std::string& addr, Sender& snd, double t_s);
  // Forgets a sender and its sources; returns the number of touches removed.
  std::size_t removeSender(const std::string& addr);
  // Forgets one source; returns the number of touches removed.
  std::size_t removeSource(SourceMap::iterator it);
  bool hasTouches(const Sender& snd) const;
  void updateGauges();

  void handleProfile(Source& src, bool blob, const OscMessage& m, double t_s);
  bool commit(Source& src, bool blob, std::int32_t fseq);
  void handleAccel(const OscMessage& m, double t_s);
  void publish(double t_s);
  bool mapPoint(double x, double y, double X, double Y, Touch& out) const;

  TuioSettings settings_;
  TuioStats stats_;
  TiltFilter tilt_filter_;
  std::optional<double> tilt_;
  std::map<std::string, Sender> senders_;
  std::set<std::pair<double, std::string>> senders_by_seen_;  // (last_seen_s, address)
  SourceMap sources_;  // key: sender + '\n' + source name
  std::int64_t next_uid_ = 1;
  double now_s_ = 0;
  TouchFrame current_;
  std::vector<TouchFrame> out_;
};

}  // namespace sticky::touch::tuio
