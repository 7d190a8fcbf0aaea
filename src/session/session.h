// A session: one application (cloth or teleop) on a scenario's scene, as every driver
// runs it. The scenario runner (session/run.h), the live window (live/live_loop.h) and
// headless replay (live/replay_video.h) all do the same four things with it:
//   ingest   touch frames in arrival order, hot-key actions by name, a script's commands
//   step     one fixed step of dt() (cloth: a frame; teleop: a 50 Hz control step)
//   draw     model() + data() under overlay() with status() as its text, from camera()
//   report   a criterion's measure now, the trace records, the results' app fields
// The drivers differ only in where input comes from and in what time steps are taken.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/overlay.h"
#include "render/scene_renderer.h"
#include "scenario/observer.h"
#include "scenario/results.h"
#include "scenario/scenario_def.h"
#include "scenario/scene_overlay.h"
#include "scenario/scripted_operator.h"
#include "touch/region.h"
#include "touch/touch_frame.h"

namespace sticky::session {

// A key and the action it triggers. Hold actions get down and up; the others act on
// down (and on key repeat).
struct KeyBinding {
  int key = 0;              // GLFW_KEY_*
  std::string label;        // as shown in the help overlay ("Space", "=")
  std::string action;       // name passed to Session::apply and recorded as /sticky/key
  std::string help;         // what it does
  bool hold = false;        // also sends the release
};

class Session {
 public:
  virtual ~Session() = default;

  // ---- clock
  virtual double dt() const = 0;    // fixed step, s
  virtual double time() const = 0;  // simulated time, s

  // ---- input
  // Every touch frame, in order, before the step that follows its arrival.
  virtual void ingest(const touch::TouchFrame& f) = 0;
  // A hot-key action (keys()); false if the name is unknown here.
  virtual bool apply(const std::string& action, bool down) = 0;
  virtual const std::vector<KeyBinding>& keys() const = 0;
  // A scenario step's command ("mode:NAME", or "hotkey:NAME" set to `on`: a state,
  // where a key toggles); false if unknown here. The reader accepts only known ones.
  virtual bool command(const std::string& command, bool on) = 0;

  // ---- step: one fixed step (time stands still while paused)
  virtual void step() = 0;

  // ---- draw. model() may change after apply("reset") (compare the pointer).
  virtual const mjModel* model() = 0;
  virtual const mjData* data() = 0;
  virtual render::Overlay overlay() = 0;  // geometry; the driver sets text from status()
  virtual scenario::StatusLines status() const = 0;
  virtual touch::Region region() const = 0;  // the capture / control region now
  virtual render::CameraDef camera() const = 0;

  // ---- report
  // The criterion's measure now (scenario/measure_registry.h; NaN where it has no
  // value, e.g. a towel measure without a towel). Throws std::logic_error for a
  // registered measure this session does not compute.
  virtual double measure(const scenario::Criterion& c) = 0;
  // The trace's first line (scenario/trace_header.h).
  virtual std::string traceHeader() const = 0;
  // A trace record (one JSON line, docs/formats.md) or "": of the state at time t
  // before its step (cloth: the criteria's measures), and of the step just taken
  // (teleop: what the control step did).
  virtual std::string traceBeforeStep(double /*t*/) { return {}; }
  virtual std::string traceAfterStep() { return {}; }
  // Writes the scene as MuJoCo XML (--save-scene). Throws std::runtime_error.
  virtual void saveScene(const std::string& path) const = 0;
  // The results' fields only this application has (warnings, stall fraction, ...).
  virtual void report(scenario::RunResult& /*r*/) const {}

  // ---- what a scripted or watching operator needs (scenario runs)
  // The true object poses and fingertips now, for the observation channel; none when
  // the scene has nothing to watch.
  virtual std::optional<scenario::Observation> observe() const { return std::nullopt; }
  // How drags beyond the pad wait at its edge (teleop: while the region scrolls).
  virtual scenario::EdgeScrollSettings edgeScroll() const { return {}; }
};

}  // namespace sticky::session
