#include "cloth/measures.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace sticky::cloth {

namespace {

bool selected(const ClothModel& m, Selection s, int i) { return s.cloth < 0 || m.cloth_of[i] == s.cloth; }

double cross(const std::array<double, 2>& o, const std::array<double, 2>& a,
             const std::array<double, 2>& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

double footprintArea(const ClothModel& model, const ClothState& state, Selection sel) {
  std::vector<std::array<double, 2>> pts;
  for (int i = 0; i < model.particles(); ++i)
    if (selected(model, sel, i)) pts.push_back({state.x[3 * i], state.x[3 * i + 1]});
  if (pts.size() < 3) return 0;
  std::sort(pts.begin(), pts.end());
  // Andrew's monotone chain.
  std::vector<std::array<double, 2>> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  double area = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    area += a[0] * b[1] - a[1] * b[0];
  }
  return std::fabs(area) * 0.5;
}

std::array<double, 3> centroid(const ClothModel& model, const ClothState& state, Selection sel) {
  std::array<double, 3> c{0, 0, 0};
  int n = 0;
  for (int i = 0; i < model.particles(); ++i) {
    if (!selected(model, sel, i)) continue;
    for (int k = 0; k < 3; ++k) c[k] += state.x[3 * i + k];
    ++n;
  }
  if (n > 0)
    for (double& v : c) v /= n;
  return c;
}

double principalAxisAngle(const ClothModel& model, const ClothState& state, Selection sel) {
  const auto c = centroid(model, state, sel);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i = 0; i < model.particles(); ++i) {
    if (!selected(model, sel, i)) continue;
    const Eigen::Vector2d d(state.x[3 * i] - c[0], state.x[3 * i + 1] - c[1]);
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const Eigen::Vector2d axis = es.eigenvectors().col(1);  // largest eigenvalue last
  double a = std::atan2(axis.y(), axis.x());
  if (a <= -M_PI / 2) a += M_PI;
  if (a > M_PI / 2) a -= M_PI;
  return a;
}

std::vector<int> pieceSizes(const ClothModel& model, const ClothState& state, Selection sel) {
  const int n = model.particles();
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (int c = 0; c < model.constraints(); ++c) {
    if (!state.alive[c] || model.type[c] == static_cast<std::uint8_t>(ConstraintType::Bend)) continue;
    const int a = findRoot(parent, model.ci[c]), b = findRoot(parent, model.cj[c]);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> count(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i)
    if (selected(model, sel, i)) count[findRoot(parent, i)] += 1;
  std::vector<int> sizes;
  for (int v : count)
    if (v > 0) sizes.push_back(v);
  std::sort(sizes.rbegin(), sizes.rend());
  return sizes;
}

double triangleArea(const ClothModel& model, const ClothState& state, Selection sel) {
  double area = 0;
  for (int t = 0; t < model.triangles(); ++t) {
    const int* v = &model.tris[3 * static_cast<size_t>(t)];
    const int* e = &model.tri_edges[3 * static_cast<size_t>(t)];
    if (!selected(model, sel, v[0])) continue;
    if (!state.alive[e[0]] || !state.alive[e[1]] || !state.alive[e[2]]) continue;
    const float* a = &state.x[3 * v[0]];
    const float* b = &state.x[3 * v[1]];
    const float* c = &state.x[3 * v[2]];
    const Eigen::Vector3d ab(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const Eigen::Vector3d ac(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
    area += 0.5 * ab.cross(ac).norm();
  }
  return area;
}

double heightVariance(const ClothModel& model, const ClothState& state, Selection sel) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int i = 0; i < model.particles(); ++i) {
    if (!selected(model, sel, i)) continue;
    const double z = state.x[3 * i + 2];
    sum += z;
    sum2 += z * z;
    ++n;
  }
  if (n == 0) return 0;
  const double mean = sum / n;
  return std::max(0.0, sum2 / n - mean * mean);
}

StretchStats stretchStats(const ClothModel& model, const ClothState& state, ConstraintType type,
                          Selection sel) {
  StretchStats s;
  double sum = 0;
  s.max = -1e300;
  for (int c = 0; c < model.constraints(); ++c) {
    if (!state.alive[c] || model.type[c] != static_cast<std::uint8_t>(type) || !(model.rest[c] > 0))
      continue;
    if (!selected(model, sel, model.ci[c])) continue;
    const float* a = &state.x[3 * model.ci[c]];
    const float* b = &state.x[3 * model.cj[c]];
    const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
    const double e = (std::sqrt(dx * dx + dy * dy + dz * dz) - model.rest[c]) / model.rest[c];
    s.max = std::max(s.max, e);
    sum += std::fabs(e);
    s.count += 1;
  }
  if (s.count == 0) s.max = 0;
  s.mean = s.count > 0 ? sum / s.count : 0;
  return s;
}

std::uint64_t stateHash(const ClothState& state) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  };
  mix(state.x.data(), state.x.size() * sizeof(float));
  mix(state.x_prev.data(), state.x_prev.size() * sizeof(float));
  mix(state.n_stuck.data(), state.n_stuck.size() * sizeof(std::uint16_t));
  mix(state.alive.data(), state.alive.size());
  return h;
}

