// The teleoperation application as a live scene: a TeleopApp on a scenario's robot
// scene at its 50 Hz control rate, with the hot-keys re-register fingers, control
// region height, pause and reset. Touches reach it as the latest frame per step.
// A scene with a towel has it here too, stepped in every physics step as in
// `sticky run` (scenario/towel.h); reset lays it down afresh.
#pragma once

#include <memory>

#include "live/live_scene.h"
#include "scenario/scenario_def.h"
#include "scenario/towel.h"
#include "teleop/teleop_app.h"

namespace sticky::live {

class TeleopScene : public LiveScene {
 public:
  explicit TeleopScene(const scenario::ScenarioDef& def);

  double dt() const override { return app_->settings().ik.dt_s; }
  double time() const override { return app_->time(); }
  void ingest(const touch::TouchFrame& f) override;
  void step() override;
  bool apply(const std::string& action, bool down) override;
  const std::vector<KeyBinding>& keys() const override { return keys_; }
  mjModel* model() override;
  const mjData* data() override { return app_->data(); }
  render::Overlay overlay() override;
  std::vector<std::pair<std::string, std::string>> status() const override;
  touch::Region region() const override { return app_->region().region; }
  render::CameraDef camera() const override { return def_.camera; }

  const teleop::TeleopApp& app() const { return *app_; }
  const scenario::Towel* towel() const { return towel_.get(); }
  bool paused() const { return paused_; }

 private:
  scenario::ScenarioDef def_;
  teleop::TeleopSettings settings_;
  std::unique_ptr<teleop::TeleopApp> owner_;  // composes and owns the model; never stepped
  std::unique_ptr<teleop::TeleopApp> app_;    // the running app on owner_'s model (reset = a new one)
  std::unique_ptr<scenario::Towel> towel_;    // the scene's towel, hooked into app_ (or none)
  std::vector<KeyBinding> keys_;
  touch::TouchFrame latest_;
  bool fresh_ = false;   // a frame came since the last step
  bool paused_ = false;
  void start();  // a new app on owner_'s model (and a new towel), at the start pose
};

}  // namespace sticky::live
