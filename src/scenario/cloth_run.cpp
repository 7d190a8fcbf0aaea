#include "scenario/cloth_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cloth/cloth_app.h"
#include "cloth/measures.h"
#include "scenario/app_setup.h"
#include "scenario/cloth_measures.h"
#include "scenario/criteria_eval.h"
#include "scenario/progress.h"
#include "scenario/scene_export.h"
#include "scenario/text_output.h"
#include "scenario/trace_header.h"
#include "scenario/verdict_overlay.h"
#include "scenario/render_scene.h"
#include "scenario/scene_overlay.h"
#include "scenario/scripted_operator.h"
#include "scenario/video_out.h"
#include "mj/mj.h"
#include "touch/track.h"
#include "touch/io/output_file.h"

namespace sticky::scenario {

namespace {

using cloth::ClothApp;

}  // namespace

RunResult runClothScenario(const ScenarioDef& def, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  std::unique_ptr<ClothApp> app_ptr = makeClothApp(def);
  ClothApp& app = *app_ptr;

  const ClothBaseline base = clothBaseline(app.world());
  ClothCounters counters;

  ScriptedOperator op(def.steps, def.pad_rate_hz);
  std::unique_ptr<touch::ScriptedTrack> track;
  if (def.track) track = std::make_unique<touch::ScriptedTrack>(*def.track);

  // Rendering, only when a video is asked for: MuJoCo draws the floor and shapes,
  // the cloth comes as meshes in the overlay.
  if (!opt.save_scene_path.empty()) {
    std::ofstream out(opt.save_scene_path);
    out << "<!-- sticky: the backdrop of cloth scenario " << def.name
        << " (floor, shapes, lights). The cloth is sticky's own Verlet cloth, not a MuJoCo body: it is not"
           " in this file. -->\n"
        << withCamera(clothRenderXml(def.scene), def.camera);
    if (!out) throw std::runtime_error("cannot write " + opt.save_scene_path);
    std::fprintf(stderr, "sticky: %s holds the backdrop only: the cloth is sticky's own, not MuJoCo's\n",
                 opt.save_scene_path.c_str());
  }
  mj::ModelPtr render_model;
  mj::DataPtr render_data;
  std::unique_ptr<VideoOut> video;
  if (!opt.video_path.empty()) {
    render_model = mj::loadModelFromString(clothRenderXml(def.scene));
    render_data.reset(mj_makeData(render_model.get()));
    mj_forward(render_model.get(), render_data.get());
    video = std::make_unique<VideoOut>(render_model.get(), opt, def.camera);
  }
  std::unique_ptr<std::ostream> trace;
  if (!opt.trace_path.empty()) {
    trace = openTextOutput(opt.trace_path, "trace");
    *trace << traceHeader(def, nullptr) << '\n';
  }

  CriteriaEval eval(def.criteria);
  const MeasureFn measure_now = [&](const Criterion& c) {
    if (c.measure == "finite") return cloth::allFinite(app.world().state) ? 1.0 : 0.0;
    return clothMeasure(c, app.world(), base, counters);
  };
  const double dt = app.settings().step.frame_dt_s;
  const long n_frames = static_cast<long>(std::ceil(def.time_limit_s / dt - 1e-9));
  Progress progress(opt.progress, def.name);
  cloth::StrokeRect last_creation = app.lastCreation();
  std::vector<std::vector<std::int32_t>> tris;  // visible triangles per cloth
  touch::TouchFrame latest;                     // the last frame ingested: the video's touch dots
  for (long k = 0; k <= n_frames; ++k) {
    const double t = static_cast<double>(k) * dt;
    // 1. input: the operator's events (or the raw track) up to this frame's time
    if (track) {
      for (const auto& f : track->take(t)) {
        app.ingest(f);
        latest = f;
      }
    } else {
      for (const OperatorEvent& e : op.advance(t, app.region())) {
        if (e.frame) {
          app.ingest(*e.frame);
          latest = *e.frame;
        } else if (e.command.rfind("mode:", 0) == 0) {
          // The reader accepted only known names (clothModeFromName).
          if (const auto mode = cloth::clothModeFromName(e.command.substr(5))) app.setMode(*mode);
        } else if (e.command == "hotkey:lift") {
          app.setLiftHotkey(e.on);
        } else if (e.command == "hotkey:stick_to_top") {
          app.setStickToTopOnly(e.on);
        }
      }
    }
    const cloth::StrokeRect& lc = app.lastCreation();
    if (lc.reason != last_creation.reason || lc.u_min != last_creation.u_min || lc.ok != last_creation.ok) {
      if (!lc.ok && !lc.reason.empty()) ++counters.creations_rejected;
      last_creation = lc;
    }
    counters.edits_refused = app.editsRefused();
    // 2. measures due at this time (before the step: the state at time t)
    eval.sample(t, measure_now);
    if (trace) {
      nlohmann::ordered_json j;
      j["t"] = t;
      for (const Criterion& c : def.criteria) {
        const double v = measure_now(c);
        j[c.name] = v == v ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
      }
      j["fingers"] = app.fingers().size();
      *trace << j.dump() << '\n';
    }
    if (video && video->due(t)) {
      visibleTrianglesByCloth(app, tris);
      render::Overlay ov = clothOverlay(app, tris, latest);
      setOverlayText(ov, clothStatus(app, latest));  // the live window's and replay's block
      video->frame(render_data.get(), withName(ov, def.name));
    }
    if (k == n_frames) break;
    // 3. simulate one frame
    app.step();
    progress.update(t + dt, def.time_limit_s);
  }
  std::vector<CriterionResult> judged = eval.finish(measure_now);
  if (video) {
    visibleTrianglesByCloth(app, tris);
    video->hold(render_data.get(), withVerdict(clothOverlay(app, tris, latest), def.name, judged), kVerdictHoldS);
  }
  if (trace) io::closeOutput(*trace, opt.trace_path);
  const int frames = video ? video->close() : 0;
  return finishRun(def, std::move(judged), static_cast<double>(n_frames) * dt, frames, wall0);
}

}  // namespace sticky::scenario
