// Runs a scenario: its session (cloth or teleop) driven by its operator (the scripted
// steps, the watching operator of a task, or a raw track), judged by its criteria,
// with the trace, video and saved scene the options ask for. One runner for both
// applications; each step k at t = k dt:
//   1. the end: a watching operator's task ends a second after it is done
//   2. input: the observation channel records the scene when due; every operator
//      event up to t (touch frames with the errant touch of the hidden conditions
//      added while it is down, then script commands) goes to the session
//   3. report: the criteria sample the state at t; the trace's record before the
//      step; a video frame when due
//   4. step: one fixed step; the trace's record after it
#pragma once

#include <memory>

#include "scenario/results.h"
#include "scenario/run_options.h"
#include "scenario/scenario_def.h"
#include "session/session.h"

namespace sticky::session {

// The session of the scenario's application on its scene (def.app "cloth" or "teleop").
// Throws std::runtime_error if the scene cannot be built.
std::unique_ptr<Session> makeSession(const scenario::ScenarioDef& def);

// Runs the scenario on makeSession(def).
scenario::RunResult runScenario(const scenario::ScenarioDef& def, const scenario::RunOptions& opt);
// Runs the scenario on `session`, which must be def's, fresh (time 0, nothing ingested).
scenario::RunResult runScenario(const scenario::ScenarioDef& def, const scenario::RunOptions& opt, Session& session);

}  // namespace sticky::session
