#include "teleop/ik_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sticky::teleop {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Closest points of segments [p1, q1] and [p2, q2]: parameters s, t in [0, 1]
// (Ericson, Real-Time Collision Detection §5.1.9). Degenerate segments are points.
void segSegParams(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2, double& s, double& t) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  s = 0;
  t = 0;
  if (a <= 1e-18 && e <= 1e-18) return;
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = d1.dot(r);
  if (e <= 1e-18) {
    s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = d1.dot(d2), den = a * e - b * b;
  s = den > 1e-18 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
  t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1) {
    t = 1;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

// Unsigned distance from a point in a box's frame to the box (0 inside).
double pointBoxDistance(const Vec3& p_box, const Vec3& half) {
  const Vec3 q = p_box.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm();
}

// Parameter in [0, 1] of the point of segment [a, b] (box frame) nearest the box: the
// distance is convex along the segment, so a golden-section search (30 steps: the
// bracket shrinks to 0.618^30 < 1e-6 of the segment). Its distance in *dist.
double segBoxParam(const Vec3& a, const Vec3& b, const Vec3& half, double* dist) {
  double lo = 0, hi = 1;
  const double g = 0.6180339887498949;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = pointBoxDistance(a + x1 * (b - a), half), f2 = pointBoxDistance(a + x2 * (b - a), half);
  for (int i = 0; i < 30; ++i) {
    if (f1 < f2) {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo);
      f1 = pointBoxDistance(a + x1 * (b - a), half);
    } else {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo);
      f2 = pointBoxDistance(a + x2 * (b - a), half);
    }
  }
  double best_t = f1 < f2 ? x1 : x2, best = std::min(f1, f2);
  const double fa = pointBoxDistance(a, half), fb = pointBoxDistance(b, half);
  if (fa < best) best = fa, best_t = 0;
  if (fb < best) best = fb, best_t = 1;
  if (dist) *dist = best;
  return best_t;
}

// Segment ends of a point or segment shape (a point: both ends at its centre).
void coreEnds(const ProxGeom& G, const Vec3& p, const Mat3& R, Vec3& e0, Vec3& e1) {
  const Vec3 ax = R.col(2) * G.half_len;
  e0 = p - ax;
  e1 = p + ax;
}

std::array<Vec3, 8> boxCorners(const ProxGeom& G, const Vec3& p, const Mat3& R) {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Vec3 s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    c[static_cast<size_t>(i)] = p + R * s.cwiseProduct(G.box_half);
  }
  return c;
}

// Signed closest point of a point (world) to a box: distance (< 0 inside, by the least
// penetrating face), the box surface point and the outward normal, world.
double pointBoxClosest(const Vec3& p, const ProxGeom& B, const Vec3& pb, const Mat3& Rb, Vec3& on_box,
                       Vec3& n) {
  const Vec3 l = Rb.transpose() * (p - pb);
  Vec3 q = l.cwiseMax(-B.box_half).cwiseMin(B.box_half);
  Vec3 nl = l - q;
  double d = nl.norm();
  if (d > 1e-12) {
    nl /= d;
  } else {  // inside: leave by the nearest face
    int axis = 0;
    double depth = 1e300;
    for (int i = 0; i < 3; ++i) {
      const double di = B.box_half[i] - std::abs(l[i]);
      if (di < depth) depth = di, axis = i;
    }
    const double sgn = l[axis] >= 0 ? 1.0 : -1.0;
    nl.setZero();
    nl[axis] = sgn;
    q[axis] = sgn * B.box_half[axis];
    d = -depth;
  }
  on_box = pb + Rb * q;
  n = Rb * nl;
  return d;
}

// Closest points of a plane (point p0, normal n) and a non-plane shape G: the lowest
// core point (for a box, the mean of its corners within 0.1 mm of the lowest, so a face
// lying on the plane acts at its centre).
ProxClosest planeClosest(const ProxGeom& G, const Vec3& pg, const Mat3& Rg, const Vec3& p0, const Vec3& n) {
  Vec3 low = pg;
  double h = n.dot(pg - p0);
  if (G.kind == ProxGeom::kSegment) {
    Vec3 e0, e1;
    coreEnds(G, pg, Rg, e0, e1);
    const double h0 = n.dot(e0 - p0), h1 = n.dot(e1 - p0);
    if (std::abs(h0 - h1) < 1e-9) low = 0.5 * (e0 + e1), h = 0.5 * (h0 + h1);
    else if (h0 < h1) low = e0, h = h0;
    else low = e1, h = h1;
  } else if (G.kind == ProxGeom::kBox) {
    const auto c = boxCorners(G, pg, Rg);
    double hmin = 1e300;
    for (const Vec3& x : c) hmin = std::min(hmin, n.dot(x - p0));
    Vec3 sum = Vec3::Zero();
    int k = 0;
    for (const Vec3& x : c)
      if (n.dot(x - p0) < hmin + 1e-4) sum += x, ++k;
    low = sum / k;
    h = n.dot(low - p0);
  }
  ProxClosest r;
  r.n = n;
  r.dist = h - G.radius;
  r.pa = low - G.radius * n;
  r.pb = low - h * n;
  return r;
}

