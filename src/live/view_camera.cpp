#include "live/view_camera.h"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace sticky::live {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kZoomStep = 0.9;  // distance factor per wheel step
}  // namespace

render::CameraDef applyView(const render::CameraDef& scene, const ViewOffset& v) {
  render::CameraDef c = scene;
  c.azimuth_deg += v.azimuth_deg;
  c.elevation_deg = std::clamp(scene.elevation_deg + v.elevation_deg, -90.0, 90.0);
  c.distance = std::clamp(scene.distance * v.zoom, 0.01, 100.0);
  for (size_t i = 0; i < 3; ++i) c.lookat[i] += v.lookat[i];
  return c;
}

bool ViewDrag::press(int button, bool shift, double x, double y) {
  if (button == GLFW_MOUSE_BUTTON_RIGHT) mode_ = shift ? Mode::Pan : Mode::Orbit;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE) mode_ = Mode::Pan;
  else return false;
  button_ = button;
  x0_ = last_x_ = x, y0_ = last_y_ = y;
  return true;
}

bool ViewDrag::move(double x, double y, double height_px, const render::CameraDef& scene, ViewOffset& v) {
  if (mode_ == Mode::None || height_px <= 0) return false;
  const double dx = (x - last_x_) / height_px, dy = (y - last_y_) / height_px;  // y down
  last_x_ = x, last_y_ = y;
  if (dx == 0 && dy == 0) return false;
  if (mode_ == Mode::Orbit) {
    v.azimuth_deg -= dx * 180;
    // Kept so that the sum with the scene's elevation stays within -90..90.
    const double el = std::clamp(scene.elevation_deg + v.elevation_deg - dy * 180, -90.0, 90.0);
    v.elevation_deg = el - scene.elevation_deg;
    return true;
  }
  // Pan: the lookat moves against the drag in the view plane, by the view's height
  // at the lookat per window height. Camera axes from MuJoCo's free-camera angles:
  // forward (cos el cos az, cos el sin az, sin el), right = forward x z, up = right x forward.
  const render::CameraDef c = applyView(scene, v);
  const double az = c.azimuth_deg * kPi / 180, el = c.elevation_deg * kPi / 180;
  const double fw[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const double right[3] = {std::sin(az), -std::cos(az), 0};
  const double up[3] = {right[1] * fw[2] - right[2] * fw[1], right[2] * fw[0] - right[0] * fw[2],
                        right[0] * fw[1] - right[1] * fw[0]};
  const double scale = 2 * c.distance * std::tan(0.5 * fovy_deg_ * kPi / 180);
  for (size_t i = 0; i < 3; ++i) v.lookat[i] += scale * (-dx * right[i] + dy * up[i]);
  return true;
}

bool ViewDrag::release(int button, double x, double y) {
  if (mode_ == Mode::None || button != button_) return false;
  mode_ = Mode::None;
  button_ = -1;
  return std::hypot(x - x0_, y - y0_) < kClickPx;
}

void zoomView(ViewOffset& v, double steps) { v.zoom = std::clamp(v.zoom * std::pow(kZoomStep, steps), 1e-3, 1e3); }

}  // namespace sticky::live
