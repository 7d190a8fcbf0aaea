// The teleoperation application as a session: a TeleopApp on a scenario's robot scene
// at its 50 Hz control rate, with the hot-keys re-register fingers, control region
// height, pause and reset. Touches reach the app as the latest frame per control step,
// stamped with the step's time. A scene with a towel has it here, stepped in every
// physics step (scenario/towel.h); reset lays it down afresh. The session also keeps
// what the teleop measures need over a run: the objects' start poses, the stall run
// and the largest IK error.
#pragma once

#include <map>
#include <memory>

#include "scenario/cloth_measures.h"
#include "scenario/scenario_def.h"
#include "scenario/towel.h"
#include "session/session.h"
#include "teleop/teleop_app.h"

namespace sticky::session {

class TeleopSession : public Session {
 public:
  explicit TeleopSession(const scenario::ScenarioDef& def);

  double dt() const override { return app_->settings().ik.dt_s; }
  double time() const override { return app_->time(); }
  void ingest(const touch::TouchFrame& f) override;
  void step() override;
  bool apply(const std::string& action, bool down) override;
  const std::vector<KeyBinding>& keys() const override { return keys_; }
  bool command(const std::string& command, bool on) override;
  const mjModel* model() override { return app_->model(); }
  const mjData* data() override { return app_->data(); }
  render::Overlay overlay() override;
  scenario::StatusLines status() const override;
  touch::Region region() const override { return app_->region().region; }
  render::CameraDef camera() const override { return def_.camera; }
  double measure(const scenario::Criterion& c) override;
  std::string traceHeader() const override;
  std::string traceAfterStep() override { return app_->traceLine(); }
  void saveScene(const std::string& path) const override;  // the composed scene at the start pose
  void report(scenario::RunResult& r) const override;
  std::optional<scenario::Observation> observe() const override;
  scenario::EdgeScrollSettings edgeScroll() const override;

  const teleop::TeleopApp& app() const { return *app_; }
  const scenario::Towel* towel() const { return towel_.get(); }
  bool paused() const { return paused_; }

 private:
  struct ObjectStart {
    int body = -1;
    std::array<double, 3> pos{};  // world, m
    double com_z = 0;             // the body's centre of mass height, world m
    double yaw = 0;               // about world z, rad
  };
  // Run-long bookkeeping of the IK measures, over the control steps taken since the
  // start (steps: also the clock that stamps the frames, time = steps dt).
  struct Tracker {
    double stall_run_s = 0, longest_stall_s = 0;
    // Steps whose solve ended on a refused iteration (IkData::refused): every trial
    // raised the tip error, so the tips may have stayed off target without a stall.
    double refused_run_s = 0, longest_refused_s = 0;
    long steps = 0, stalled_steps = 0, refused_steps = 0;
    double max_ik_error = 0;  // over steps with a finger active, m
    double stallFraction() const { return steps > 0 ? static_cast<double>(stalled_steps) / steps : 0.0; }
    double refusedFraction() const { return steps > 0 ? static_cast<double>(refused_steps) / steps : 0.0; }
  };
  void start();  // a new app (and towel) at the start pose; the trackers afresh
  double objectMeasure(const scenario::Criterion& c) const;

  scenario::ScenarioDef def_;
  teleop::TeleopSettings settings_;
  std::unique_ptr<teleop::TeleopApp> owner_;  // after a reset: the first app, which owns the model
  std::unique_ptr<teleop::TeleopApp> app_;    // the running app (on owner_'s model after a reset)
  std::unique_ptr<scenario::Towel> towel_;    // the scene's towel, hooked into app_ (or none)
  scenario::ClothBaseline towel_base_;        // the towel at the start
  std::map<std::string, ObjectStart> objects_;  // the scene's objects at the start, by name
  std::vector<render::Overlay::Rect> goals_;    // each object goal's tolerance square
  Tracker tracker_;
  std::vector<KeyBinding> keys_;
  touch::TouchFrame latest_;
  bool fresh_ = false;   // a frame came since the last step
  bool paused_ = false;
};

}  // namespace sticky::session
