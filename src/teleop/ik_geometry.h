// Distances between the IK's simple shapes (ProxGeom: a point, segment or box swept by
// a radius, or a plane), in the world frame. Two kinds:
//  - proxLowerBound: never more than the true distance (the prefilter relies on it to
//    skip MuJoCo's collision pass);
//  - proxClosest: the distance with the closest points and the separating normal, for
//    the avoidance rows. Exact for point, segment and plane pairs; for pairs with a box
//    it takes the segment's or the other box's corners against the box (exact for a
//    corner or face contact, an upper bound on an edge-edge contact), which is what the
//    hand meets: a palm or phalanx corner over the table, a phalanx on the palm.
#pragma once

#include <array>

#include <Eigen/Dense>

#include "teleop/ik.h"

namespace sticky::teleop {

// Signed distance result: dist < 0 is an overlap (its depth, approximately for boxes).
struct ProxClosest {
  double dist = 0;
  Eigen::Vector3d pa{0, 0, 0}, pb{0, 0, 0};  // closest points on the surfaces of A and B
  Eigen::Vector3d n{0, 0, 1};                // unit, from B towards A
};

// Lower bound on the distance between A at (pa, Ra) and B at (pb, Rb); negative when
// they may overlap.
double proxLowerBound(const ProxGeom& A, const Eigen::Vector3d& pa, const Eigen::Matrix3d& Ra,
                      const ProxGeom& B, const Eigen::Vector3d& pb, const Eigen::Matrix3d& Rb);

// A cheap lower bound, for culling pairs before proxClosest (whose distance is never
// below the true one, so never below this): the largest gap along a face normal of the
// boxes among A and B (separating axes); -inf if neither is a box. Neither is a plane.
// A few dot products, no search.
double proxFaceBound(const ProxGeom& A, const Eigen::Vector3d& pa, const Eigen::Matrix3d& Ra,
                     const ProxGeom& B, const Eigen::Vector3d& pb, const Eigen::Matrix3d& Rb);

// The points of A that can rest on B: a segment's two core ends or a box's eight
// corners, each with its closest point on B, its normal (from B towards A) and its
// distance less A's radius (A a segment or box, B a box or plane; else none). Returns
// how many were written. ikNearPairs keeps those within the activation distance and
// apart from the closest point as near pairs of their own: held by its closest point
// alone, A can turn about it into B (a forearm lying along the table, held at its lower
// end, swung the other end down 3.3 mm, 2.3 mm into the table, in one step).
constexpr int kMaxWitnesses = 8;
int proxWitnesses(const ProxGeom& A, const Eigen::Vector3d& pa, const Eigen::Matrix3d& Ra, const ProxGeom& B,
                  const Eigen::Vector3d& pb, const Eigen::Matrix3d& Rb, std::array<ProxClosest, kMaxWitnesses>& out);

// Closest points of A and B (A is never a plane).
ProxClosest proxClosest(const ProxGeom& A, const Eigen::Vector3d& pa, const Eigen::Matrix3d& Ra,
                        const ProxGeom& B, const Eigen::Vector3d& pb, const Eigen::Matrix3d& Rb);

}  // namespace sticky::teleop
