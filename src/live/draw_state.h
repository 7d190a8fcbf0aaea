// What the draw side needs of a live scene, copied out of it after a step so the
// scene can go on stepping while a frame is rendered: a render-side copy of the
// MuJoCo model (re-made only when the scene's model changes, e.g. on reset) and of
// the state (mj_copyData), the overlay with its meshes in buffers of its own
// (session::Session::overlay() returns views into scene state), the status lines, the
// region and the camera. Nothing in a DrawState points into the scene.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "session/session.h"
#include "mj/mj.h"
#include "render/overlay.h"
#include "render/scene_renderer.h"
#include "touch/region.h"

namespace sticky::live {

struct DrawState {
  const mjModel* source_model = nullptr;   // the scene's model this copy was made from (compared, never read)
  std::shared_ptr<mjModel> model;          // render-side copy of it (the renderer raises its offscreen size)
  mj::DataPtr data;                        // state for `model`, copied from the scene's
  render::Overlay overlay;                 // meshes point into mesh_xyz / mesh_tri below
  std::vector<std::vector<float>> mesh_xyz;          // per distinct source vertex array, (3n) m, world
  std::vector<std::vector<int>> mesh_tri;            // per mesh, (3t) vertex indices
  std::vector<std::pair<std::string, std::string>> status;
  touch::Region region;
  render::CameraDef camera;
  double sim_s = 0;                        // the scene's simulated time
  std::uint64_t step = 0;                  // steps taken when copied (0: before the first)
};

// The one render-side model copy that every DrawState of a session shares (so the
// renderer is made again only when the scene's model changes, not per buffer).
struct RenderModelCache {
  const mjModel* source = nullptr;  // the scene's model it was copied from
  std::shared_ptr<mjModel> copy;
};

// Copies the scene's drawable state into `out`, reusing its buffers. The model copy
// in `cache` is made again when the scene's model pointer differs from the one it
// was copied from. Call on the thread that steps the scene, between steps.
void captureDrawState(session::Session& scene, std::uint64_t step, RenderModelCache& cache, DrawState& out);

}  // namespace sticky::live
