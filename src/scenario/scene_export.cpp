#include "scenario/scene_export.h"

#include <cstdio>
#include <stdexcept>

namespace sticky::scenario {

namespace {

std::string insertBeforeEnd(const std::string& xml, const std::string& block) {
  const size_t end = xml.rfind("</mujoco>");
  if (end == std::string::npos) throw std::runtime_error("the composed scene has no </mujoco>");
  return xml.substr(0, end) + block + xml.substr(end);
}

std::string cameraBlock(const render::CameraDef& c) {
  char buf[512];
  // mjv_defaultFreeCamera: lookat = statistic center, distance = 1.5 * extent.
  std::snprintf(buf, sizeof buf,
                "  <!-- sticky: the scenario's camera as MuJoCo's free camera -->\n"
                "  <statistic center=\"%.17g %.17g %.17g\" extent=\"%.17g\"/>\n"
                "  <visual><global azimuth=\"%.17g\" elevation=\"%.17g\"/></visual>\n",
                c.lookat[0], c.lookat[1], c.lookat[2], c.distance / 1.5, c.azimuth_deg, c.elevation_deg);
  return buf;
}

}  // namespace

std::string withCamera(const std::string& xml, const render::CameraDef& camera) {
  return insertBeforeEnd(xml, cameraBlock(camera));
}

std::string withStartPoseAndCamera(const std::string& xml, const mjModel* m, const mjData* d,
                                   const render::CameraDef& camera) {
  std::string key = "  <!-- sticky: the run's start pose (simulate: Load key) -->\n  <keyframe><key name=\"start\" qpos=\"";
  char buf[40];
  for (int i = 0; i < m->nq; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? " " : "", d->qpos[i]);
    key += buf;
  }
  key += "\"";
  if (m->nu > 0) {  // the actuators' commands: position actuators hold the pose
    key += " ctrl=\"";
    for (int i = 0; i < m->nu; ++i) {
      std::snprintf(buf, sizeof buf, "%s%.17g", i ? " " : "", d->ctrl[i]);
      key += buf;
    }
    key += "\"";
  }
  key += "/></keyframe>\n";
  return insertBeforeEnd(xml, cameraBlock(camera) + key);
}

}  // namespace sticky::scenario
