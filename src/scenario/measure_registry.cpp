#include "scenario/measure_registry.h"

namespace sticky::scenario {

const std::vector<MeasureInfo>& measureRegistry() {
  using A = MeasureApp;
  static const std::vector<MeasureInfo> r = {
      {"footprint_ratio", A::Cloth, false, false, false, "convex-hull area on the floor / the cloth's rest area"},
      {"centroid_error", A::Cloth, false, false, false, "|centroid displacement - goal| / |goal| (goal: [dx, dy])"},
      {"rotation_deg", A::Cloth, false, false, false, "turn of the cloth's middle row since the start, degrees"},
      {"pieces", A::Cloth, false, false, false, "connected pieces (by surviving stretch and shear constraints)"},
      {"smallest_piece_fraction", A::Cloth, false, false, false, "the second-largest piece's share of the particles"},
      {"fold_fraction", A::Cloth, false, false, false, "share of the left half's particles lying over the right half"},
      {"max_height", A::Cloth, false, false, false, "highest particle, m"},
      {"min_corner_height", A::Cloth, false, false, false, "lowest of the cloth's four corners, m"},
      {"particles_inside", A::Cloth, false, false, false, "particles more than 1 mm inside any shape"},
      {"cloth_count", A::Cloth, false, false, false, "cloths in the scene"},
      {"creations_rejected", A::Cloth, false, false, false, "strokes rejected in creation mode"},
      {"layer_rank", A::Cloth, false, false, false, "cloths lying under this one in the layer order"},
      {"area_ratio", A::Cloth, false, false, false, "area of the visible triangles now / at the start"},
      {"height_variance_ratio", A::Cloth, false, false, false, "variance of the particle heights now / at the start"},
      {"layer_gap", A::Cloth, false, false, false, "median height of the particles over what lies beneath them, m"},
      {"cloth_area", A::Cloth, false, false, false, "area of the visible triangles, m^2"},
      {"edits_refused", A::Cloth, false, false, false, "cut or stitch swipes refused"},
      {"centroid_separation", A::Cloth, false, false, false, "xy distance of cloths 0 and 1's centroids, m"},
      {"centroid_x", A::Cloth, false, false, false, "the cloth's centroid x, m"},
      {"centroid_y", A::Cloth, false, false, false, "the cloth's centroid y, m"},
      {"centroid_z", A::Cloth, false, false, false, "the cloth's centroid z, m"},
      {"centroid_shift", A::Cloth, false, false, true, "the centroid's displacement since the start along `along`, m"},
      {"max_stretch", A::Cloth, false, false, false, "max (length - rest) / rest over stretch constraints"},
      {"object_goal_distance", A::Teleop, true, true, false, "xy distance of the object from goal: [x, y], m"},
      {"object_displacement", A::Teleop, true, false, false, "xy distance of the object from its start, m"},
      {"object_rise", A::Teleop, true, false, false, "height of the object's origin over its start, m"},
      {"object_yaw_deg", A::Teleop, true, false, false, "turn of the object about z since the start, degrees"},
      {"tip_object_distance", A::Teleop, true, false, false, "nearest fingertip site to the object's origin, m"},
      {"longest_stall_s", A::Teleop, false, false, false, "longest run of control steps the IK's collision check stopped, s"},
      {"stall_fraction", A::Teleop, false, false, false, "stalled control steps / all control steps"},
      {"held_particles", A::Teleop, false, false, false, "towel particles in static friction with a fingertip"},
      {"ik_error", A::Teleop, false, false, false, "worst fingertip error of the IK over the run (or at `at`), m"},
      {"finite", A::Both, false, false, false, "1 if the state has no NaN or infinity"},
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