// Closest points of a point/segment shape S (A side) and a box X (B side).
ProxClosest segBoxClosest(const ProxGeom& S, const Vec3& ps, const Mat3& Rs, const ProxGeom& X, const Vec3& px,
                          const Mat3& Rx) {
  Vec3 e0, e1;
  coreEnds(S, ps, Rs, e0, e1);
  const double t = segBoxParam(Rx.transpose() * (e0 - px), Rx.transpose() * (e1 - px), X.box_half, nullptr);
  const Vec3 c = e0 + t * (e1 - e0);
  ProxClosest r;
  const double d = pointBoxClosest(c, X, px, Rx, r.pb, r.n);
  r.dist = d - S.radius;
  r.pa = c - S.radius * r.n;
  return r;
}

ProxClosest boxBoxClosest(const ProxGeom& A, const Vec3& pa, const Mat3& Ra, const ProxGeom& B, const Vec3& pb,
                          const Mat3& Rb) {
  ProxClosest best;
  best.dist = 1e300;
  for (const Vec3& c : boxCorners(A, pa, Ra)) {  // corners of A on B
    ProxClosest r;
    r.dist = pointBoxClosest(c, B, pb, Rb, r.pb, r.n);
    r.pa = c;
    if (r.dist < best.dist) best = r;
  }
  for (const Vec3& c : boxCorners(B, pb, Rb)) {  // corners of B on A (normal flipped)
    ProxClosest r;
    Vec3 n_out;
    r.dist = pointBoxClosest(c, A, pa, Ra, r.pa, n_out);
    r.pb = c;
    r.n = -n_out;
    if (r.dist < best.dist) best = r;
  }
  return best;
}

// Half the extent of shape G (rotation R) along the unit axis u, its radius included.
double support(const ProxGeom& G, const Mat3& R, const Vec3& u) {
  switch (G.kind) {
    case ProxGeom::kBox:
      return std::abs(u.dot(R.col(0))) * G.box_half.x() + std::abs(u.dot(R.col(1))) * G.box_half.y() +
             std::abs(u.dot(R.col(2))) * G.box_half.z() + G.radius;
    case ProxGeom::kSegment: return std::abs(u.dot(R.col(2))) * G.half_len + G.radius;
    default: return G.radius;
  }
}

// Separating-axis lower bound over the face normals of box X: the largest gap between
// the projections of X and O on one of them (dc = centre of X minus centre of O). Any
// axis's gap is a lower bound on the distance: the projection onto a unit axis never
// lengthens a segment.
double faceGap(const ProxGeom& X, const Mat3& Rx, const ProxGeom& O, const Mat3& Ro, const Vec3& dc) {
  double gap = -1e300;
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = Rx.col(i);
    gap = std::max(gap, std::abs(u.dot(dc)) - X.box_half[i] - X.radius - support(O, Ro, u));
  }
  return gap;
}

ProxClosest swapped(ProxClosest r) {
  std::swap(r.pa, r.pb);
  r.n = -r.n;
  return r;
}

}  // namespace

