// Options shared by `live` and `replay`: how touches are read and interpreted.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "touch/tuio/tuio_tracker.h"

namespace sticky::app {

struct InputOptions {
  touch::tuio::TuioSettings tuio;
  std::string app_name = "monitor";  // cloth | teleop | monitor
  std::string frames_path;           // --frames FILE.jsonl
  std::string video_path;            // --video FILE.mp4
  bool quiet = false;                // no per-frame printing
};

// Adds --app, --frames, --video, --touch-timeout, --flip-u/--flip-v/--swap-uv,
// --tilt-axis/--tilt-sign/--tilt-alpha, --quiet to `app`.
void addInputOptions(CLI::App& app, InputOptions& o);

}  // namespace sticky::app
