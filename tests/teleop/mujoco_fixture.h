// Test helpers for the teleop tests: a guard that fails the test on any MuJoCo warning
// (the library's user-warning hook plus the per-data warning counters), and a context
// that builds a composed scene in one line.
#pragma once

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "teleop/ik.h"
#include "teleop/robot.h"
#include "teleop/scene.h"

namespace sticky::teleop::test {

// Collects MuJoCo warnings while alive; CHECKs on destruction that none arrived.
class WarningGuard {
 public:
  WarningGuard() {
    messages().clear();
    previous_ = mju_user_warning;
    mju_user_warning = &WarningGuard::record;
  }
  ~WarningGuard() {
    mju_user_warning = previous_;
    for (const std::string& w : messages()) FAIL_CHECK("MuJoCo warning: " << w);
  }
  // Also fails on warnings MuJoCo only counted in d->warning (step-time warnings).
  static void checkData(const mjData* d) {
    for (int i = 0; i < mjNWARNING; ++i) {
      INFO("mjData warning " << i << " raised " << d->warning[i].number << " times");
      CHECK(d->warning[i].number == 0);
    }
  }
  static std::vector<std::string>& messages() {
    static std::vector<std::string> m;
    return m;
  }

 private:
  static void record(const char* msg) { messages().emplace_back(msg); }
  void (*previous_)(const char*) = nullptr;
};

// A scene, its data at the start pose, and the IK over it.
struct Context {
  mj::ModelPtr m;
  mj::DataPtr d;
  std::unique_ptr<IkModel> ik;
  std::unique_ptr<IkData> ikd;
};

inline Context makeContext(const SceneSpec& spec = SceneSpec{}) {
  Context c;
  c.m = loadScene(spec);
  c.d.reset(mj_makeData(c.m.get()));
  c.ik = std::make_unique<IkModel>(makeIkModel(c.m.get()));
  c.ikd = std::make_unique<IkData>(makeIkData(*c.ik));
  setRobotPose(c.m.get(), c.d.get(), c.ik->view, startPose().data());
  ikSyncWorld(*c.ik, *c.ikd, c.d.get());
  return c;
}

}  // namespace sticky::teleop::test
