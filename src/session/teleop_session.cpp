#include "session/teleop_session.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "cloth/measures.h"
#include "scenario/app_setup.h"
#include "scenario/measure_registry.h"
#include "scenario/scene_export.h"
#include "scenario/scene_overlay.h"
#include "scenario/trace_header.h"

namespace sticky::session {

namespace {

constexpr double kRegionStepZ = 0.01;  // PageUp / PageDown move the control region this far, m

double yawOf(const mjData* d, int body) {
  const double* q = d->xquat + 4 * body;
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
}

double wrapPi(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

}  // namespace

TeleopSession::TeleopSession(const scenario::ScenarioDef& def) : def_(def), settings_(scenario::teleopSettings(def)) {
  start();
  keys_ = {
      {GLFW_KEY_G, "g", "reregister", "re-register fingers (uid order)"},
      {GLFW_KEY_PAGE_UP, "PageUp", "region_raise", "control region up 1 cm"},
      {GLFW_KEY_PAGE_DOWN, "PageDown", "region_lower", "control region down 1 cm"},
      {GLFW_KEY_P, "p", "pause", "pause / resume"},
      {GLFW_KEY_R, "r", "reset", "reset the scene"},
  };
}

void TeleopSession::start() {
  towel_.reset();
  // The first app composes and owns the model; a reset runs a new app on it.
  if (!app_) app_ = std::make_unique<teleop::TeleopApp>(settings_);
  else {
    if (!owner_) owner_ = std::move(app_);
    app_ = std::make_unique<teleop::TeleopApp>(settings_, owner_->model());
  }
  const mjModel* m = app_->model();
  if (def_.scene.towel) {
    towel_ = std::make_unique<scenario::Towel>(*def_.scene.towel, m, app_->ikModel().view);
    app_->setPhysicsHook(towel_.get());
  }
  towel_base_ = towel_ ? scenario::clothBaseline(towel_->world()) : scenario::ClothBaseline{};
  mj_forward(m, app_->data());
  objects_.clear();
  for (const scenario::ObjectPiece& o : def_.scene.objects) {
    ObjectStart st;
    st.body = mj_name2id(m, mjOBJ_BODY, o.name.c_str());
    if (st.body < 0) throw std::runtime_error("object '" + o.name + "' has no body in the scene");
    for (size_t i = 0; i < 3; ++i) st.pos[i] = app_->data()->xpos[3 * st.body + static_cast<int>(i)];
    st.com_z = app_->data()->xipos[3 * st.body + 2];
    st.yaw = yawOf(app_->data(), st.body);
    objects_[o.name] = st;
  }
  // The goals drawn: a square of the tolerance around each object goal, 1 mm above the
  // fixed surface under it (a ray down from 2 m through the object itself and anything
  // that moves, such as the arm; the object's origin height would float the square
  // where the origin is not at the object's base, as the spongy ball's centre). With
  // nothing fixed under it: the object's start height.
  goals_.clear();
  for (const scenario::Criterion& c : def_.criteria)
    if (c.measure == "object_goal_distance" && objects_.count(c.object)) {
      const ObjectStart& st = objects_.at(c.object);
      mjtNum from[3] = {c.goal[0], c.goal[1], 2.0};
      const mjtNum down[3] = {0, 0, -1};
      double z = st.pos[2];
      for (int cast = 0; cast < 16; ++cast) {  // past each moving geom the ray meets
        int hit_geom = -1;
        const mjtNum depth = mj_ray(m, app_->data(), from, down, nullptr, 1, st.body, &hit_geom);
        if (hit_geom < 0) break;
        from[2] -= depth;
        if (m->body_weldid[m->geom_bodyid[hit_geom]] == 0) {  // welded to the world: fixed
          z = from[2] + 0.001;
          break;
        }
        from[2] -= 1e-4;
      }
      goals_.push_back({{c.goal[0], c.goal[1], z}, c.max.value_or(0.02), c.max.value_or(0.02), {0.2f, 1.0f, 0.4f, 1.0f}});
    }
  tracker_ = {};
}

void TeleopSession::ingest(const touch::TouchFrame& f) {
  latest_ = f;
  fresh_ = true;
}

void TeleopSession::step() {
  if (paused_) return;
  const double dt = app_->settings().ik.dt_s;
  // The control step sees the frame now: at the step's time, tracker_.steps steps in.
  if (fresh_) latest_.t_s = static_cast<double>(tracker_.steps) * dt;
  app_->step(fresh_ ? &latest_ : nullptr);
  fresh_ = false;
  const auto& ik = app_->ik();
  tracker_.stall_run_s = ik.stalled ? tracker_.stall_run_s + dt : 0.0;
  ++tracker_.steps;
  tracker_.stalled_steps += ik.stalled ? 1 : 0;
  tracker_.longest_stall_s = std::max(tracker_.longest_stall_s, tracker_.stall_run_s);
  const bool refused = ik.refused > 0;
  tracker_.refused_run_s = refused ? tracker_.refused_run_s + dt : 0.0;
  tracker_.refused_steps += refused ? 1 : 0;
  tracker_.longest_refused_s = std::max(tracker_.longest_refused_s, tracker_.refused_run_s);
  bool any = false;
  for (bool a : ik.active) any = any || a;
  if (any) tracker_.max_ik_error = std::max(tracker_.max_ik_error, ik.error_m);
}

bool TeleopSession::apply(const std::string& a, bool down) {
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

bool TeleopSession::command(const std::string& c, bool on) {
  if (c != "hotkey:reregister") return false;
  if (on) app_->reRegister();
  return true;
}

render::Overlay TeleopSession::overlay() {
  render::Overlay ov = scenario::teleopOverlay(*app_, latest_);
  ov.text_left.clear();
  ov.text_right.clear();
  ov.regions.insert(ov.regions.end(), goals_.begin(), goals_.end());
  if (towel_) {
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

scenario::StatusLines TeleopSession::status() const {
  scenario::StatusLines s = scenario::teleopStatus(*app_, latest_, towel_.get());
  if (paused_) s.front().second += " (paused)";
  return s;
}

double TeleopSession::measure(const scenario::Criterion& c) {
  const mjModel* m = app_->model();
  const mjData* d = app_->data();
  const std::string& k = c.measure;
  if (k == "longest_stall_s") return tracker_.longest_stall_s;
  if (k == "stall_fraction") return tracker_.stallFraction();
  if (k == "longest_refused_s") return tracker_.longest_refused_s;
  if (k == "refused_fraction") return tracker_.refusedFraction();
  if (k == "ik_error") return c.at_s || c.during_s ? app_->ik().error_m : tracker_.max_ik_error;
  if (k == "finite") {
    for (int i = 0; i < m->nq; ++i)
      if (!std::isfinite(d->qpos[i])) return 0.0;
    return towel_ && !cloth::allFinite(towel_->world().state) ? 0.0 : 1.0;
  }
  if (k == "held_particles") return towel_ ? towel_->heldParticles() : 0.0;
  const scenario::MeasureInfo* info = scenario::findMeasure(k);
  if (info && info->runners) return std::nan("");  // the runner's (session/run.cpp): no operator here
  if (info && info->app == scenario::MeasureApp::Cloth)  // of the towel (NaN, so failing, without one)
    return towel_ ? scenario::clothMeasure(c, towel_->world(), towel_base_, {}) : std::nan("");
  if (!info || !info->needs_object)
    throw std::logic_error("teleop session: measure '" + k + "' is registered but not computed here");
  return objectMeasure(c);
}

double TeleopSession::objectMeasure(const scenario::Criterion& c) const {
  const mjData* d = app_->data();
  const std::string& k = c.measure;
  const ObjectStart& o = objects_.at(c.object);
  const double* p = d->xpos + 3 * o.body;
  if (k == "object_goal_distance") return std::hypot(p[0] - c.goal[0], p[1] - c.goal[1]);
  if (k == "object_displacement") return std::hypot(p[0] - o.pos[0], p[1] - o.pos[1]);
  if (k == "object_rise") return p[2] - o.pos[2];
  // The centre of mass does not circle as the object rolls about it (a screwdriver's
  // origin, on its footprint, rises 6.5 mm when the hexagonal handle rolls one flat).
  if (k == "object_com_rise") return d->xipos[3 * o.body + 2] - o.com_z;
  if (k == "object_yaw_deg") return wrapPi(yawOf(d, o.body) - o.yaw) * 180 / M_PI;
  if (k == "tip_object_distance") {  // the nearest fingertip site to the object's origin
    double best = 1e300;
    for (int f = 0; f < teleop::kFingers; ++f) {
      const double* t = d->site_xpos + 3 * app_->ikModel().view.tip_site[static_cast<size_t>(f)];
      best = std::min(best, std::sqrt((t[0] - p[0]) * (t[0] - p[0]) + (t[1] - p[1]) * (t[1] - p[1]) +
                                      (t[2] - p[2]) * (t[2] - p[2])));
    }
    return best;
  }
  throw std::logic_error("teleop session: measure '" + k + "' is registered but not computed here");
}

std::string TeleopSession::traceHeader() const { return scenario::traceHeader(def_, app_->model()); }

void TeleopSession::saveScene(const std::string& path) const {
  std::string err;
  if (!app_->saveScene(path, &err)) throw std::runtime_error("cannot save scene: " + err);
  std::stringstream xml;
  xml << std::ifstream(path).rdbuf();
  std::ofstream out(path);
  out << scenario::withStartPoseAndCamera(xml.str(), app_->model(), app_->data(), def_.camera);
  if (!out) throw std::runtime_error("cannot write " + path);
}

void TeleopSession::report(scenario::RunResult& r) const {
  for (int i = 0; i < mjNWARNING; ++i) r.mujoco_warnings += app_->data()->warning[i].number;
  r.stall_fraction = tracker_.stallFraction();
  r.refused_fraction = tracker_.refusedFraction();
  if (towel_) r.towel_wall_s = towel_->wallTimeS();
}

std::optional<scenario::Observation> TeleopSession::observe() const {
  scenario::Observation o;
  const mjData* d = app_->data();
  for (const auto& [name, st] : objects_) {
    const double* p = d->xpos + 3 * st.body;
    o.objects[name] = {p[0], p[1], p[2], yawOf(d, st.body)};
  }
  // The towel as a person sees it: where it lies (its centroid) and how it is turned
  // (its middle row), as the object kTowelObject (no object model has that name).
  if (towel_) {
    const auto p = scenario::clothPose(towel_->world(), 0);
    o.objects[scenario::kTowelObject] = {p[0], p[1], p[2], p[3]};
  }
  for (int f = 0; f < teleop::kFingers; ++f) {
    const double* tp = d->site_xpos + 3 * app_->ikModel().view.tip_site[static_cast<size_t>(f)];
    o.tips[static_cast<size_t>(f)] = {tp[0], tp[1], tp[2]};
  }
  return o;
}

scenario::EdgeScrollSettings TeleopSession::edgeScroll() const {
  // Drags beyond the pad wait at the edge while the control region scrolls (§3.5.3):
  // the hold line inside the app's scroll margin, the clear line just outside it.
  scenario::EdgeScrollSettings edge;
  edge.enabled = true;
  edge.hold = 0.5 * settings_.region.edge_margin;
  edge.clear = settings_.region.edge_margin + 0.005;
  return edge;
}

}  // namespace sticky::session
