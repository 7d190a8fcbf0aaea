// One session layer under every driver: a scenario run and a headless replay of the
// frames and commands the run handed its session reach the same state bit for bit;
// the live window draws a teleop scenario's goals as its videos do.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "live/replay_video.h"
#include "scenario/scenario_file.h"
#include "session/run.h"
#include "session/teleop_session.h"

using namespace sticky;

namespace {

// A session that hands every call to another and keeps the touch frames and script
// commands it was given, with the session's time when they came.
class RecordingSession : public session::Session {
 public:
  explicit RecordingSession(session::Session& s) : s_(s) {}
  std::vector<touch::TouchFrame> frames;
  std::vector<live::KeyEvent> commands;  // the command as the action, its time and state

  double dt() const override { return s_.dt(); }
  double time() const override { return s_.time(); }
  void ingest(const touch::TouchFrame& f) override {
    frames.push_back(f);
    s_.ingest(f);
  }
  bool apply(const std::string& a, bool down) override { return s_.apply(a, down); }
  const std::vector<session::KeyBinding>& keys() const override { return s_.keys(); }
  bool command(const std::string& c, bool on) override {
    commands.push_back({s_.time(), c, on});
    return s_.command(c, on);
  }
  void step() override { s_.step(); }
  const mjModel* model() override { return s_.model(); }
  const mjData* data() override { return s_.data(); }
  render::Overlay overlay() override { return s_.overlay(); }
  scenario::StatusLines status() const override { return s_.status(); }
  touch::Region region() const override { return s_.region(); }
  render::CameraDef camera() const override { return s_.camera(); }
  double measure(const scenario::Criterion& c) override { return s_.measure(c); }
  std::string traceHeader() const override { return s_.traceHeader(); }
  std::string traceBeforeStep(double t) override { return s_.traceBeforeStep(t); }
  std::string traceAfterStep() override { return s_.traceAfterStep(); }
  void saveScene(const std::string& path) const override { s_.saveScene(path); }
  void report(scenario::RunResult& r) const override { s_.report(r); }
  std::optional<scenario::Observation> observe() const override { return s_.observe(); }
  scenario::EdgeScrollSettings edgeScroll() const override { return s_.edgeScroll(); }

 private:
  session::Session& s_;
};

// Runs `file` on seed 0 through a recording session; replays what it recorded into a
// fresh session of the same scene over the run's length; returns both sessions'
// final qpos (teleop) or both final traces' last records (cloth) for comparison.
struct Both {
  std::string run, replay;
};

std::string teleopState(session::Session& s) {
  const mjModel* m = s.model();
  return std::string(reinterpret_cast<const char*>(s.data()->qpos), sizeof(mjtNum) * static_cast<size_t>(m->nq)) +
         std::string(reinterpret_cast<const char*>(s.data()->qvel), sizeof(mjtNum) * static_cast<size_t>(m->nv));
}

Both runThenReplay(const std::string& file, bool teleop, size_t* n_frames) {
  const scenario::ScenarioDef def = scenario::loadScenario(STICKY_SOURCE_DIR "/scenarios/" + file, 0);
  std::unique_ptr<session::Session> ran = session::makeSession(def);
  RecordingSession rec(*ran);
  const scenario::RunResult r = session::runScenario(def, {}, rec);
  REQUIRE(rec.commands.empty());  // the scenarios chosen send touches only
  *n_frames = rec.frames.size();

  std::unique_ptr<session::Session> again = session::makeSession(def);
  touch::tuio::ReplayResult recording;
  recording.frames = rec.frames;
  recording.end_s = r.sim_time_s;
  live::replayScene(*again, recording, {}, {});
  Both b;
  b.run = teleop ? teleopState(*ran) : ran->traceBeforeStep(ran->time());
  b.replay = teleop ? teleopState(*again) : again->traceBeforeStep(again->time());
  CHECK(again->time() == Approx(ran->time()).margin(1e-9));
  return b;
}

}  // namespace

TEST_CASE("sessions: a teleop run's frames replayed give the run's final state bit for bit", "[session]") {
  size_t n = 0;
  const Both b = runThenReplay("teleop/slide_screwdriver.yaml", true, &n);
  CHECK(n > 50);
  CHECK(b.run == b.replay);
}

TEST_CASE("sessions: a cloth run's frames replayed give the run's final measures", "[session]") {
  size_t n = 0;
  const Both b = runThenReplay("cloth/translate.yaml", false, &n);
  CHECK(n > 50);
  CHECK_FALSE(b.run.empty());
  CHECK(b.run == b.replay);
}

TEST_CASE("sessions: the live teleop session draws the scenario's object goals", "[session]") {
  const scenario::ScenarioDef def =
      scenario::loadScenario(STICKY_SOURCE_DIR "/scenarios/teleop/pick_place_cup.yaml", 0);
  const scenario::Criterion* goal = nullptr;
  for (const scenario::Criterion& c : def.criteria)
    if (c.measure == "object_goal_distance") goal = &c;
  REQUIRE(goal);
  session::TeleopSession s(def);
  bool drawn = false;
  for (const render::Overlay::Rect& r : s.overlay().regions)
    drawn = drawn || (r.center[0] == goal->goal[0] && r.center[1] == goal->goal[1] &&
                      r.half_x == goal->max.value_or(0.02));
  CHECK(drawn);
}
