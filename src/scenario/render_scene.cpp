#include "scenario/render_scene.h"

#include <cmath>
#include <sstream>

namespace sticky::scenario {

std::string clothRenderXml(const SceneDef& scene) {
  std::ostringstream x;
  x.precision(9);
  x << "<mujoco model=\"cloth_scene\">\n"
       "  <visual><quality shadowsize=\"2048\"/><headlight ambient=\"0.25 0.25 0.25\" diffuse=\"0.25 0.25 0.25\" specular=\"0 0 0\"/></visual>\n"
       "  <asset>\n"
       "    <texture name=\"floor\" type=\"2d\" builtin=\"checker\" rgb1=\"0.62 0.64 0.66\" rgb2=\"0.52 0.54 0.56\" width=\"512\" height=\"512\"/>\n"
       "    <material name=\"floor\" texture=\"floor\" texrepeat=\"10 10\" reflectance=\"0\"/>\n"
       "  </asset>\n"
       "  <worldbody>\n"
       "    <light pos=\"0.5 -0.5 3\" dir=\"-0.15 0.15 -1\" directional=\"true\" castshadow=\"true\" diffuse=\"0.5 0.5 0.5\" specular=\"0.1 0.1 0.1\"/>\n"
       "    <geom name=\"floor\" type=\"plane\" size=\"5 5 0.1\" material=\"floor\"/>\n";
  int k = 0;
  for (const ShapePiece& s : scene.shapes) {
    x << "    <geom name=\"shape" << k++ << "\" rgba=\"0.35 0.45 0.65 1\" ";
    if (s.type == "sphere") {
      x << "type=\"sphere\" size=\"" << s.radius << "\" pos=\"" << s.center[0] << ' ' << s.center[1] << ' ' << s.center[2] << "\"";
    } else if (s.type == "box") {
      x << "type=\"box\" size=\"" << s.half[0] << ' ' << s.half[1] << ' ' << s.half[2] << "\" pos=\"" << s.center[0] << ' '
        << s.center[1] << ' ' << s.center[2] << "\"";
      if (s.axisangle) {  // as a quaternion: no dependence on the compiler's angle unit
        const auto& a = *s.axisangle;
        const double l = std::hypot(a[0], a[1], a[2]), h = a[3] * M_PI / 360;
        x << " quat=\"" << std::cos(h) << ' ' << std::sin(h) * a[0] / l << ' ' << std::sin(h) * a[1] / l << ' '
          << std::sin(h) * a[2] / l << "\"";
      }
    } else {
      x << "type=\"capsule\" size=\"" << s.radius << "\" fromto=\"" << s.center[0] << ' ' << s.center[1] << ' ' << s.center[2]
        << ' ' << s.end[0] << ' ' << s.end[1] << ' ' << s.end[2] << "\"";
    }
    x << "/>\n";
  }
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace sticky::scenario
