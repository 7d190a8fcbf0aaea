// TeleopApp: touch frames in, robot motion out (thesis ch. 3). One control step at
// 50 Hz runs the named stages in order:
//   registration -> region scroll -> fingertip targets -> IK -> actuators -> physics,
// where physics is MuJoCo stepped at its own timestep (with gravity compensation in
// code) until the next control step. The IK integrates the commanded pose (open loop,
// as in §3.5.1); objects for its collision check come from the simulation.
#pragma once

#include <array>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "teleop/control_region.h"
#include "teleop/ik.h"
#include "teleop/registration.h"
#include "teleop/scene.h"
#include "touch/touch_frame.h"

namespace sticky::teleop {

// Something simulated beside MuJoCo and coupled to it at the physics rate (the towel).
// Called once per physics step, between mj_step1 and mj_step2: positions and
// velocities are current for the step's start, gravity compensation is written;
// forces it adds to xfrc_applied act during the step.
class PhysicsHook {
 public:
  virtual ~PhysicsHook() = default;
  virtual void physicsStep(const mjModel* m, mjData* d) = 0;
};

struct TeleopSettings {
  SceneSpec scene;           // what the scene holds (robot always; table, objects...)
  IkSettings ik;             // ik.dt_s is the control period (50 Hz)
  RegionSettings region;
};

class TeleopApp {
 public:
  explicit TeleopApp(const TeleopSettings& s);
  // The same, on an already compiled scene (not owned; must outlive the app).
  TeleopApp(const TeleopSettings& s, const mjModel* scene);

  // One control step. `frame` is the latest touch state (nullptr: unchanged since the
  // last step). Advances simulated time by the control period.
  void step(const touch::TouchFrame* frame);
  // Steps until the source is finished and its last frame consumed, or until
  // max_time_s; writes one trace line per control step when trace is given.
  void run(touch::TouchSource& source, double max_time_s, std::ostream* trace = nullptr);

  // Live hot-keys. reRegister: forget the finger assignment; the next step assigns
  // the current touches afresh in uid order. raiseRegion: moves the control region
  // along z by dz_m, kept within [region.z_min_m, region.z_max_m].
  void reRegister() { reg_ = Registration{}; }
  void raiseRegion(double dz_m);
  // Runs hook (not owned; must outlive the app or be unset with nullptr) in every
  // physics step from now on.
  void setPhysicsHook(PhysicsHook* hook) { hook_ = hook; }

  // The DESIGN.md teleop trace line of the current state (no newline).
  std::string traceLine() const;
  // Writes the scene as MJCF: the composed XML when the app built the scene, else
  // mj_saveLastXML. False on failure.
  bool saveScene(const std::string& path, std::string* error = nullptr) const;

  double time() const { return t_s_; }
  int physicsStepsPerControl() const { return substeps_; }
  const mjModel* model() const { return m_; }
  mjData* data() { return d_.get(); }
  const mjData* data() const { return d_.get(); }
  const IkModel& ikModel() const { return *ik_; }
  const IkData& ik() const { return *ikd_; }
  const ControlRegion& region() const { return region_; }
  const Registration& registration() const { return reg_; }
  const TeleopSettings& settings() const { return s_; }

 private:
  void init();
  TeleopSettings s_;
  std::string xml_;            // composed scene (empty when given a compiled one)
  mj::ModelPtr owned_;
  const mjModel* m_ = nullptr;
  mj::DataPtr d_;
  std::unique_ptr<IkModel> ik_;
  std::unique_ptr<IkData> ikd_;
  ControlRegion region_;
  Registration reg_;
  touch::TouchFrame frame_;
  double t_s_ = 0;
  int substeps_ = 10;
  PhysicsHook* hook_ = nullptr;
};

// The bodies of the forbidden contacts that refused the last IK step (IkData::stall_contacts),
// as (body, body) names of model m, each pair once in the order first met; empty when
// the step was not refused. m is the model the IK was built on (same geom ids).
std::vector<std::pair<std::string, std::string>> stallBodyPairs(const mjModel* m, const IkData& ik);

}  // namespace sticky::teleop
