// A live scene: one application (cloth or teleop) as the live loop and the headless
// replay drive it: fixed steps, every touch frame in order, named hot-key actions
// (the same names are recorded as /sticky/key markers and replayed), and what the
// window draws.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/overlay.h"
#include "render/scene_renderer.h"
#include "touch/region.h"
#include "touch/touch_frame.h"

namespace sticky::live {

// A key and the action it triggers. Hold actions get down and up; the others act on
// down (and on key repeat).
struct KeyBinding {
  int key = 0;              // GLFW_KEY_*
  std::string label;        // as shown in the help overlay ("Space", "=")
  std::string action;       // name passed to LiveScene::apply and recorded
  std::string help;         // what it does
  bool hold = false;        // also sends the release
};

class LiveScene {
 public:
  virtual ~LiveScene() = default;

  virtual double dt() const = 0;    // fixed step, s (cloth: one frame; teleop: 50 Hz control)
  virtual double time() const = 0;  // simulated time, s
  // Every touch frame, in order, before the step that follows its arrival.
  virtual void ingest(const touch::TouchFrame& f) = 0;
  virtual void step() = 0;          // one fixed step (time stands still while paused)
  // A hot-key action; false if the name is unknown here.
  virtual bool apply(const std::string& action, bool down) = 0;
  virtual const std::vector<KeyBinding>& keys() const = 0;

  // What to draw. model() may change after apply("reset") (compare the pointer).
  virtual mjModel* model() = 0;
  virtual const mjData* data() = 0;
  virtual render::Overlay overlay() = 0;  // geometry only; text is set by the caller
  // Status lines as (label, value) for the overlay's text block.
  virtual std::vector<std::pair<std::string, std::string>> status() const = 0;
  virtual touch::Region region() const = 0;  // the capture / control region now
  virtual render::CameraDef camera() const = 0;
};

}  // namespace sticky::live
