// sticky: the command line. Subcommands and their options are the public interface
// described in DESIGN.md; exit codes 0 done, 1 task failed, 2 bad input or usage.
#include <csignal>
#include <cstdio>
#include <exception>
#include <map>

#include "app/commands.h"
#include "data/data_dir.h"
#include "mj/mj.h"
#include "touch/input_error.h"
#include "version/version.h"

int main(int argc, char** argv) {
  sticky::mj::sendWarningsToStderr();
  // A pipe whose reader died (ffmpeg) must be a write error we report, not a signal.
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"sticky: sticky-finger manipulation testbed (Verlet cloth and SDA10 + Shadow Hand teleoperation)",
               "sticky"};
  app.set_version_flag("--version", std::string("sticky ") + sticky::kVersion + " (commit " + sticky::kGitCommit + ")");
  app.require_subcommand(0, 1);
  app.footer("With no subcommand: the default demo (the pill-bottle pick-and-place scenario, video in out/demo.mp4).\n"
             "Reference: docs/cli.md; output formats: docs/formats.md.");
  std::string data_dir;
  app.add_option("--data-dir", data_dir,
                 "folder holding models/ and scenarios/ (default: $STICKY_DATA, an install's share/sticky, else "
                 "the source tree); before the subcommand")
      ->check(CLI::ExistingDirectory);
  std::map<CLI::App*, sticky::app::Runner> runners;
  auto add = [&](const char* name, const char* help, sticky::app::Runner (*fn)(CLI::App&)) {
    CLI::App* sub = app.add_subcommand(name, help);
    runners[sub] = fn(*sub);
  };
  add("run", "play one scenario headless (video, results, trace on request)", sticky::app::addRun);
  add("sweep", "run scenarios over a range of seeds", sticky::app::addSweep);
  add("merge", "combine sweep results into one table", sticky::app::addMerge);
  add("live", "a live session from TUIO touches on UDP", sticky::app::addLive);
  add("replay", "replay a recorded session through the same input path", sticky::app::addReplay);
  add("bench", "benchmarks: speed against error", sticky::app::addBench);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (!data_dir.empty()) sticky::setDataDir(data_dir);
  try {
    for (const auto& [sub, run] : runners)
      if (sub->parsed()) return run();
    return sticky::app::runDefaultDemo();
  } catch (const sticky::InputError& e) {
    std::fprintf(stderr, "sticky: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sticky: error: %s\n", e.what());
    return 2;
  }
}
