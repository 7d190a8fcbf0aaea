#include "live/pad_view.h"

#include <cmath>

#include <Eigen/Dense>

namespace sticky::live {

namespace {
const double kPad[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // pad corners, in corners() order
std::array<double, 2> apply(const std::array<double, 9>& h, double a, double b) {
  const double w = h[6] * a + h[7] * b + h[8];
  return {(h[0] * a + h[1] * b + h[2]) / w, (h[3] * a + h[4] * b + h[5]) / w};
}
}  // namespace

bool PadView::update(const render::SceneRenderer& r, const touch::Region& region, double px_scale) {
  std::array<std::array<double, 2>, 4> px{};
  for (int i = 0; i < 4; ++i) {
    const auto p = touch::padToWorld(region, kPad[i][0], kPad[i][1]);
    if (!r.project({p[0], p[1], p[2]}, px[static_cast<size_t>(i)][0], px[static_cast<size_t>(i)][1])) return false;
    px[static_cast<size_t>(i)][0] *= px_scale, px[static_cast<size_t>(i)][1] *= px_scale;
  }
  return fromCorners(px);
}

bool PadView::fromCorners(const std::array<std::array<double, 2>, 4>& px) {
  // x = (h0 u + h1 v + h2) / (h6 u + h7 v + 1), y likewise with h3..h5: 8 unknowns.
  Eigen::Matrix<double, 8, 8> a;
  Eigen::Matrix<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const double u = kPad[i][0], v = kPad[i][1];
    const double x = px[static_cast<size_t>(i)][0], y = px[static_cast<size_t>(i)][1];
    a.row(2 * i) << u, v, 1, 0, 0, 0, -u * x, -v * x;
    a.row(2 * i + 1) << 0, 0, 0, u, v, 1, -u * y, -v * y;
    b(2 * i) = x, b(2 * i + 1) = y;
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(a);
  if (!lu.isInvertible()) return false;
  const Eigen::Matrix<double, 8, 1> h = lu.solve(b);
  Eigen::Matrix3d m;
  m << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1;
  if (std::abs(m.determinant()) < 1e-12) return false;
  const Eigen::Matrix3d mi = m.inverse();
  for (int i = 0; i < 9; ++i) {
    h_[static_cast<size_t>(i)] = m(i / 3, i % 3);
    h_inv_[static_cast<size_t>(i)] = mi(i / 3, i % 3);
  }
  corners_ = px;
  valid_ = true;
  return true;
}

std::array<double, 2> PadView::toPad(double x_px, double y_px) const { return apply(h_inv_, x_px, y_px); }
std::array<double, 2> PadView::toPixel(double u, double v) const { return apply(h_, u, v); }

}  // namespace sticky::live
