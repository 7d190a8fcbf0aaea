// Options shared by `live` and `replay`: how touches are read and interpreted.
#pragma once

#include <cstdint>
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
  double max_output_mb = 1024;       // size budget of --record and --frames, each (docs/budgets.md)
  std::uint64_t maxOutputBytes() const { return static_cast<std::uint64_t>(max_output_mb * 1048576.0); }
};

// Adds --app, --frames, --video, --touch-timeout, --flip-u/--flip-v/--swap-uv,
// --tilt-axis/--tilt-sign/--tilt-alpha, --quiet to `app`.
void addInputOptions(CLI::App& app, InputOptions& o);

// For `replay`: the receiver settings the recording stores (/sticky/settings), except
// those given on this command line, which win. A recording without the marker
// (an oscdump capture, an older sticky) keeps the command line's settings.
void applyRecordedSettings(const CLI::App& app, const std::string& recording, InputOptions& o);

}  // namespace sticky::app
