#include "scenario/measure_registry.h"

namespace sticky::scenario {

const std::vector<MeasureInfo>& measureRegistry() {
  using A = MeasureApp;
  // name, app, needs object, needs goal, needs along, the runner's (docs/scenarios.md
  // says what each is).
  static const std::vector<MeasureInfo> r = {
      {"footprint_ratio", A::Cloth, false, false, false},
      {"centroid_error", A::Cloth, false, true, false},
      {"rotation_deg", A::Cloth, false, false, false},
      {"pieces", A::Cloth, false, false, false},
      {"smallest_piece_fraction", A::Cloth, false, false, false},
      {"fold_fraction", A::Cloth, false, false, false},
      {"max_height", A::Cloth, false, false, false},
      {"min_corner_height", A::Cloth, false, false, false},
      {"particles_inside", A::Cloth, false, false, false},
      {"cloth_count", A::Cloth, false, false, false},
      {"creations_rejected", A::Cloth, false, false, false},
      {"layer_rank", A::Cloth, false, false, false},
      {"area_ratio", A::Cloth, false, false, false},
      {"height_variance_ratio", A::Cloth, false, false, false},
      {"layer_gap", A::Cloth, false, false, false},
      {"cloth_area", A::Cloth, false, false, false},
      {"edits_refused", A::Cloth, false, false, false},
      {"centroid_separation", A::Cloth, false, false, false},
      {"centroid_x", A::Cloth, false, false, false},
      {"centroid_y", A::Cloth, false, false, false},
      {"centroid_z", A::Cloth, false, false, false},
      {"centroid_shift", A::Cloth, false, false, true},
      {"max_stretch", A::Cloth, false, false, false},
      {"object_goal_distance", A::Teleop, true, true, false},
      {"object_displacement", A::Teleop, true, false, false},
      {"object_rise", A::Teleop, true, false, false},
      {"object_com_rise", A::Teleop, true, false, false},
      {"object_yaw_deg", A::Teleop, true, false, false},
      {"tip_object_distance", A::Teleop, true, false, false},
      {"operator_done", A::Teleop, false, false, false, true},
      {"longest_stall_s", A::Teleop, false, false, false},
      {"stall_fraction", A::Teleop, false, false, false},
      {"longest_refused_s", A::Teleop, false, false, false},
      {"refused_fraction", A::Teleop, false, false, false},
      {"held_particles", A::Teleop, false, false, false},
      {"ik_error", A::Teleop, false, false, false},
      {"finite", A::Both, false, false, false},
  };
  return r;
}

const MeasureInfo* findMeasure(std::string_view name) {
  for (const MeasureInfo& m : measureRegistry())
    if (m.name == name) return &m;
  return nullptr;
}

std::string measureNames() {
  std::string s;
  for (const MeasureInfo& m : measureRegistry()) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

}  // namespace sticky::scenario
