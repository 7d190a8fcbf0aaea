// The towel of robot scenes: our Verlet cloth stepped with MuJoCo (every physics step
// or every other) and coupled to it both ways by frictional contact
// (towel_contact.h). Each towel step (a TeleopApp PhysicsHook, between mj_step1 and
// mj_step2):
//   cloth step (integrate, constraints; h = one or two MuJoCo timesteps, one substep;
//   the constraint passes on the grid's rows, towel_grid.h, the cloth solver's bits) ->
//   contact with every collidable geom (robot links, table, objects, floor) ->
//   the contact forces into xfrc_applied for the step about to run.
// Nothing attaches a particle to a fingertip: a fingertip holds the towel only as far
// as friction allows (a pinch squeezes it between two tips; a drag presses it to the
// table). See docs/scenarios.md "The towel" for what this leaves out.
#pragma once

#include <memory>

#include <mujoco/mujoco.h>

#include "cloth/cloth_world.h"
#include "cloth/step_settings.h"
#include "scenario/scenario_def.h"
#include "scenario/towel_contact.h"
#include "scenario/towel_grid.h"
#include "teleop/robot.h"
#include "teleop/teleop_app.h"

namespace sticky::scenario {

struct TowelSettings {
  // The towel steps once every this many MuJoCo steps (h = that many timesteps).
  // 1, the physics rate: at 2 (250 Hz, half the cost) the coupling is stable but its
  // compression stiffness cap (k h^2/M) is four times softer and the scripted
  // pinch-drag no longer holds the towel.
  int physics_steps_per_step = 1;
  // The cloth's solver; frame = one towel step, 1 substep, no floor and no colliders
  // of its own (set in the ctor). Its 5 constraint passes a step: at 2 the towel
  // stretches enough that a two-finger drag leaves it 40% short.
  cloth::StepSettings step;
  TowelContactSettings contact;
};

class Towel : public teleop::PhysicsHook {
 public:
  // A towel from a cloth piece lying on the table top (piece.z is ignored: particle
  // centres rest one particle radius above the top), of piece.mass_kg. `view` names
  // the robot's fingertips. Steps by physics_steps_per_step · m->opt.timestep.
  Towel(const ClothPiece& piece, const mjModel* m, const teleop::RobotView& view, const TowelSettings& settings = {});

  // One physics step (see the header comment). d: positions and velocities current.
  void physicsStep(const mjModel* m, mjData* d) override;

  const cloth::ClothWorld& world() const { return world_; }
  const TowelContactModel& contactModel() const { return contact_model_; }
  const TowelContactState& contact() const { return contact_; }
  // Particles in static friction with a fingertip in the last physics step (held by
  // friction, not attached).
  int heldParticles() const { return contact_.sticking; }
  // Wall time spent in physicsStep since construction, s (the bench's towel share).
  double wallTimeS() const { return wall_s_; }

 private:
  TowelSettings settings_;
  double h_s_ = 0;       // the towel's step, s
  long phase_ = 0;       // physics steps seen
  cloth::ClothWorld world_;
  // The constraint solve of the cloth step, on the grid's regular colouring
  // (towel_grid.h); use_grid_ false (a step setting the grid does not do: tethers,
  // strain limiting, repulsion) leaves it to the cloth's own solver.
  TowelGrid grid_;
  bool use_grid_ = false;
  cloth::StepSettings rest_of_step_;  // settings_.step without its constraint passes
  TowelContactModel contact_model_;
  TowelContactState contact_;
  double wall_s_ = 0;
};

}  // namespace sticky::scenario
