#include "live/teleop_scene.h"

#include <cstdio>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "scenario/app_setup.h"
#include "scenario/scene_overlay.h"

namespace sticky::live {

namespace {

constexpr double kRegionStepZ = 0.01;  // PageUp / PageDown move the control region this far, m

}  // namespace

TeleopScene::TeleopScene(const scenario::ScenarioDef& def) : def_(def), settings_(scenario::teleopSettings(def)) {
  owner_ = std::make_unique<teleop::TeleopApp>(settings_);
  start();
  auto add = [&](int key, const char* label, const char* action, const char* help) {
    KeyBinding b;
    b.key = key, b.label = label, b.action = action, b.help = help;
    keys_.push_back(b);
  };
  add(GLFW_KEY_G, "g", "reregister", "re-register fingers (uid order)");
  add(GLFW_KEY_PAGE_UP, "PageUp", "region_raise", "control region up 1 cm");
  add(GLFW_KEY_PAGE_DOWN, "PageDown", "region_lower", "control region down 1 cm");
  add(GLFW_KEY_P, "p", "pause", "pause / resume");
  add(GLFW_KEY_R, "r", "reset", "reset the scene");
}

void TeleopScene::start() {
  towel_.reset();
  app_ = std::make_unique<teleop::TeleopApp>(settings_, owner_->model());
  if (def_.scene.towel) {
    towel_ = std::make_unique<scenario::Towel>(*def_.scene.towel, app_->model(), app_->ikModel().view);
    app_->setPhysicsHook(towel_.get());
  }
  mj_forward(app_->model(), app_->data());
}

// The renderer raises the model's offscreen buffer size: a visual field that no
// physics reads, so the app's model may be written there.
mjModel* TeleopScene::model() { return const_cast<mjModel*>(app_->model()); }

void TeleopScene::ingest(const touch::TouchFrame& f) {
  latest_ = f;
  fresh_ = true;
}

void TeleopScene::step() {
  if (paused_) return;
  app_->step(fresh_ ? &latest_ : nullptr);
  fresh_ = false;
}

bool TeleopScene::apply(const std::string& a, bool down) {
  if (!down) return true;
  if (a == "reregister") app_->reRegister();
  else if (a == "region_raise") app_->raiseRegion(kRegionStepZ);
  else if (a == "region_lower") app_->raiseRegion(-kRegionStepZ);
  else if (a == "pause") paused_ = !paused_;
  else if (a == "reset") {
    start();
    fresh_ = true;  // the touches still down register again
  } else {
    return false;
  }
  return true;
}

render::Overlay TeleopScene::overlay() {
  render::Overlay ov = scenario::teleopOverlay(*app_, latest_);
  ov.text_left.clear();
  ov.text_right.clear();
  if (towel_) {  // drawn as in `sticky run` videos
    const cloth::ClothWorld& w = towel_->world();
    render::MeshView mv;
    mv.xyz = w.state.x.data();
    mv.n_vertices = static_cast<int>(w.state.x.size() / 3);
    mv.tri = w.model.tris.data();
    mv.n_triangles = w.model.triangles();
    mv.front = {0.25f, 0.55f, 0.85f, 1};
    mv.back = {0.16f, 0.36f, 0.55f, 1};
    ov.meshes.push_back(mv);
  }
  return ov;
}

std::vector<std::pair<std::string, std::string>> TeleopScene::status() const {
  scenario::StatusLines s = scenario::teleopStatus(*app_, latest_, towel_.get());
  if (paused_) s.front().second += " (paused)";
  return s;
}

}  // namespace sticky::live
