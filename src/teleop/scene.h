// Scene composition: one MJCF scene from only the model pieces a task needs (robot,
// table, objects), loaded into MuJoCo from memory. Pieces live in models/; their
// <include> paths are relative to models/ and are inlined here the way MuJoCo
// resolves them (so models/scene_teleop.xml opens in mujoco-simulate as it is).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "mj/mj.h"

namespace sticky::teleop {

// The models directory: dataPath("models") (data/data_dir.h: --data-dir, STICKY_DATA,
// an install's share/sticky, else the source tree).
std::string defaultModelsDir();

// One object piece, models/objects/<name>.xml, placed with its body origin at pos (the
// footprint centre, or the spongy ball's centre).
struct ObjectPlacement {
  std::string name;                          // "cup", "pen", ... (file stem and body name)
  std::array<double, 3> pos{0, 0, 0};        // world, metres; z = table top to rest on it (ball: + its radius)
  std::array<double, 4> quat{1, 0, 0, 0};    // world orientation (w x y z)
  bool at_home = true;                       // true: keep the file's home spot, ignore pos/quat
  bool known = false;                        // a known fixture for the IK (ik.h IkWorldSpec)
  double mass_scale = 1;                     // its bodies' masses and inertias times this
  double friction_scale = 1;                 // its geoms' sliding friction times this
};

struct SceneSpec {
  std::string models_dir = defaultModelsDir();
  bool robot = true;                         // SDA10 right arm + Shadow Hand + actuation
  bool table = true;
  bool floor = true;
  std::vector<ObjectPlacement> objects;
  bool objects_known = false;                // every object in the IK's world (IkWorldSpec)
  std::optional<double> tip_friction;        // the fingertip geoms' sliding friction (rh_tip
                                             // class; the file's 1.2 when not given)
};

// Applies the spec's physical variations (mass_scale, friction_scale, tip_friction) to
// a model compiled from composeSceneXml(spec), and recomputes MuJoCo's derived
// constants (mj_setConst). The composed XML does not carry them.
void applyPhysicalVariations(mjModel* m, const SceneSpec& spec);

// The composed scene as one self-contained MJCF string (no includes left).
// Throws std::runtime_error naming the file when a piece is missing or malformed.
std::string composeSceneXml(const SceneSpec& spec);

// Reads models/<relative_path> and inlines its includes recursively: the text MuJoCo
// would see. Throws std::runtime_error naming the file.
std::string inlineModelFile(const std::string& models_dir, const std::string& relative_path);

// composeSceneXml + mj::loadModelFromString.
mj::ModelPtr loadScene(const SceneSpec& spec);

}  // namespace sticky::teleop