double proxLowerBound(const ProxGeom& A, const Vec3& pa, const Mat3& Ra, const ProxGeom& B, const Vec3& pb,
                      const Mat3& Rb) {
  if (A.kind == ProxGeom::kPlane || B.kind == ProxGeom::kPlane) {
    const bool a_plane = A.kind == ProxGeom::kPlane;
    const ProxGeom& G = a_plane ? B : A;
    const Vec3& pg = a_plane ? pb : pa;
    const Mat3& Rg = a_plane ? Rb : Ra;
    const Vec3 n = (a_plane ? Ra : Rb).col(2), p0 = a_plane ? pa : pb;
    double h = n.dot(pg - p0);
    if (G.kind == ProxGeom::kSegment) h -= std::abs(n.dot(Rg.col(2))) * G.half_len;
    if (G.kind == ProxGeom::kBox) h -= (Rg.transpose() * n).cwiseAbs().dot(G.box_half);
    return h - G.radius;
  }
  const double centre = (pa - pb).norm();
  if (centre > A.bound + B.bound) return centre - A.bound - B.bound;  // quick reject
  if (A.kind != ProxGeom::kBox && B.kind != ProxGeom::kBox) {
    Vec3 a0, a1, b0, b1;
    coreEnds(A, pa, Ra, a0, a1);
    coreEnds(B, pb, Rb, b0, b1);
    double s = 0, t = 0;
    segSegParams(a0, a1, b0, b1, s, t);
    return (a0 + s * (a1 - a0) - (b0 + t * (b1 - b0))).norm() - A.radius - B.radius;
  }
  // One box at least: the other as a segment (a box by its bounding sphere), in the
  // first box's frame.
  const bool a_box = A.kind == ProxGeom::kBox;
  const ProxGeom& X = a_box ? A : B;
  const ProxGeom& O = a_box ? B : A;
  const Vec3& px = a_box ? pa : pb;
  const Mat3& Rx = a_box ? Ra : Rb;
  const Vec3& po = a_box ? pb : pa;
  const Mat3& Ro = a_box ? Rb : Ra;
  if (O.kind == ProxGeom::kBox)  // the better of: O's bounding sphere on X; both boxes' faces
    return std::max({pointBoxDistance(Rx.transpose() * (po - px), X.box_half) - O.bound,
                     faceGap(X, Rx, O, Ro, px - po), faceGap(O, Ro, X, Rx, po - px)});
  const Vec3 po_box = Rx.transpose() * (po - px);
  const double sphere = pointBoxDistance(po_box, X.box_half) - O.bound;  // lower bound
  if (sphere > 0 || O.kind == ProxGeom::kPoint) return sphere;
  Vec3 o0, o1;
  coreEnds(O, po, Ro, o0, o1);
  const Vec3 a = Rx.transpose() * (o0 - px), b = Rx.transpose() * (o1 - px);
  double best = 0;
  segBoxParam(a, b, X.box_half, &best);
  return best - (b - a).norm() * 1e-5 - O.radius;  // the search's tolerance, subtracted
}

double proxFaceBound(const ProxGeom& A, const Vec3& pa, const Mat3& Ra, const ProxGeom& B, const Vec3& pb,
                     const Mat3& Rb) {
  const Vec3 dc = pa - pb;
  double lb = -1e300;
  if (A.kind == ProxGeom::kBox) lb = faceGap(A, Ra, B, Rb, dc);
  if (B.kind == ProxGeom::kBox) lb = std::max(lb, faceGap(B, Rb, A, Ra, -dc));
  return lb;
}

int proxWitnesses(const ProxGeom& A, const Vec3& pa, const Mat3& Ra, const ProxGeom& B, const Vec3& pb,
                  const Mat3& Rb, std::array<ProxClosest, kMaxWitnesses>& out) {
  if ((A.kind != ProxGeom::kSegment && A.kind != ProxGeom::kBox) ||
      (B.kind != ProxGeom::kBox && B.kind != ProxGeom::kPlane))
    return 0;
  std::array<Vec3, 8> pts;
  int np = 0;
  if (A.kind == ProxGeom::kSegment) {
    coreEnds(A, pa, Ra, pts[0], pts[1]);
    np = 2;
  } else {
    pts = boxCorners(A, pa, Ra);
    np = 8;
  }
  const Vec3 n_plane = Rb.col(2);
  for (int i = 0; i < np; ++i) {
    const Vec3& c = pts[static_cast<size_t>(i)];
    ProxClosest& r = out[static_cast<size_t>(i)];
    if (B.kind == ProxGeom::kPlane) {
      const double h = n_plane.dot(c - pb);
      r.n = n_plane;
      r.pb = c - h * n_plane;
      r.dist = h - A.radius;
    } else {
      r.dist = pointBoxClosest(c, B, pb, Rb, r.pb, r.n) - A.radius;
    }
    r.pa = c - A.radius * r.n;
  }
  return np;
}

ProxClosest proxClosest(const ProxGeom& A, const Vec3& pa, const Mat3& Ra, const ProxGeom& B, const Vec3& pb,
                        const Mat3& Rb) {
  if (B.kind == ProxGeom::kPlane) return planeClosest(A, pa, Ra, pb, Rb.col(2));
  const bool a_box = A.kind == ProxGeom::kBox, b_box = B.kind == ProxGeom::kBox;
  if (a_box && b_box) return boxBoxClosest(A, pa, Ra, B, pb, Rb);
  if (b_box) return segBoxClosest(A, pa, Ra, B, pb, Rb);
  if (a_box) return swapped(segBoxClosest(B, pb, Rb, A, pa, Ra));
  Vec3 a0, a1, b0, b1;
  coreEnds(A, pa, Ra, a0, a1);
  coreEnds(B, pb, Rb, b0, b1);
  double s = 0, t = 0;
  segSegParams(a0, a1, b0, b1, s, t);
  const Vec3 ca = a0 + s * (a1 - a0), cb = b0 + t * (b1 - b0);
  ProxClosest r;
  const double d = (ca - cb).norm();
  r.n = d > 1e-12 ? Vec3((ca - cb) / d) : Vec3(0, 0, 1);
  r.dist = d - A.radius - B.radius;
  r.pa = ca - A.radius * r.n;
  r.pb = cb + B.radius * r.n;
  return r;
}

}  // namespace sticky::teleop
