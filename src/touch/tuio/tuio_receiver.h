// Live TUIO input: a UDP socket read on its own thread, feeding a TuioTracker; the
// simulation thread takes the committed frames. The network thread never waits on
// the simulation, and the simulation only takes a lock to move frames out.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "touch/touch_frame.h"
#include "touch/tuio/oscdump_format.h"
#include "touch/tuio/recorder.h"
#include "touch/tuio/tuio_tracker.h"

namespace sticky::touch::tuio {

struct ReceiverSettings {
  std::string bind_address = "127.0.0.1";  // IPv4 address to listen on; "0.0.0.0" for all
  int port = 3333;                         // TUIO's default UDP port; 0 = any free port
  std::vector<std::string> allow;          // sender IPs to accept; empty = everyone
  std::size_t max_packet_bytes = 16384;    // larger packets are dropped (TUIO's are < 2 KiB)
  std::string record_path;                 // if set, write an oscdump recording here
  std::uint64_t max_record_bytes = 1ull << 30;  // the recording's size budget (recorder.h)
  TuioSettings tuio;
};

class TuioReceiver : public TouchSource {
 public:
  // Binds the socket and starts the thread. Throws std::runtime_error naming the
  // address if it cannot bind, or the recording path if it cannot be written.
  explicit TuioReceiver(const ReceiverSettings& settings);
  ~TuioReceiver() override;  // stops the thread; closes the recording
  TuioReceiver(const TuioReceiver&) = delete;
  TuioReceiver& operator=(const TuioReceiver&) = delete;

  // Frames committed so far and not yet taken (t_s is ignored: live frames are
  // taken as they come).
  std::vector<TouchFrame> take(double t_s) override;
  bool finished(double) const override { return false; }

  // Seconds since the session started (the clock of the frames' t_s).
  double now() const;
  int port() const { return port_; }  // the port actually bound
  TuioStats stats() const;
  // Stops the thread, expires touches up to now and closes the recording.
  void stop();
  // Writes a marker of the session itself (a hot-key: /sticky/key) into the recording
  // at the current time. Markers never come from the network: a /sticky/... message
  // in a packet is dropped (counted as unknown) and not recorded.
  void recordMarker(const OscMessage& m);
  // Empty, or the recording's write error (recorder.h); valid after stop().
  std::string recordingError() const;
  // Messages not recorded because the recording reached max_record_bytes.
  std::uint64_t recordingDropped() const;

 private:
  void run();
  // kernel_drops: the socket's cumulative SO_RXQ_OVFL count with this packet (or -1).
  void onPacket(const std::uint8_t* data, std::size_t n, std::size_t wire_n,
                const std::string& sender_ip, const std::string& sender, long long kernel_drops);
  bool allowed(const std::string& ip) const;

  ReceiverSettings settings_;
  int fd_ = -1;
  int port_ = 0;
  TimeTag start_tag_ = 0;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;  // guards tracker_, recorder_, frames_
  TuioTracker tracker_;
  std::unique_ptr<Recorder> recorder_;
  std::vector<TouchFrame> frames_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace sticky::touch::tuio
