#include "session/run.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "scenario/criteria_eval.h"
#include "scenario/observer.h"
#include "scenario/progress.h"
#include "scenario/scripted_operator.h"
#include "scenario/text_output.h"
#include "scenario/verdict_overlay.h"
#include "scenario/watching_operator.h"
#include "render/offscreen_video.h"
#include "session/cloth_session.h"
#include "session/teleop_session.h"
#include "touch/io/output_file.h"
#include "touch/track.h"

namespace sticky::session {

using namespace scenario;

namespace {

// A watching operator's task ends this long after the operator is done (let go and
// checked, or out of retries): the results' sim_time_s is then the task's time.
constexpr double kAfterDoneS = 1.0;

// The hidden conditions' errant touch (the thesis's "accidental touches"): a brief
// extra contact that is not the operator's, added to the frames the session gets.
class ErrantTouch {
 public:
  explicit ErrantTouch(const HiddenDraw& h) : h_(h) {}
  bool downAt(double t) const { return h_.errant && t >= h_.errant_t_s && t < h_.errant_t_s + h_.errant_duration_s; }
  // f, with the errant touch if it is down at time t.
  touch::TouchFrame over(touch::TouchFrame f, double t) const {
    if (!downAt(t)) return f;
    touch::Touch e;
    e.uid = std::int64_t{1} << 40;  // after every operator touch in arrival order
    e.id = 1 << 20;
    e.source = "errant";
    e.u = h_.errant_u;
    e.v = h_.errant_v;
    f.touches.push_back(e);
    return f;
  }

