#include "scenario/teleop_run.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <memory>
#include <stdexcept>

#include "cloth/measures.h"
#include "scenario/app_setup.h"
#include "scenario/cloth_measures.h"
#include "scenario/measure_registry.h"
#include "scenario/criteria_eval.h"
#include "scenario/progress.h"
#include "scenario/scene_export.h"
#include "scenario/text_output.h"
#include "scenario/trace_header.h"
#include "scenario/verdict_overlay.h"
#include "scenario/scene_overlay.h"
#include "scenario/observer.h"
#include "scenario/scripted_operator.h"
#include "scenario/watching_operator.h"
#include "scenario/towel.h"
#include "scenario/video_out.h"
#include "teleop/teleop_app.h"
#include "touch/io/output_file.h"

namespace sticky::scenario {

namespace {

using teleop::TeleopApp;

struct ObjectStart {
  int body = -1;
  std::array<double, 3> pos{};
  double yaw = 0;
};

double yawOf(const mjData* d, int body) {
  const double* q = d->xquat + 4 * body;
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
}

double wrapPi(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

struct Tracker {  // run-long bookkeeping the measures need
  double stall_run_s = 0, longest_stall_s = 0;
  long steps = 0, stalled_steps = 0;
  double stallFraction() const { return steps > 0 ? static_cast<double>(stalled_steps) / steps : 0.0; }
  double max_ik_error = 0;
};

}  // namespace

RunResult runTeleopScenario(const ScenarioDef& def, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const teleop::TeleopSettings s = teleopSettings(def);
  TeleopApp app(s);
  const mjModel* m = app.model();
  // The towel, if the scene has one: a Verlet cloth stepped in every physics step,
  // in frictional contact with the MuJoCo geoms both ways.
  std::unique_ptr<Towel> towel;
  if (def.scene.towel) {
    towel = std::make_unique<Towel>(*def.scene.towel, m, app.ikModel().view);
    app.setPhysicsHook(towel.get());
  }
  const ClothBaseline towel_base = towel ? clothBaseline(towel->world()) : ClothBaseline{};
  if (!opt.save_scene_path.empty()) {
    std::string err;
    if (!app.saveScene(opt.save_scene_path, &err)) throw std::runtime_error("cannot save scene: " + err);
    std::stringstream xml;
    xml << std::ifstream(opt.save_scene_path).rdbuf();
    std::ofstream(opt.save_scene_path) << withStartPoseAndCamera(xml.str(), m, app.data(), def.camera);
  }
  mj_forward(m, app.data());
  std::map<std::string, ObjectStart> start;
  for (const ObjectPiece& o : def.scene.objects) {
    ObjectStart st;
    st.body = mj_name2id(m, mjOBJ_BODY, o.name.c_str());
    if (st.body < 0) throw std::runtime_error("object '" + o.name + "' has no body in the scene");
    for (int i = 0; i < 3; ++i) st.pos[static_cast<size_t>(i)] = app.data()->xpos[3 * st.body + i];
    st.yaw = yawOf(app.data(), st.body);
    start[o.name] = st;
  }
  // What the operator sees (observer.h): object poses and fingertips at a person's
  // rate and delay, recorded from the true state when a sample is due.
  Observer observer(def.task ? def.task->observe : ObserveSettings{});
  const auto recordSeen = [&](double t) {
    if (!observer.due(t)) return;
    Observation o;
    o.t_s = t;
    const mjData* d = app.data();
    for (const auto& [name, st] : start) {
      const double* p = d->xpos + 3 * st.body;
      o.objects[name] = {p[0], p[1], p[2], yawOf(d, st.body)};
    }
    for (int f = 0; f < teleop::kFingers; ++f) {
      const double* tp = d->site_xpos + 3 * app.ikModel().view.tip_site[static_cast<size_t>(f)];
      o.tips[static_cast<size_t>(f)] = {tp[0], tp[1], tp[2]};
    }
    observer.record(std::move(o));
  };
  double now_s = 0;
  const ObjectLocator locate = [&](const std::string& name) -> std::optional<std::array<double, 2>> {
    const Observation& seen = observer.seen(now_s);
    auto it = seen.objects.find(name);
    if (it == seen.objects.end()) return std::nullopt;
    return std::array<double, 2>{it->second.x, it->second.y};
  };
  // Drags beyond the pad wait at the edge while the control region scrolls (§3.5.3):
  // the hold line inside the app's scroll margin, the clear line just outside it.
  EdgeScrollSettings edge;
  edge.enabled = true;
  edge.hold = 0.5 * s.region.edge_margin;
  edge.clear = s.region.edge_margin + 0.005;
  ScriptedOperator op(def.steps, def.pad_rate_hz, 0.1, locate, edge);
  std::unique_ptr<WatchingOperator> watcher;
  if (def.task) watcher = std::make_unique<WatchingOperator>(*def.task, def.pad_rate_hz, edge);
  double watcher_done_s = -1;
  // The errant touch of the hidden conditions: a brief extra contact, not the operator's.
  touch::TouchFrame from_operator;
  bool errant_down = false;  // as in the frame last handed to the app
  const auto errantDownAt = [&](double t) {
    const HiddenDraw& h = def.hidden;
    return h.errant && t >= h.errant_t_s && t < h.errant_t_s + h.errant_duration_s;
  };
  // The operator's latest frame, stamped t, with the errant touch while it is down.
  const auto withErrant = [&](double t) {
    touch::TouchFrame f = from_operator;
    const HiddenDraw& h = def.hidden;
    if (errantDownAt(t)) {
      touch::Touch e;
      e.uid = std::int64_t{1} << 40;  // after every operator touch in arrival order
      e.id = 1 << 20;
      e.source = "errant";
      e.u = h.errant_u;
      e.v = h.errant_v;
      f.touches.push_back(e);
    }
    f.t_s = t;
    return f;
  };
  std::unique_ptr<touch::ScriptedTrack> track;
  if (def.track) track = std::make_unique<touch::ScriptedTrack>(*def.track);

  Tracker tracker;
  const MeasureFn measure = [&](const Criterion& c) -> double {
    const mjData* d = app.data();
    const std::string& k = c.measure;
    if (k == "longest_stall_s") return tracker.longest_stall_s;
    if (k == "stall_fraction") return tracker.stallFraction();
    if (k == "ik_error") return c.at_s || c.during_s ? app.ik().error_m : tracker.max_ik_error;
    if (k == "finite") {
      for (int i = 0; i < m->nq; ++i)
        if (!std::isfinite(d->qpos[i])) return 0.0;
      return towel && !cloth::allFinite(towel->world().state) ? 0.0 : 1.0;
    }
    if (k == "held_particles") return towel ? towel->heldParticles() : 0.0;
    const MeasureInfo* info = findMeasure(k);
    if (info && info->app == MeasureApp::Cloth)  // of the towel (NaN, so failing, without one)
      return towel ? clothMeasure(c, towel->world(), towel_base, {}) : std::nan("");
    if (!info || !info->needs_object)
      throw std::logic_error("teleop run: measure '" + k + "' is registered but not computed here");
    const ObjectStart& o = start.at(c.object);
    const double* p = d->xpos + 3 * o.body;
    if (k == "object_goal_distance") return std::hypot(p[0] - c.goal[0], p[1] - c.goal[1]);
    if (k == "object_displacement") return std::hypot(p[0] - o.pos[0], p[1] - o.pos[1]);
    if (k == "object_rise") return p[2] - o.pos[2];
    if (k == "object_yaw_deg") return wrapPi(yawOf(d, o.body) - o.yaw) * 180 / M_PI;
    if (k == "tip_object_distance") {  // the nearest fingertip site to the object's origin
      double best = 1e300;
      for (int f = 0; f < teleop::kFingers; ++f) {
        const double* t = d->site_xpos + 3 * app.ikModel().view.tip_site[static_cast<size_t>(f)];
        best = std::min(best, std::sqrt((t[0] - p[0]) * (t[0] - p[0]) + (t[1] - p[1]) * (t[1] - p[1]) +
                                        (t[2] - p[2]) * (t[2] - p[2])));
      }
      return best;
    }
    throw std::logic_error("teleop run: measure '" + k + "' is registered but not computed here");
  };
  CriteriaEval eval(def.criteria);

  std::unique_ptr<VideoOut> video;
  if (!opt.video_path.empty()) video = std::make_unique<VideoOut>(const_cast<mjModel*>(m), opt, def.camera);
  // The goals drawn in the video: a square of the tolerance around each object goal,
  // at the object's start height.
  std::vector<render::Overlay::Rect> goals;
  for (const Criterion& c : def.criteria)
    if (c.measure == "object_goal_distance" && start.count(c.object))
      goals.push_back({{c.goal[0], c.goal[1], start.at(c.object).pos[2]}, c.max.value_or(0.02), c.max.value_or(0.02),
                       {0.2f, 1.0f, 0.4f, 1.0f}});
  touch::TouchFrame latest;
  // What the video shows now: the app's overlay, the scenario's name, the goals, the towel.
  auto overlayNow = [&] {
    render::Overlay ov = teleopOverlay(app, latest);
    setOverlayText(ov, teleopStatus(app, latest, towel.get()));  // the replay's block, towel included
    ov = withName(ov, def.name);
    ov.regions.insert(ov.regions.end(), goals.begin(), goals.end());
    if (towel) {
      render::MeshView mv;
      mv.xyz = towel->world().state.x.data();
      mv.n_vertices = static_cast<int>(towel->world().state.x.size() / 3);
      mv.tri = towel->world().model.tris.data();
      mv.n_triangles = towel->world().model.triangles();
      mv.front = {0.25f, 0.55f, 0.85f, 1};
      mv.back = {0.16f, 0.36f, 0.55f, 1};
      ov.meshes.push_back(mv);
    }
    return ov;
  };
  std::unique_ptr<std::ostream> trace;
  if (!opt.trace_path.empty()) {
    trace = openTextOutput(opt.trace_path, "trace");
    *trace << traceHeader(def, app.model()) << '\n';
  }

  const double dt = s.ik.dt_s;
  const long n_steps = static_cast<long>(std::ceil(def.time_limit_s / dt - 1e-9));
  Progress progress(opt.progress, def.name);
  // A watching operator's task ends a second after the operator is done (let go and
  // checked, or out of retries): the results' sim_time_s is then the task's time.
  constexpr double kAfterDoneS = 1.0;
  long end_k = n_steps;
  double step_wall_s = 0;  // wall time of the control steps (towel included)
  for (long k = 0; k <= end_k; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (watcher_done_s >= 0 && t >= watcher_done_s + kAfterDoneS) end_k = k;
    eval.sample(t, measure);
    if (video && video->due(t)) video->frame(app.data(), overlayNow());
    if (k == end_k) break;
    // Input: every frame up to now; the control step sees the latest.
    bool fresh = false;
    recordSeen(t);
    now_s = t;
    const auto take = [&](std::vector<OperatorEvent> events) {
      for (auto& e : events) {
        if (e.frame) from_operator = *e.frame, fresh = true;
        if (e.command == "hotkey:reregister") app.reRegister();
      }
    };
    if (track) {
      for (auto& f : track->take(t)) latest = f, fresh = true;
    } else if (watcher) {
      take(watcher->advance(t, app.region().region, observer.seen(t)));
      if (watcher->done() && watcher_done_s < 0) watcher_done_s = t;
    } else {
      take(op.advance(t, app.region().region));
    }
    if (!track) {
      const bool down = errantDownAt(t);
      if (fresh || down != errant_down) latest = withErrant(t), fresh = true;
      errant_down = down;
    }
    const auto step0 = std::chrono::steady_clock::now();
    app.step(fresh ? &latest : nullptr);
    step_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - step0).count();
    if (trace) {
      std::string line = app.traceLine();
      // The watching operator's phase, after the app's fields (docs/formats.md).
      if (watcher) line.insert(line.size() - 1, std::string(",\"operator\":\"") + watcher->phaseName() + "\"");
      *trace << line << '\n';
    }
    const auto& ik = app.ik();
    tracker.stall_run_s = ik.stalled ? tracker.stall_run_s + dt : 0.0;
    ++tracker.steps;
    tracker.stalled_steps += ik.stalled ? 1 : 0;
    tracker.longest_stall_s = std::max(tracker.longest_stall_s, tracker.stall_run_s);
    bool any = false;
    for (bool a : ik.active) any = any || a;
    if (any) tracker.max_ik_error = std::max(tracker.max_ik_error, ik.error_m);
    progress.update(t + dt, def.time_limit_s);
  }
  std::vector<CriterionResult> judged = eval.finish(measure);
  if (video) video->hold(app.data(), withVerdict(overlayNow(), def.name, judged), kVerdictHoldS);
  if (trace) io::closeOutput(*trace, opt.trace_path);
  const int frames = video ? video->close() : 0;
  RunResult r = finishRun(def, std::move(judged), static_cast<double>(end_k) * dt, frames, wall0);
  for (int i = 0; i < mjNWARNING; ++i) r.mujoco_warnings += app.data()->warning[i].number;
  r.stall_fraction = tracker.stallFraction();
  if (def.hidden_def) {
    const HiddenDraw& h = def.hidden;
    r.hidden = {{"mass_scale", h.mass_scale}, {"friction_scale", h.friction_scale}, {"tip_friction", h.tip_friction},
                {"errant_touch", h.errant ? 1.0 : 0.0}};
    if (h.errant) {
      r.hidden["errant_t_s"] = h.errant_t_s;
      r.hidden["errant_duration_s"] = h.errant_duration_s;
      r.hidden["errant_u"] = h.errant_u;
      r.hidden["errant_v"] = h.errant_v;
    }
  }
  if (watcher)
    r.operator_stats = {{"corrections", watcher->corrections()}, {"reregistrations", watcher->reregistrations()},
                        {"gave_up", watcher->gaveUp() ? 1.0 : 0.0}, {"done_s", watcher_done_s}};
  r.step_wall_s = step_wall_s;
  if (towel) r.towel_wall_s = towel->wallTimeS();
  return r;
}

}  // namespace sticky::scenario
