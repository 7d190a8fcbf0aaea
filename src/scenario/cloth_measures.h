// Cloth measures of scenario criteria (docs/scenarios.md), on any ClothWorld: the
// cloth application's, or the towel beside a robot scene.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "cloth/cloth_world.h"
#include "scenario/scenario_def.h"

namespace sticky::scenario {

// The world as the scenario started, which some measures compare against.
struct ClothBaseline {
  std::vector<std::array<double, 3>> centroid;  // per cloth, world, m
  std::vector<double> row_angle;                 // per cloth: middle row's xy angle, rad
  std::vector<double> tri_area;                  // per cloth: area of its visible triangles, m^2
  std::vector<double> height_var;                // per cloth: variance of its particles' z, m^2
};
ClothBaseline clothBaseline(const cloth::ClothWorld& w);

struct ClothCounters {
  int creations_rejected = 0;  // strokes rejected in creation mode
  int edits_refused = 0;       // cut or stitch swipes refused
};

// Where cloth c lies, as a person watching the screen would place it (the watching
// operator's view of a towel, teleop_session.cpp): {x, y, z, yaw}: the centroid of its
// particles (world, m) and the xy angle of its middle row from its first to its last
// particle (rad; 0 for a grid laid along +x, as the towel is at the start). NaNs when
// cloth c does not exist.
std::array<double, 4> clothPose(const cloth::ClothWorld& w, int c);

// The criterion's cloth measure now; NaN when it does not apply (a missing cloth).
// Throws std::logic_error for a measure that is not a cloth measure of the registry
// (measure_registry.h): a caller's mistake, never the scenario file's.
double clothMeasure(const Criterion& k, const cloth::ClothWorld& w, const ClothBaseline& base,
                    const ClothCounters& counters);

}  // namespace sticky::scenario
