// `sticky run`, `sweep`, `merge`: scenario commands. Their options are parsed (so
// scripts get usage errors now), but scenarios are not built yet: they say so and
// exit 2 rather than pretending to succeed.
#include <cstdio>

#include "app/commands.h"

namespace sticky::app {

namespace {

int notYet(const char* what) {
  std::fprintf(stderr, "sticky %s: not available yet (scenarios are not built yet)\n", what);
  return 2;
}

struct RunOptions {
  std::string scenario, video, size = "1280x720", results, trace, save_scene;
  long seed = -1;
  int fps = 30;
};

}  // namespace

Runner addRun(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.add_option("SCENARIO", o->scenario, "scenario file (YAML)")->required();
  app.add_option("--seed", o->seed, "random seed (overrides the scenario's)");
  app.add_option("--video", o->video, "render to FILE.mp4");
  app.add_option("--size", o->size, "video size WxH")->capture_default_str();
  app.add_option("--fps", o->fps, "video frame rate")->capture_default_str();
  app.add_option("--results", o->results, "write results to FILE.json");
  app.add_option("--trace", o->trace, "write a trace to FILE.jsonl");
  app.add_option("--save-scene", o->save_scene, "write the composed scene to FILE.xml");
  return [] { return notYet("run"); };
}

Runner addSweep(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto seeds = std::make_shared<std::string>();
  auto shard = std::make_shared<std::string>();
  auto dir = std::make_shared<std::string>();
  app.add_option("SCENARIO", *files, "scenario files")->required();
  app.add_option("--seeds", *seeds, "seed range A..B")->required();
  app.add_option("--shard", *shard, "run only shard I of N (I/N)");
  app.add_option("--results-dir", *dir, "directory for the JSON results");
  return [] { return notYet("sweep"); };
}

Runner addMerge(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  app.add_option("DIR", *dir, "directory of sweep results")->required();
  return [] { return notYet("merge"); };
}

}  // namespace sticky::app
