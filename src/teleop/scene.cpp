#include "teleop/scene.h"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "data/data_dir.h"

namespace sticky::teleop {

std::string defaultModelsDir() { return dataPath("models"); }

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open model piece");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The children of a piece's <mujoco> root: the text between the end of the opening
// <mujoco ...> tag and the last </mujoco>.
std::string stripRoot(const std::string& text, const std::string& path) {
  const size_t open = text.find("<mujoco");
  const size_t open_end = open == std::string::npos ? open : text.find('>', open);
  const size_t close = text.rfind("</mujoco>");
  if (open == std::string::npos || open_end == std::string::npos || close == std::string::npos ||
      close < open_end)
    throw std::runtime_error(path + ": not an MJCF piece (no <mujoco> root)");
  return text.substr(open_end + 1, close - open_end - 1);
}

std::string inlineIncludes(const std::string& dir, const std::string& body, int depth) {
  if (depth > 8) throw std::runtime_error(dir + ": includes nested too deeply");
  static const std::regex inc(R"re(<include\s+file="([^"]+)"\s*/>)re");
  std::string out;
  std::sregex_iterator it(body.begin(), body.end(), inc), end;
  size_t last = 0;
  for (; it != end; ++it) {
    const auto& m = *it;
    out.append(body, last, static_cast<size_t>(m.position(0)) - last);
    const std::string rel = m[1].str();
    const std::string path = dir + "/" + rel;
    out += inlineIncludes(dir, stripRoot(readFile(path), path), depth + 1);
    last = static_cast<size_t>(m.position(0) + m.length(0));
  }
  out.append(body, last, std::string::npos);
  return out;
}

std::string fmt(double x) {
  std::ostringstream ss;
  ss.precision(9);
  ss << x;
  return ss.str();
}

}  // namespace

std::string inlineModelFile(const std::string& models_dir, const std::string& relative_path) {
  const std::string path = models_dir + "/" + relative_path;
  return inlineIncludes(models_dir, stripRoot(readFile(path), path), 0);
}

std::string composeSceneXml(const SceneSpec& spec) {
  const std::string& dir = spec.models_dir;
  std::string xml = "<mujoco model=\"sticky_scene\">\n";
  xml += inlineModelFile(dir, "robot/common.xml");
  xml += "<worldbody>\n<light pos=\"0.8 -0.4 3\" dir=\"0 0 -1\"/>\n";
  if (spec.floor)
    xml += "<geom name=\"floor\" type=\"plane\" size=\"3 3 0.1\" rgba=\"0.8 0.8 0.8 1\"/>\n";
  if (spec.table) xml += inlineModelFile(dir, "table.xml");
  if (spec.robot) xml += inlineModelFile(dir, "robot/sda10_right_arm.xml");
  for (const ObjectPlacement& o : spec.objects) {
    const std::string rel = "objects/" + o.name + ".xml";
    std::string piece = inlineModelFile(dir, rel);
    if (!o.at_home) {
      // Replace the pose of the piece's top body: <body name="NAME" pos="...">.
      const std::regex top("<body\\s+name=\"" + o.name + "\"\\s+pos=\"[^\"]*\"");
      std::smatch m;
      if (!std::regex_search(piece, m, top))
        throw std::runtime_error(dir + "/" + rel + ": no top body named \"" + o.name + "\"");
      const std::string placed = "<body name=\"" + o.name + "\" pos=\"" + fmt(o.pos[0]) + " " +
                                 fmt(o.pos[1]) + " " + fmt(o.pos[2]) + "\" quat=\"" +
                                 fmt(o.quat[0]) + " " + fmt(o.quat[1]) + " " + fmt(o.quat[2]) +
                                 " " + fmt(o.quat[3]) + "\"";
      piece = piece.substr(0, static_cast<size_t>(m.position(0))) + placed +
              piece.substr(static_cast<size_t>(m.position(0) + m.length(0)));
    }
    xml += piece;
  }
  xml += "</worldbody>\n";
  if (spec.robot) xml += inlineModelFile(dir, "robot/sda10_shadow_actuation.xml");
  xml += "</mujoco>\n";
  return xml;
}

void applyPhysicalVariations(mjModel* m, const SceneSpec& spec) {
  bool changed = false;
  for (const ObjectPlacement& o : spec.objects) {
    if (o.mass_scale == 1 && o.friction_scale == 1) continue;
    const int root = mj_name2id(m, mjOBJ_BODY, o.name.c_str());
    if (root < 0) throw std::runtime_error("object '" + o.name + "' has no body in the scene");
    for (int b = root; b < m->nbody; ++b) {  // the object's subtree: bodies after its root
      int p = b;
      while (p > 0 && p != root) p = m->body_parentid[p];
      if (p != root) continue;
      m->body_mass[b] *= o.mass_scale;
      for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] *= o.mass_scale;
      for (int g = 0; g < m->ngeom; ++g)
        if (m->geom_bodyid[g] == b) m->geom_friction[3 * g] *= o.friction_scale;
    }
    changed = true;
  }
  if (spec.tip_friction) {
    for (const char* name : {"rh_thdistal", "rh_ffdistal", "rh_mfdistal", "rh_rfdistal", "rh_lfdistal"}) {
      const int g = mj_name2id(m, mjOBJ_GEOM, name);
      if (g >= 0) m->geom_friction[3 * g] = *spec.tip_friction;
    }
    changed = true;
  }
  if (changed) {
    mjData* d = mj_makeData(m);
    mj_setConst(m, d);
    mj_deleteData(d);
  }
}

mj::ModelPtr loadScene(const SceneSpec& spec) {
  mj::ModelPtr m = mj::loadModelFromString(composeSceneXml(spec));
  applyPhysicalVariations(m.get(), spec);
  return m;
}

}  // namespace sticky::teleop
