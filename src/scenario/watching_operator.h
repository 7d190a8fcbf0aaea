// The watching operator (issue 12): a slide or pick-and-place done as a person at the
// screen would. It sees the scene only through an Observation (observer.h: a person's
// rate and delay), places its fingers relative to the object it sees, checks progress
// and corrects within TaskDef::retries a phase: re-places fingers when a push stops
// making progress, re-grasps deeper after a slip or a drop, finds the grasp height and
// lifts by tilt, re-registers its fingers (the re-register hot-key) when a finger is
// not where its touch puts it. It acts only through touches, hot-keys and tilt, and
// it is never told the hidden conditions (scenario_def.h HiddenDef).
//
// Carries longer than the region use edge scrolling: the fingers stop together where
// the first meets the hold line (EdgeScrollSettings) and stay while the region
// scrolls, then follow their targets off the margin once those come inside.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenario/observer.h"
#include "scenario/scenario_def.h"
#include "scenario/scripted_operator.h"
#include "touch/region.h"
#include "touch/tilt.h"

namespace sticky::scenario {

class WatchingOperator {
 public:
  WatchingOperator(const TaskDef& task, double pad_rate_hz, EdgeScrollSettings edge, double tilt_alpha = 0.1);

  // Events of every pad sample at times <= t_s not yet taken, oldest first. `seen` is
  // what the operator sees now; `region` the control region drawn on the screen.
  std::vector<OperatorEvent> advance(double t_s, const touch::Region& region, const Observation& seen);
  bool done() const { return phase_ == Phase::Done; }
  bool gaveUp() const { return gave_up_; }
  const char* phaseName() const;
  int corrections() const { return corrections_; }      // re-placements and re-grasps
  int failedChecks() const { return restarts_; }        // checks after letting go that found
                                                        // the object away from the goal
  int reregistrations() const { return reregistrations_; }

 private:
  enum class Phase { Wait, Center, Rise, Place, Settle, Push, Height, Close, Lift, Carry, Lower, Open, Withdraw, Release, Check, Done };
  struct Finger {
    std::int64_t uid = 0;
    std::int32_t id = 0;
    int robot = 0;                      // thumb 0 .. little 4 (the registration order)
    double u = 0, v = 0, du = 0, dv = 0;
    std::array<double, 2> target{0, 0};  // world xy it is heading to
  };

  void decide(double t, const touch::Region& region, const Observation& seen, std::vector<OperatorEvent>& out);
  // What one decision works from: the pad sample's time, the region on the screen, what
  // is seen (o: the task's object; fresh: a new observation since the last decision),
  // the seen object's xy offset to the goal (world m) and its length, the task's kind.
  struct Look {
    double t;
    const touch::Region& region;
    const Observation& seen;
    const SeenPose& o;
    bool fresh;
    std::array<double, 2> to_goal;
    double remaining;
    bool slide, push;  // a slide; a push slide (fingers behind the object)
    std::vector<OperatorEvent>& out;
  };
  // One function a phase (decide dispatches on phase_): each acts and may enter another.
  void onWait(const Look& l);
  void onCenter(const Look& l);
  void onPlace(const Look& l);
  void onSettle(const Look& l);
  void onHeight(const Look& l);
  void onPush(const Look& l);
  void onClose(const Look& l);
  void onLift(const Look& l);
  void onCarry(const Look& l);
  void onLower(const Look& l);
  void onOpen(const Look& l);
  void onWithdraw(const Look& l);
  void onRelease(const Look& l);
  void onCheck(const Look& l);
  void onRise(const Look& l);
  void moveFingers(const touch::Region& region);
  void pressAll(const std::map<std::string, std::array<double, 2>>& world, const touch::Region& region);
  void liftAll() { fingers_.clear(); }
  void openFromHere(const touch::Region& region);
  void reregister(double t, double wait_s, std::vector<OperatorEvent>& out);
  void enter(Phase p, double t);
  void beginCarry(double t, const SeenPose& o, const Observation& seen);  // notes the grip, then carries
  // Counts a correction against `count` (a phase's, by default); false (and Done) when
  // none is left.
  bool retry(double t, int& count);
  bool retry(double t) { return retry(t, phase_retries_); }
  // Slide: contact points turned to push along d (unit, world xy).
  std::map<std::string, std::array<double, 2>> slidePoints(const SeenPose& o, std::array<double, 2> d,
                                                           double along) const;
  // Pick-and-place: contact points pushed out (+) or in (-) along each offset by `out_m`.
  std::map<std::string, std::array<double, 2>> pinchPoints(const SeenPose& o, double out_m) const;
  std::array<double, 3> meanTip(const Observation& seen) const;  // mean seen position of the task's fingertips
  double tipHeight(const Observation& seen) const;  // mean seen height of the task's fingertips
  // The seen object's xy offset from the mean seen xy of the task's fingertips, world m.
  std::array<double, 2> offsetAmongTips(const SeenPose& o, const Observation& seen) const;
  bool misregistered(const touch::Region& region, const Observation& seen, double limit_m) const;
  touch::TouchFrame snapshot(double t) const;

  TaskDef task_;
  EdgeScrollSettings edge_;
  double dt_s_;
  long sample_ = 0;
  Phase phase_ = Phase::Wait;
  double phase_t0_ = 0;
  int phase_retries_ = 0;   // this phase's corrections (reset as the next phase begins)
  int restarts_ = 0;        // the check's corrections: attempts begun again after letting
                            // go away from the goal (never reset: each attempt passes
                            // through the phases that reset phase_retries_)
  int corrections_ = 0, reregistrations_ = 0;
  bool gave_up_ = false;
  std::map<std::string, Finger> fingers_;
  std::int64_t next_uid_ = 1;
  std::int32_t next_id_ = 1;
  double speed_m_s_ = 0;                // the fingers' speed now
  double grip_yaw_ = 0;                 // the object's seen yaw as the fingers closed (fingers_in_object_frame)
  touch::TiltFilter tilt_filter_;
  double tilt_raw_ = 0;
  std::optional<double> tilt_;
  double seen_t_ = -1;                  // the observation acted on last
  // Task memory: what the operator noted when a phase began.
  std::array<double, 2> push_dir_{1, 0};
  double progress_ref_ = 0, progress_t_ = 0;
  double rest_z_ = 0;                   // the object's height when first seen, resting
  double grip_tip_z_ = 0, grip_obj_z_ = 0;
  std::array<double, 2> grip_offset_{0, 0};  // offsetAmongTips as the carry began
  double squeeze_m_ = 0;
  double pulse_end_s_ = -1;             // Height: the running tilt pulse ends here
  int pulses_ = 0;
  double misreg_since_ = -1, reregister_wait_ = -1;
  double near_since_ = -1;
  double lower_last_z_ = 0;            // Lower: the object's height at the last look
  std::array<double, 2> center_dir_{0, 0};  // Center: the pad direction dragged toward
  std::optional<touch::TouchFrame> last_;
};

}  // namespace sticky::scenario
