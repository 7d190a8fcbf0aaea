// The towel of robot scenes: our Verlet cloth running beside MuJoCo, coupled one way.
// MuJoCo moves the robot; the robot's collision geoms and the table are colliders for
// the cloth, rebuilt from the MuJoCo state every control step; the cloth never
// pushes back on MuJoCo. Particles squeezed between a fingertip and a surface (the
// table, or cloth lying on it), or between two fingertips, stick to that fingertip
// while the squeeze lasts (the cloth's sticky-finger anchors, held by a fingertip
// instead of a touch). See docs/scenarios.md for what this leaves out.
#pragma once

#include <array>
#include <vector>

#include <mujoco/mujoco.h>

#include "cloth/cloth_world.h"
#include "cloth/step_settings.h"
#include "scenario/scenario_def.h"
#include "teleop/robot.h"

namespace sticky::scenario {

struct TowelSettings {
  cloth::StepSettings step;           // frame = one 50 Hz control period (set in the ctor)
  int substeps = 2;                   // cloth substeps per control period
  double squeeze_gap_m = 0.004;       // a fingertip this close to the surface (or to
                                      // another fingertip) squeezes what lies between
  double release_gap_m = 0.008;       // ...and lets go beyond this (hysteresis)
  double capture_radius_m = 0.012;    // particles within this xy distance stick
};

class Towel {
 public:
  // A towel from a cloth piece lying on the table top (piece.z is ignored: it rests
  // at table_top_z + the surface offset). `view` names the robot's geoms.
  Towel(const ClothPiece& piece, const mjModel* m, const teleop::RobotView& view, double control_dt_s,
        const TowelSettings& settings = {});

  // One control period: colliders from the MuJoCo state d (positions must be current),
  // squeezes start and end, and the cloth steps.
  void step(const mjModel* m, const mjData* d);

  const cloth::ClothWorld& world() const { return world_; }
  int heldParticles() const;  // particles stuck to fingertips now
  int squeezes() const;       // fingertips holding cloth now

 private:
  struct Tip {
    int geom = -1;                  // the fingertip's collision geom (a capsule)
    cloth::AnchorId anchor;         // valid while squeezing
    std::array<float, 3> p{0, 0, 0};  // the tip's lowest surface point, world
  };
  void buildColliders(const mjModel* m, const mjData* d);
  void updateSqueezes(const mjModel* m, const mjData* d);

  TowelSettings settings_;
  double dt_s_;
  float table_top_z_ = 0;
  std::vector<int> robot_geoms_;    // collision geoms of the robot (colliders)
  int n_static_colliders_ = 0;      // the table's, first in world_.colliders
  std::vector<Tip> tips_;
  cloth::ClothWorld world_;
};

}  // namespace sticky::scenario