 private:
  HiddenDraw h_;
};

}  // namespace

std::unique_ptr<Session> makeSession(const ScenarioDef& def) {
  if (def.app == "cloth") return std::make_unique<ClothSession>(def);
  return std::make_unique<TeleopSession>(def);
}

RunResult runScenario(const ScenarioDef& def, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  std::unique_ptr<Session> session = makeSession(def);
  RunResult r = runScenario(def, opt, *session);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

RunResult runScenario(const ScenarioDef& def, const RunOptions& opt, Session& session) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (!opt.save_scene_path.empty()) session.saveScene(opt.save_scene_path);

  // The operator. What it sees of the scene (observer.h) comes at a person's rate and
  // delay, recorded from the true state when a sample is due.
  Observer observer(def.task ? def.task->observe : ObserveSettings{});
  const bool watchable = session.observe().has_value();
  double now_s = 0;
  const ObjectLocator locate = [&](const std::string& name) -> std::optional<std::array<double, 2>> {
    const Observation& seen = observer.seen(now_s);
    auto it = seen.objects.find(name);
    if (it == seen.objects.end()) return std::nullopt;
    return std::array<double, 2>{it->second.x, it->second.y};
  };
  ScriptedOperator op(def.steps, def.pad_rate_hz, 0.1, watchable ? locate : nullptr, session.edgeScroll());
  std::unique_ptr<WatchingOperator> watcher;
  if (def.task) watcher = std::make_unique<WatchingOperator>(*def.task, def.pad_rate_hz, session.edgeScroll());
  double watcher_done_s = -1;
  std::unique_ptr<touch::ScriptedTrack> track;
  if (def.track) track = std::make_unique<touch::ScriptedTrack>(*def.track);
  const ErrantTouch errant(def.hidden);
  touch::TouchFrame from_operator;  // the operator's latest frame
  bool errant_down = false;         // as in the frame last handed to the session

  CriteriaEval eval(def.criteria);
  // operator_done is the runner's: the watching operator lives here, not in the session.
  const MeasureFn measure = [&](const Criterion& c) {
    if (c.measure == "operator_done") return watcher && watcher->done() && !watcher->gaveUp() ? 1.0 : 0.0;
    return session.measure(c);
  };
  std::unique_ptr<render::OffscreenVideo> video;
  if (!opt.video_path.empty()) {
    render::RendererSettings rs;
    rs.width = opt.width, rs.height = opt.height, rs.shadows = opt.shadows;
    video = std::make_unique<render::OffscreenVideo>(opt.video_path, session.model(), rs, opt.fps, session.camera());
  }
  const auto overlayNow = [&] {  // what the video shows: the session's overlay and status, the name
    render::Overlay ov = session.overlay();
    setOverlayText(ov, session.status());
    return withName(ov, def.name);
  };
  std::unique_ptr<std::ostream> trace;
  if (!opt.trace_path.empty()) {
    trace = openTextOutput(opt.trace_path, "trace");
    *trace << session.traceHeader() << '\n';
  }

  const double dt = session.dt();
  const long n_steps = static_cast<long>(std::ceil(def.time_limit_s / dt - 1e-9));
  Progress progress(opt.progress, def.name);
  long end_k = n_steps;
  double step_wall_s = 0;  // wall time of the steps alone
  for (long k = 0; k <= end_k; ++k) {
    const double t = static_cast<double>(k) * dt;
    // 1. the end
    if (watcher_done_s >= 0 && t >= watcher_done_s + kAfterDoneS) end_k = k;
    // 2. input up to t
    if (observer.due(t)) {
      if (std::optional<Observation> o = session.observe()) {
        o->t_s = t;
        observer.record(std::move(*o));
      }
    }
    now_s = t;
    bool fresh = false;
    const auto take = [&](std::vector<OperatorEvent> events) {
      for (OperatorEvent& e : events) {
        if (e.frame) {
          from_operator = std::move(*e.frame);
          session.ingest(errant.over(from_operator, t));
          fresh = true;
        } else {
          session.command(e.command, e.on);  // the reader accepted only known commands
        }
      }
    };
    if (track) {
      for (const touch::TouchFrame& f : track->take(t)) session.ingest(f);
    } else {
      if (watcher) {
        take(watcher->advance(t, session.region(), observer.seen(t)));
        if (watcher->done() && watcher_done_s < 0) watcher_done_s = t;
      } else {
        take(op.advance(t, session.region()));
      }
      const bool down = errant.downAt(t);
      if (!fresh && down != errant_down) {  // the errant touch came or went: a new frame at t
        touch::TouchFrame f = errant.over(from_operator, t);
        f.t_s = t;
        session.ingest(f);
      }
      errant_down = down;
    }
    // 3. report the state at t
    eval.sample(t, measure);
    if (trace) {
      const std::string line = session.traceBeforeStep(t);
      if (!line.empty()) *trace << line << '\n';
    }
    if (video && video->due(t)) video->frame(session.data(), overlayNow());
    if (k == end_k) break;
    // 4. step
    const auto step0 = std::chrono::steady_clock::now();
    session.step();
    step_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - step0).count();
    if (trace) {
      std::string line = session.traceAfterStep();
      // The watching operator's phase, after the session's fields (docs/formats.md).
      if (watcher && !line.empty())
        line.insert(line.size() - 1, std::string(",\"operator\":\"") + watcher->phaseName() + "\"");
      if (!line.empty()) *trace << line << '\n';
    }
    progress.update(t + dt, def.time_limit_s);
  }
  std::vector<CriterionResult> judged = eval.finish(measure);
  if (video) video->hold(session.data(), withVerdict(session.overlay(), def.name, judged), kVerdictHoldS);
  if (trace) io::closeOutput(*trace, opt.trace_path);
  const int frames = video ? video->close() : 0;
  RunResult r = finishRun(def, std::move(judged), static_cast<double>(end_k) * dt, frames, wall0);
  session.report(r);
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
                        {"gave_up", watcher->gaveUp() ? 1.0 : 0.0}, {"done_s", watcher_done_s},
                        {"failed_checks", watcher->failedChecks()}};
  r.step_wall_s = step_wall_s;
  return r;
}

}  // namespace sticky::session
