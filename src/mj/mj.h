// MuJoCo glue with one owner: model and data ownership, compiling MJCF from memory
// through a VFS, and where MuJoCo's warnings go. The modules that own or load a
// MuJoCo model (teleop, scenario, live, app) take these from here; render only draws
// a model it is given (raw mjModel*).
#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace sticky::mj {

struct ModelDeleter { void operator()(mjModel* m) const { mj_deleteModel(m); } };
struct DataDeleter { void operator()(mjData* d) const { mj_deleteData(d); } };
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles an MJCF string (from memory, through a MuJoCo VFS holding one file named
// `name`). Throws std::runtime_error with MuJoCo's message on failure; a compiler
// warning is an error too, so a model that loads here loads clean.
ModelPtr loadModelFromString(const std::string& xml, const std::string& name = "scene.xml");

// MuJoCo's default writes warnings to MUJOCO_LOG.TXT in the working directory; after
// this call they go to stderr as "sticky: MuJoCo warning: ...", beside the run's other
// messages (runs also count them per mjData: results' mujoco_warnings).
void sendWarningsToStderr();

}  // namespace sticky::mj
