#include "scenario/towel.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "cloth/step.h"

namespace sticky::scenario {

Towel::Towel(const ClothPiece& piece, const mjModel* m, const teleop::RobotView& view, const TowelSettings& settings)
    : settings_(settings) {
  settings_.physics_steps_per_step = std::max(1, settings.physics_steps_per_step);
  h_s_ = m->opt.timestep * settings_.physics_steps_per_step;
  settings_.step.frame_dt_s = h_s_;
  settings_.step.substeps = 1;
  settings_.step.max_substep_dt_s = h_s_;
  settings_.step.floor = false;  // MuJoCo's floor plane, if any, is a contact geom
  const int table = mj_name2id(m, mjOBJ_GEOM, "table_top");
  if (table < 0) throw std::runtime_error("a towel needs the table in the scene");
  // The table top's height from the model (its body is not rotated, as composed).
  const int tb = m->geom_bodyid[table];
  const double top_z = m->body_pos[3 * tb + 2] + m->geom_pos[3 * table + 2] + m->geom_size[3 * table + 2];

  cloth::GridDef g;
  g.cols = piece.particles[0];
  g.rows = piece.particles[1];
  const float z = static_cast<float>(top_z) + settings_.contact.particle_radius_m;
  g.origin = {static_cast<float>(piece.center[0] - piece.size[0] / 2), static_cast<float>(piece.center[1] - piece.size[1] / 2), z};
  g.edge_u = {static_cast<float>(piece.size[0]), 0, 0};
  g.edge_v = {0, static_cast<float>(piece.size[1]), 0};
  g.mass_kg = static_cast<float>(piece.mass_kg);
  if (piece.stiffness)
    for (size_t i = 0; i < 3; ++i) g.material.stiffness[i] = static_cast<float>((*piece.stiffness)[i]);
  if (piece.tear_ratio)
    for (size_t i = 0; i < 3; ++i) g.material.tear_ratio[i] = static_cast<float>((*piece.tear_ratio)[i]);
  else
    g.material.tear_ratio = {0, 0, 0};  // a towel does not tear under a robot hand
  if (!cloth::addGridCloth(world_, g, h_s_).valid()) throw std::runtime_error("the towel could not be made");

  // Everything collidable is a contact geom; the fingertips are the robot's distal capsules.
  std::vector<int> geoms, tips;
  for (int gi = 0; gi < m->ngeom; ++gi) {
    if (m->geom_contype[gi] == 0 && m->geom_conaffinity[gi] == 0) continue;  // visual only
    geoms.push_back(gi);
    if (view.geom_is_tip[static_cast<size_t>(gi)]) tips.push_back(gi);
  }
  // The constraint passes on the grid's own colouring (towel_grid.h), unless the step
  // asks for more than integration and passes: tethers, strain limiting, repulsion,
  // or tearing in every frame (the towel has no fingers or pins, so with the default
  // tear_only_while_fingers_move it never tears, and the grid's stiffnesses stay).
  const cloth::StepSettings& st = settings_.step;
  use_grid_ = !st.tethers && !st.anchor_tethers && !(st.stretch_limit > 0) && !(st.repulsion_m > 0) &&
              (!st.tearing || st.tear_only_while_fingers_move) &&
              buildTowelGrid(world_.model, world_.state, g.cols, g.rows, grid_);
  rest_of_step_ = settings_.step;
  if (use_grid_) rest_of_step_.iterations = 0;
  const double area = piece.size[0] * piece.size[1] / world_.model.particles();
  contact_model_ = makeTowelContactModel(m, geoms, tips, area, settings_.contact);
  contact_ = makeTowelContactState(contact_model_, world_.model.particles());
}

void Towel::physicsStep(const mjModel* m, mjData* d) {
  // The towel steps on the first of every physics_steps_per_step physics steps, by
  // their total time; its forces stay in xfrc_applied for all of them.
  if (phase_++ % settings_.physics_steps_per_step != 0) return;
  const auto t0 = std::chrono::steady_clock::now();
  // 1. cloth: integrate and constraints over h (the cloth world has no colliders);
  //    the constraint passes on the grid after the rest of the cloth's step
  cloth::stepWorld(world_, rest_of_step_, h_s_);
  if (use_grid_)
    solveTowelGrid(grid_, world_.state, std::clamp(settings_.step.iterations, 0, 1000),
                   std::clamp(settings_.step.relaxation, 0.0f, 1.99f));
  // 2. contact with the MuJoCo geoms as posed at the step's start
  collideTowel(contact_model_, contact_, m, d, world_.model, world_.state, h_s_);
  // 3. their forces onto the bodies for this step
  applyTowelWrenches(contact_, d);
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace sticky::scenario
