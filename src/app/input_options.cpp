#include "app/input_options.h"

#include "app/cli_checks.h"
#include "touch/tuio/replay.h"

namespace sticky::app {

void addInputOptions(CLI::App& app, InputOptions& o) {
  app.add_option("--app", o.app_name, "application fed by the touches")
      ->check(CLI::IsMember({"cloth", "teleop", "monitor"}))
      ->capture_default_str();
  app.add_option("--frames", o.frames_path, "write every touch frame as a JSON line to FILE.jsonl")
      ->check(outputFileCheck(false));
  app.add_option("--video", o.video_path, "render the session to FILE.mp4")->check(outputFileCheck(false));
  app.add_option("--touch-timeout", o.tuio.touch_timeout_s,
                 "seconds without traffic from a sender after which its touches are removed (0 = never)")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  app.add_flag("--flip-u", o.tuio.flip_u, "mirror touches left-right");
  app.add_flag("--flip-v", o.tuio.flip_v, "mirror touches top-bottom");
  app.add_flag("--swap-uv", o.tuio.swap_uv, "exchange the pad's axes (device mounted sideways)");
  app.add_option("--tilt-axis", o.tuio.tilt.axis, "accelerometer component along the pad's up direction (0 x, 1 y, 2 z)")
      ->check(CLI::Range(0, 2))
      ->capture_default_str();
  app.add_option("--tilt-sign", o.tuio.tilt.sign, "+1 or -1: which way of tipping raises")
      ->check(CLI::IsMember({-1.0, 1.0}))
      ->capture_default_str();
  app.add_option("--tilt-alpha", o.tuio.tilt.alpha, "tilt low-pass factor of eq. 3.6, (0, 1]")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  app.add_flag("--quiet,-q", o.quiet, "do not print each frame");
  app.add_option("--max-output-mb", o.max_output_mb,
                 "size budget of the --record and --frames files, MB each (later input is counted, not written)")
      ->check(CLI::Range(0.001, 1e7))
      ->capture_default_str();
}

void applyRecordedSettings(const CLI::App& app, const std::string& recording, InputOptions& o) {
  const auto rec = touch::tuio::recordedSettings(recording, o.tuio);
  if (!rec) return;
  touch::tuio::TuioSettings& s = o.tuio;
  auto given = [&](const char* flag) { return app.count(flag) > 0; };
  if (!given("--touch-timeout")) s.touch_timeout_s = rec->touch_timeout_s;
  if (!given("--flip-u")) s.flip_u = rec->flip_u;
  if (!given("--flip-v")) s.flip_v = rec->flip_v;
  if (!given("--swap-uv")) s.swap_uv = rec->swap_uv;
  if (!given("--tilt-axis")) s.tilt.axis = rec->tilt.axis;
  if (!given("--tilt-sign")) s.tilt.sign = rec->tilt.sign;
  if (!given("--tilt-alpha")) s.tilt.alpha = rec->tilt.alpha;
}

}  // namespace sticky::app
