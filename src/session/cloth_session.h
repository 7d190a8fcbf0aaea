// The cloth application as a session: a ClothApp built from a scenario's scene,
// drawn over the floor-and-shapes MJCF (scenario/render_scene.h), with the hot-keys of
// thesis chapter 2 (modes, lift, stick to top, finger size, capture region, tear
// threshold, reset), those of its ch. 4 features, and camera keys: with the touch
// plane that follows the camera on (key v, or the scene's touch_plane: camera) the
// capture region is the camera's view plane through its lookat
// (scenario::cameraTouchRegion), so turning the camera turns the plane.
#pragma once

#include <memory>

#include "cloth/cloth_app.h"
#include "mj/mj.h"
#include "scenario/cloth_measures.h"
#include "scenario/scenario_def.h"
#include "session/session.h"

namespace sticky::session {

class ClothSession : public Session {
 public:
  explicit ClothSession(const scenario::ScenarioDef& def);

  double dt() const override { return app_->settings().step.frame_dt_s; }
  double time() const override { return app_->time(); }
  void ingest(const touch::TouchFrame& f) override;
  void step() override;
  bool apply(const std::string& action, bool down) override;
  const std::vector<KeyBinding>& keys() const override { return keys_; }
  bool command(const std::string& command, bool on) override;
  const mjModel* model() override { return model_.get(); }
  const mjData* data() override { return data_.get(); }
  render::Overlay overlay() override;
  scenario::StatusLines status() const override;
  touch::Region region() const override { return app_->region(); }
  render::CameraDef camera() const override { return camera_; }
  double measure(const scenario::Criterion& c) override;
  std::string traceHeader() const override;
  std::string traceBeforeStep(double t) override;
  void saveScene(const std::string& path) const override;  // the backdrop: the cloth is not MuJoCo's
  bool cameraPlane() const { return camera_plane_; }

  const cloth::ClothApp& app() const { return *app_; }
  double tearScale() const { return app_->tearScale(); }

 private:
  // Puts the app's region on the camera's view plane (plane on) or back on the level
  // plane it had before (off).
  void syncPlane();
  void restoreLevelRegion();  // level_region_, at the current half sizes
  void countCreation();       // counters_.creations_rejected: a refused creation since the last call

  scenario::ScenarioDef def_;
  std::unique_ptr<cloth::ClothApp> app_;
  mj::ModelPtr model_;  // floor, shapes, lights: drawn under the cloth meshes
  mj::DataPtr data_;
  std::vector<KeyBinding> keys_;
  touch::TouchFrame latest_;
  std::vector<std::vector<std::int32_t>> tris_;  // visible triangles per cloth (render scratch)
  bool lift_ = false, top_only_ = false;
  float finger_radius_ = 0;    // m, as last set
  render::CameraDef camera_;    // as the camera keys left it (the scenario's at the start)
  bool camera_plane_ = false;   // the touch plane follows the camera
  touch::Region level_region_;  // the region before the plane followed the camera
  scenario::ClothBaseline base_;      // the scene at the start (reset: the new start)
  scenario::ClothCounters counters_;  // refused creations and edits so far
  cloth::StrokeRect last_creation_;   // as countCreation last saw it
};

}  // namespace sticky::session
