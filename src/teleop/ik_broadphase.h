// The IK's broadphase: which of IkModel::prox_pairs can be within a distance of each
// other, without visiting all of them (~700 for the SDA10 + Shadow Hand) at every
// linearisation point. A Verlet list: at a build, the pairs whose bounding spheres
// (planes: the other shape's sphere over the plane) are within reach + kBroadSkin_m;
// it stays valid while no two shapes together have moved kBroadSkin_m since the build.
//
// It is conservative: a pair left out is one the bounding-sphere tests of ikNearPairs
// and ikMayCollide would have dropped, so their results are the same bits as with the
// loop over every pair, in the same order (the list keeps prox_pairs' order).
#pragma once

#include "teleop/ik.h"

namespace sticky::teleop {

// How far the shapes may move before the list is rebuilt (summed over a pair), m.
// Trades the rebuilds (a loop over every pair) against the pairs kept.
constexpr double kBroadSkin_m = 0.015;

// The pairs (indices into IkModel::prox_pairs, ascending) that may be within reach_m
// of each other at the shape poses in d.prox_pos / d.prox_rot (ikShapePoses):
// every pair left out has a bounding-sphere gap above reach_m. Rebuilds d.broad when
// the shapes have moved too far, a plane has turned, or reach_m is beyond its reach.
const std::vector<int>& ikBroadPairs(const IkModel& model, IkData& d, double reach_m);

}  // namespace sticky::teleop
