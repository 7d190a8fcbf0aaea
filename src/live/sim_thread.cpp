#include "live/sim_thread.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace sticky::live {

SimThread::SimThread(session::Session& scene, touch::tuio::TuioReceiver& rx, double max_lag_s,
                     std::function<void(const touch::TouchFrame&)> on_frame)
    : scene_(scene), rx_(rx), max_lag_s_(max_lag_s), on_frame_(std::move(on_frame)) {}

SimThread::~SimThread() {
  try {
    stop();
  } catch (...) {
  }
}

void SimThread::captureNow(DrawState& out) { captureDrawState(scene_, stats_.steps, model_cache_, out); }

void SimThread::start() {
  t0_ = rx_.now();
  thread_ = std::thread([this] {
    try {
      run();
      stats_.wall_s = rx_.now() - t0_;
      stats_.sim_s = scene_.time();
    } catch (...) {  // any exception, kept whole for stop() to rethrow
      error_ = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lk(state_mu_);  // waitNewest must not miss it
      if (error_) failed_ = true;
    }
    state_cv_.notify_all();
  });
}

void SimThread::stop() {
  if (thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lk(sleep_mu_);
      stop_ = true;
    }
    sleep_cv_.notify_all();
    thread_.join();
  }
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void SimThread::post(const std::string& action, bool down) {
  std::lock_guard<std::mutex> lk(action_mu_);
  touch::tuio::OscMessage m;
  m.path = "/sticky/key";
  m.args = {touch::tuio::OscArg::str(action), touch::tuio::OscArg::i32(down ? 1 : 0)};
  actions_.push_back({rx_.now(), action, down});
  rx_.recordMarker(m);
}

bool SimThread::takeNewest(DrawState& front, double& input_arrival_s) {
  std::lock_guard<std::mutex> lk(state_mu_);
  input_arrival_s = -1;
  if (!fresh_) return false;
  std::swap(front, latest_);
  fresh_ = false;
  input_arrival_s = pending_arrival_s_;
  pending_arrival_s_ = -1;
  return true;
}

void SimThread::waitNewest(double timeout_s) {
  std::unique_lock<std::mutex> lk(state_mu_);
  state_cv_.wait_for(lk, std::chrono::duration<double>(timeout_s), [this] { return fresh_ || failed_.load(); });
}

void SimThread::publish() {
  const auto c0 = std::chrono::steady_clock::now();
  captureDrawState(scene_, stats_.steps, model_cache_, staging_);
  stats_.capture_ms_mean += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count();
  {
    std::lock_guard<std::mutex> lk(state_mu_);
    std::swap(staging_, latest_);
    fresh_ = true;
    if (local_arrival_s_ >= 0 && pending_arrival_s_ < 0) pending_arrival_s_ = local_arrival_s_;
  }
  local_arrival_s_ = -1;
  ++stats_.states_published;
  state_cv_.notify_all();
}

void SimThread::run() {
  const double dt = scene_.dt();
  double next_step = t0_;  // due time of the next step, receiver clock
  std::vector<Action> actions;
  constexpr int kMaxUnpublished = 5;
  int unpublished = 0;
  while (!stop_) {
    double now = rx_.now();
    if (now < next_step) {
      std::unique_lock<std::mutex> lk(sleep_mu_);
      sleep_cv_.wait_for(lk, std::chrono::duration<double>(next_step - now), [this] { return stop_.load(); });
      continue;
    }
    if (now - next_step > max_lag_s_) {  // a stall: drop the backlog beyond max_lag_s
      const auto skip = static_cast<std::uint64_t>((now - next_step - max_lag_s_) / dt) + 1;
      stats_.steps_dropped += skip;
      next_step += static_cast<double>(skip) * dt;
    }
    stats_.lateness_ms.push(static_cast<float>((now - next_step) * 1000.0));
    // Inputs up to the clock read under action_mu_: every action posted before it
    // is in `actions`, and the frames are those committed by then.
    double t_read;
    {
      std::lock_guard<std::mutex> lk(action_mu_);
      t_read = rx_.now();
      actions.swap(actions_);
    }
    // The receiver hands over every frame it has, also one that came after t_read: such
    // a frame waits for the next step, so frames and actions go in time order (an action
    // posted just after t_read is in the next step's list too).
    std::vector<touch::TouchFrame> frames;
    frames.swap(later_frames_);
    for (touch::TouchFrame& fr : rx_.take(t_read)) (fr.t_s <= t_read ? frames : later_frames_).push_back(std::move(fr));
    size_t a = 0, f = 0;
    while (a < actions.size() || f < frames.size()) {
      if (a < actions.size() && (f == frames.size() || actions[a].t_s <= frames[f].t_s)) {
        scene_.apply(actions[a].name, actions[a].down);
        ++stats_.actions, ++a;
      } else {
        on_frame_(frames[f]);
        scene_.ingest(frames[f]);
        if (local_arrival_s_ < 0) local_arrival_s_ = frames[f].t_s;
        ++stats_.touch_frames, ++f;
      }
    }
    actions.clear();
    scene_.step();
    ++stats_.steps;
    next_step += dt;
    // Hand over the newest state once the steps that were due are done (and at least
    // every kMaxUnpublished steps while catching up).
    if (rx_.now() < next_step || ++unpublished >= kMaxUnpublished) publish(), unpublished = 0;
  }
  if (stats_.states_published) stats_.capture_ms_mean /= static_cast<double>(stats_.states_published);
}

}  // namespace sticky::live
