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

// The criterion's cloth measure now; NaN when it does not apply (a missing cloth).
// Throws std::logic_error for a measure that is not a cloth measure of the registry
// (measure_registry.h): a caller's mistake, never the scenario file's.
double clothMeasure(const Criterion& k, const cloth::ClothWorld& w, const ClothBaseline& base,
                    const ClothCounters& counters);

}  // namespace sticky::scenario
