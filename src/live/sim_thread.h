// The live session's physics thread: steps the scene at its fixed rate against the
// receiver's clock, whatever the drawing does. Before each step it applies, in time
// order, every touch frame the receiver committed and every hot-key action the window
// posted (a key first on a tie, as the replay does); after the steps that were due
// it copies what drawing needs (draw_state.h) and hands it over. Only if the thread
// itself falls more than max_lag_s behind (a stall: the process was not scheduled)
// is the backlog dropped, and counted.
#pragma once

#include <atomic>
#include <exception>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "live/bounded_samples.h"
#include "live/draw_state.h"
#include "session/session.h"
#include "touch/tuio/tuio_receiver.h"

namespace sticky::live {

struct SimStats {
  double wall_s = 0;                 // from start() to stop()
  double sim_s = 0;                  // the scene's time at stop()
  std::uint64_t steps = 0;
  std::uint64_t steps_dropped = 0;
  std::uint64_t touch_frames = 0;    // frames taken from the receiver
  std::uint64_t actions = 0;         // hot-key actions applied
  std::uint64_t states_published = 0;
  BoundedSamples<float> lateness_ms{kLatenessSamples};  // per step: start of the step - its due time
  double capture_ms_mean = 0;        // captureDrawState, per published state
  double realTimeFactor(double dt) const { return wall_s > 0 ? static_cast<double>(steps) * dt / wall_s : 0; }
};

class SimThread {
 public:
  // on_frame sees every frame taken, on this thread, before the scene does.
  SimThread(session::Session& scene, touch::tuio::TuioReceiver& rx, double max_lag_s,
            std::function<void(const touch::TouchFrame&)> on_frame);
  ~SimThread();  // stops the thread
  SimThread(const SimThread&) = delete;
  SimThread& operator=(const SimThread&) = delete;

  // Copies the scene's state now (before start(): the first picture).
  void captureNow(DrawState& out);
  void start();   // the clock of the first step is now
  void stop();    // joins; rethrows an exception the thread ended with
  // A hot-key action from the window, stamped with the receiver's clock now and
  // written into the recording as a /sticky/key marker at that time.
  void post(const std::string& action, bool down);
  // Swaps the newest state into `front` if one came since the last call; also gives
  // the arrival time (receiver clock) of the oldest touch frame that had not reached
  // a handed-over state before (-1 if none).
  bool takeNewest(DrawState& front, double& input_arrival_s);
  // Waits up to timeout_s for a state takeNewest would return.
  void waitNewest(double timeout_s);
  bool failed() const { return failed_; }
  const SimStats& stats() const { return stats_; }  // complete after stop()

 private:
  struct Action {
    double t_s;
    std::string name;
    bool down;
  };
  void run();
  void publish();

  session::Session& scene_;
  touch::tuio::TuioReceiver& rx_;
  double max_lag_s_;
  std::function<void(const touch::TouchFrame&)> on_frame_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, failed_{false};
  std::vector<touch::TouchFrame> later_frames_;  // taken after the step's clock read: the next step's
  std::exception_ptr error_;  // what ended the thread (none: it ran to the end)

  std::mutex action_mu_;               // actions_, and the clock read that orders them
  std::vector<Action> actions_;

  std::mutex state_mu_;                // latest_, fresh_, pending_arrival_s_
  std::condition_variable state_cv_;
  RenderModelCache model_cache_;       // this thread's
  DrawState staging_, latest_;         // staging_ is this thread's; latest_ waits for the window
  bool fresh_ = false;
  double pending_arrival_s_ = -1;      // oldest input in a handed-over state not yet taken
  double local_arrival_s_ = -1;        // oldest input ingested since the last publish

  std::mutex sleep_mu_;
  std::condition_variable sleep_cv_;
  double t0_ = 0;
  SimStats stats_;
};

}  // namespace sticky::live
