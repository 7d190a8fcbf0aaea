// The cloth application as a live scene: a ClothApp built from a scenario's scene,
// drawn over the floor-and-shapes MJCF of the scenario videos, with the hot-keys of
// thesis chapter 2 (modes, lift, stick to top, finger size, capture region, tear
// threshold, reset).
#pragma once

#include <memory>

#include "cloth/cloth_app.h"
#include "live/live_scene.h"
#include "scenario/scenario_def.h"
#include "mj/mj.h"

namespace sticky::live {

class ClothScene : public LiveScene {
 public:
  explicit ClothScene(const scenario::ScenarioDef& def);

  double dt() const override { return app_->settings().step.frame_dt_s; }
  double time() const override { return app_->time(); }
  void ingest(const touch::TouchFrame& f) override;
  void step() override;
  bool apply(const std::string& action, bool down) override;
  const std::vector<KeyBinding>& keys() const override { return keys_; }
  mjModel* model() override { return model_.get(); }
  const mjData* data() override { return data_.get(); }
  render::Overlay overlay() override;
  std::vector<std::pair<std::string, std::string>> status() const override;
  touch::Region region() const override { return app_->region(); }
  render::CameraDef camera() const override { return def_.camera; }

  const cloth::ClothApp& app() const { return *app_; }
  double tearScale() const { return tear_scale_; }

 private:
  void scaleNewTearRatios();  // applies tear_scale_ to constraints made since the last call

  scenario::ScenarioDef def_;
  std::unique_ptr<cloth::ClothApp> app_;
  mj::ModelPtr model_;  // floor, shapes, lights: drawn under the cloth meshes
  mj::DataPtr data_;
  std::vector<KeyBinding> keys_;
  touch::TouchFrame latest_;
  std::vector<std::vector<std::int32_t>> tris_;  // visible triangles per cloth (render scratch)
  bool lift_ = false, top_only_ = false;
  float finger_radius_ = 0;    // m, as last set
  double tear_scale_ = 1.0;     // factor on every constraint's tear ratio
  size_t tear_scaled_ = 0;      // constraints the factor has been applied to
};

}  // namespace sticky::live
