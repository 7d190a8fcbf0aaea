#include "session/cloth_session.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

#include "cloth/measures.h"
#include "scenario/app_setup.h"
#include "scenario/render_scene.h"
#include "scenario/scene_export.h"
#include "scenario/scene_overlay.h"
#include "scenario/trace_header.h"

namespace sticky::session {

namespace {

constexpr double kRegionStepM = 0.02;   // arrow keys move the capture region this far
constexpr double kRegionScale = 1.1;    // ] and [ scale it by this
constexpr float kFingerScale = 1.2f;    // = and - scale the finger radius by this
constexpr double kTearScale = 1.25;     // . and , scale the tear threshold by this
constexpr float kRepulsionM = 0.008f;   // y turns repulsion on at this thickness (unless the scene names one)
constexpr double kCameraStepDeg = 5;    // camera keys turn the camera this far (30° slopes are 6 steps)
constexpr double kCameraZoom = 1.1;     // Insert / PageUp scale its distance by this

}  // namespace

ClothSession::ClothSession(const scenario::ScenarioDef& def)
    : def_(def), app_(scenario::makeClothApp(def)), camera_(def.camera), camera_plane_(def.scene.touch_plane == "camera") {
  base_ = scenario::clothBaseline(app_->world());
  last_creation_ = app_->lastCreation();
  level_region_ = app_->region();
  level_region_.axis_u = {1, 0, 0};
  level_region_.axis_v = {0, 1, 0};
  model_ = mj::loadModelFromString(scenario::clothRenderXml(def.scene));
  data_.reset(mj_makeData(model_.get()));
  mj_forward(model_.get(), data_.get());
  finger_radius_ = app_->settings().finger_radius_m;
  keys_ = {
      {GLFW_KEY_C, "c", "mode_create", "mode: create (draw a closed stroke)"},
      {GLFW_KEY_M, "m", "mode_manipulate", "mode: manipulate (sticky fingers)"},
      {GLFW_KEY_P, "p", "mode_pin", "mode: pin (tap to pin)"},
      {GLFW_KEY_D, "d", "mode_delete_pin", "mode: delete pin (tap a pin)"},
      {GLFW_KEY_SPACE, "Space", "lift", "hold: lift hot-key (pad y lifts)", true},
      {GLFW_KEY_T, "t", "stick_to_top", "toggle stick to top only"},
      {GLFW_KEY_K, "k", "mode_cut", "mode: cut (swipe across the cloth)"},
      {GLFW_KEY_J, "j", "mode_stitch", "mode: stitch (swipe along two edges)"},
      {GLFW_KEY_N, "n", "mode_smooth", "mode: smooth (non-sticky fingers)"},
      {GLFW_KEY_O, "o", "create_outline", "toggle creation: rectangle / any closed outline (CGAL mesh)"},
      {GLFW_KEY_E, "e", "contact_ellipse", "toggle sticking by the touch's contact ellipse (2Dblb)"},
      {GLFW_KEY_Y, "y", "repulsion", "toggle particle-particle repulsion (cloths rest on each other, ch. 4)"},
      {GLFW_KEY_A, "a", "tear_split", "toggle tearing: remove constraints / split particles (keeps area)"},
      {GLFW_KEY_EQUAL, "=", "finger_up", "finger size up"},
      {GLFW_KEY_MINUS, "-", "finger_down", "finger size down"},
      {GLFW_KEY_LEFT, "Left", "region_left", "capture region left"},
      {GLFW_KEY_RIGHT, "Right", "region_right", "capture region right"},
      {GLFW_KEY_UP, "Up", "region_up", "capture region away"},
      {GLFW_KEY_DOWN, "Down", "region_down", "capture region nearer"},
      {GLFW_KEY_RIGHT_BRACKET, "]", "region_grow", "capture region larger"},
      {GLFW_KEY_LEFT_BRACKET, "[", "region_shrink", "capture region smaller"},
      {GLFW_KEY_V, "v", "touch_plane", "toggle the touch plane: floor / the camera's view plane (ch. 4)"},
      {GLFW_KEY_DELETE, "Delete", "camera_left", "camera azimuth -5 deg (turns a camera touch plane)"},
      {GLFW_KEY_PAGE_DOWN, "PageDown", "camera_right", "camera azimuth +5 deg"},
      {GLFW_KEY_HOME, "Home", "camera_up", "camera elevation -5 deg (look down more)"},
      {GLFW_KEY_END, "End", "camera_down", "camera elevation +5 deg"},
      {GLFW_KEY_INSERT, "Insert", "camera_in", "camera nearer"},
      {GLFW_KEY_PAGE_UP, "PageUp", "camera_out", "camera farther"},
      {GLFW_KEY_PERIOD, ".", "tear_up", "tear threshold up"},
      {GLFW_KEY_COMMA, ",", "tear_down", "tear threshold down"},
      {GLFW_KEY_R, "r", "reset", "reset the scene"},
  };
}

void ClothSession::syncPlane() {
  if (camera_plane_) app_->setRegion(scenario::cameraTouchRegion(app_->region(), camera_));
  else if (!touch::isLevel(app_->region())) restoreLevelRegion();
}

void ClothSession::restoreLevelRegion() {
  touch::Region r = level_region_;
  r.half_x = app_->region().half_x;  // keeps a resize made meanwhile
  r.half_y = app_->region().half_y;
  app_->setRegion(r);
}

void ClothSession::countCreation() {
  const cloth::StrokeRect& lc = app_->lastCreation();
  if (lc.reason != last_creation_.reason || lc.u_min != last_creation_.u_min || lc.ok != last_creation_.ok) {
    if (!lc.ok && !lc.reason.empty()) ++counters_.creations_rejected;
    last_creation_ = lc;
  }
  counters_.edits_refused = app_->editsRefused();
}

void ClothSession::ingest(const touch::TouchFrame& f) {
  app_->ingest(f);
  latest_ = f;
  countCreation();
}

void ClothSession::step() {
  app_->step();
  countCreation();
}

bool ClothSession::command(const std::string& c, bool on) {
  if (c.rfind("mode:", 0) == 0) {
    const auto mode = cloth::clothModeFromName(c.substr(5));
    if (mode) app_->setMode(*mode);
    return mode.has_value();
  }
  if (c == "hotkey:lift") app_->setLiftHotkey(lift_ = on);
  else if (c == "hotkey:stick_to_top") app_->setStickToTopOnly(top_only_ = on);
  else return false;
  return true;
}

bool ClothSession::apply(const std::string& a, bool down) {
  if (a == "lift") {
    lift_ = down;
    app_->setLiftHotkey(down);
    return true;
  }
  if (!down) return true;
  // Mode keys are "mode_" + the mode's name (cloth_mode.h), as recordings hold them.
  const auto mode = a.rfind("mode_", 0) == 0 ? cloth::clothModeFromName(a.substr(5)) : std::nullopt;
  if (mode) app_->setMode(*mode);
  else if (a == "stick_to_top") app_->setStickToTopOnly(top_only_ = !top_only_);
  else if (a == "create_outline") app_->setCreateOutline(!app_->createOutline());
  else if (a == "contact_ellipse") app_->setContactEllipse(!app_->contactEllipse());
  else if (a == "tear_split")
    app_->setTearMode(app_->tearMode() == cloth::TearMode::SplitParticles ? cloth::TearMode::RemoveConstraints
                                                                          : cloth::TearMode::SplitParticles);
  else if (a == "repulsion")
    app_->setRepulsion(app_->repulsion() > 0 ? 0.0f
                                             : (def_.scene.repulsion_m ? static_cast<float>(*def_.scene.repulsion_m) : kRepulsionM));
  else if (a == "finger_up") app_->setFingerRadius(finger_radius_ *= kFingerScale);
  else if (a == "finger_down") app_->setFingerRadius(finger_radius_ /= kFingerScale);
  else if (a == "touch_plane") {
    if (!camera_plane_ && touch::isLevel(app_->region())) level_region_ = app_->region();
    camera_plane_ = !camera_plane_;
    // Off: back to the level region even when the camera's plane was level too (the
    // camera straight down), whose centre followed the panned lookat.
    if (camera_plane_) syncPlane();
    else restoreLevelRegion();
  } else if (a.rfind("camera_", 0) == 0) {
    if (a == "camera_left") camera_.azimuth_deg -= kCameraStepDeg;
    else if (a == "camera_right") camera_.azimuth_deg += kCameraStepDeg;
    else if (a == "camera_up") camera_.elevation_deg = std::max(-90.0, camera_.elevation_deg - kCameraStepDeg);
    else if (a == "camera_down") camera_.elevation_deg = std::min(90.0, camera_.elevation_deg + kCameraStepDeg);
    else if (a == "camera_in") camera_.distance = std::max(0.05, camera_.distance / kCameraZoom);
    else if (a == "camera_out") camera_.distance = std::min(50.0, camera_.distance * kCameraZoom);
    else return false;
    syncPlane();
  } else if (camera_plane_ && a.rfind("region_", 0) == 0 && a != "region_grow" && a != "region_shrink") {
    // The plane follows the camera: the arrows pan the camera's lookat within the
    // plane, and the region (centred on it) and the view go along.
    const touch::Region& r = app_->region();
    const double su = a == "region_left" ? -1 : a == "region_right" ? 1 : 0;
    const double sv = a == "region_up" ? 1 : a == "region_down" ? -1 : 0;
    if (su == 0 && sv == 0) return false;
    for (size_t k = 0; k < 3; ++k) camera_.lookat[k] += kRegionStepM * (su * r.axis_u[k] + sv * r.axis_v[k]);
    syncPlane();
  }
  else if (a == "region_left") app_->moveRegion(-kRegionStepM, 0);
  else if (a == "region_right") app_->moveRegion(kRegionStepM, 0);
  else if (a == "region_up") app_->moveRegion(0, kRegionStepM);
  else if (a == "region_down") app_->moveRegion(0, -kRegionStepM);
  else if (a == "region_grow") app_->scaleRegion(kRegionScale);
  else if (a == "region_shrink") app_->scaleRegion(1 / kRegionScale);
  else if (a == "tear_up" || a == "tear_down") {
    app_->scaleTearRatios(a == "tear_up" ? kTearScale : 1 / kTearScale);
  } else if (a == "reset") {
    const cloth::ClothMode mode = app_->mode();
    const cloth::TearMode tear_mode = app_->tearMode();
    const bool ellipse = app_->contactEllipse();
    const bool outline = app_->createOutline();
    const float repulsion = app_->repulsion();
    const double tear_scale = app_->tearScale();
    app_ = scenario::makeClothApp(def_);
    app_->setRepulsion(repulsion);
    app_->setMode(mode);
    app_->setFingerRadius(finger_radius_);
    app_->setLiftHotkey(lift_);
    app_->setStickToTopOnly(top_only_);
    app_->setTearMode(tear_mode);
    app_->setContactEllipse(ellipse);
    app_->setCreateOutline(outline);
    syncPlane();  // the scenario's region, put on the camera's plane if that is on
    app_->scaleTearRatios(tear_scale);  // the new app's constraints take the scale too
    base_ = scenario::clothBaseline(app_->world());
    counters_ = {};
    last_creation_ = app_->lastCreation();
  } else {
    return false;
  }
  return true;
}

render::Overlay ClothSession::overlay() {
  scenario::visibleTrianglesByCloth(*app_, tris_);
  return scenario::clothOverlay(*app_, tris_, latest_);
}

scenario::StatusLines ClothSession::status() const {
  auto s = scenario::clothStatus(*app_, latest_);
  for (auto& [name, value] : s)
    if (name == "touch plane" && camera_plane_) value = "camera (" + value + ")";
  char cam[96];
  std::snprintf(cam, sizeof cam, "az %.0f / el %.0f deg, %.2f m", camera_.azimuth_deg, camera_.elevation_deg,
                camera_.distance);
  s.emplace_back("camera", cam);
  return s;
}

double ClothSession::measure(const scenario::Criterion& c) {
  if (c.measure == "finite") return cloth::allFinite(app_->world().state) ? 1.0 : 0.0;
  return scenario::clothMeasure(c, app_->world(), base_, counters_);
}

std::string ClothSession::traceHeader() const { return scenario::traceHeader(def_, nullptr); }

std::string ClothSession::traceBeforeStep(double t) {
  nlohmann::ordered_json j;
  j["t"] = t;
  for (const scenario::Criterion& c : def_.criteria) {
    const double v = measure(c);
    j[c.name] = v == v ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  }
  j["fingers"] = app_->fingers().size();
  return j.dump();
}

void ClothSession::saveScene(const std::string& path) const {
  std::ofstream out(path);
  out << "<!-- sticky: the backdrop of cloth scenario " << def_.name
      << " (floor, shapes, lights). The cloth is sticky's own Verlet cloth, not a MuJoCo body: it is not"
         " in this file. -->\n"
      << scenario::withCamera(scenario::clothRenderXml(def_.scene), def_.camera);
  if (!out) throw std::runtime_error("cannot write " + path);
  std::fprintf(stderr, "sticky: %s holds the backdrop only: the cloth is sticky's own, not MuJoCo's\n", path.c_str());
}

}  // namespace sticky::session