bool allFinite(const ClothState& state) {
  for (float v : state.x)
    if (!std::isfinite(v)) return false;
  for (float v : state.x_prev)
    if (!std::isfinite(v)) return false;
  return true;
}

double kineticEnergy(const ClothModel& model, const ClothState& state) {
  const double h = state.h_last_s;
  if (!(h > 0)) return 0;
  double e = 0;
  for (int i = 0; i < model.particles(); ++i) {
    if (state.n_stuck[i] > 0 || model.inv_mass[i] <= 0) continue;
    double v2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = double(state.x[3 * i + k]) - state.x_prev[3 * i + k];
      v2 += d * d;
    }
    e += 0.5 * v2 / (h * h) / model.inv_mass[i];
  }
  return e;
}

double layerGap(const ClothModel& model, const ClothState& state, double radius_xy_m, Selection sel) {
  const int n = model.particles();
  if (!(radius_xy_m > 0) || n == 0) return std::nan("");
  // Bin every particle in xy cells of radius_xy_m; sort by cell.
  struct Entry {
    std::int64_t cx, cy;
    int i;
  };
  std::vector<Entry> bins(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    bins[static_cast<size_t>(i)] = {static_cast<std::int64_t>(std::floor(state.x[3 * size_t(i)] / radius_xy_m)),
                                    static_cast<std::int64_t>(std::floor(state.x[3 * size_t(i) + 1] / radius_xy_m)), i};
  const auto before = [](const Entry& a, const Entry& b) {
    return a.cx != b.cx ? a.cx < b.cx : (a.cy != b.cy ? a.cy < b.cy : a.i < b.i);
  };
  std::sort(bins.begin(), bins.end(), before);
  const bool have_rest = model.rest_x.size() == 3 * static_cast<size_t>(n);
  const double r2 = radius_xy_m * radius_xy_m, far2 = 9 * r2;
  std::vector<double> gaps;
  for (int i = 0; i < n; ++i) {
    if (sel.cloth >= 0 && model.cloth_of[static_cast<size_t>(i)] != sel.cloth) continue;
    const double xi = state.x[3 * size_t(i)], yi = state.x[3 * size_t(i) + 1], zi = state.x[3 * size_t(i) + 2];
    const std::int64_t cx = static_cast<std::int64_t>(std::floor(xi / radius_xy_m));
    const std::int64_t cy = static_cast<std::int64_t>(std::floor(yi / radius_xy_m));
    double below = -INFINITY;
    for (std::int64_t ax = cx - 1; ax <= cx + 1; ++ax)
      for (std::int64_t ay = cy - 1; ay <= cy + 1; ++ay) {
        auto it = std::lower_bound(bins.begin(), bins.end(), Entry{ax, ay, -1}, before);
        for (; it != bins.end() && it->cx == ax && it->cy == ay; ++it) {
          const int j = it->i;
          const double dx = state.x[3 * size_t(j)] - xi, dy = state.x[3 * size_t(j) + 1] - yi;
          const double zj = state.x[3 * size_t(j) + 2];
          if (j == i || dx * dx + dy * dy >= r2 || zj > zi) continue;
          if (model.cloth_of[size_t(i)] == model.cloth_of[size_t(j)]) {
            if (!have_rest || !std::isfinite(model.rest_x[3 * size_t(i)]) || !std::isfinite(model.rest_x[3 * size_t(j)]))
              continue;
            double e2 = 0;
            for (int k = 0; k < 3; ++k) {
              const double e = model.rest_x[3 * size_t(j) + size_t(k)] - model.rest_x[3 * size_t(i) + size_t(k)];
              e2 += e * e;
            }
            if (e2 <= far2) continue;  // a neighbour in the cloth, not a layer below
          }
          below = std::max(below, zj);
        }
      }
    if (below > -INFINITY) gaps.push_back(zi - below);
  }
  if (gaps.empty()) return std::nan("");
  std::nth_element(gaps.begin(), gaps.begin() + long(gaps.size() / 2), gaps.end());
  return gaps[gaps.size() / 2];
}

}  // namespace sticky::cloth
