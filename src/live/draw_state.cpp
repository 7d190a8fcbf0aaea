#include "live/draw_state.h"

#include <stdexcept>

namespace sticky::live {

void captureDrawState(session::Session& scene, std::uint64_t step, RenderModelCache& cache, DrawState& out) {
  const mjModel* m = scene.model();  // read only: copied for the draw side
  if (m != cache.source || !cache.copy) {
    mjModel* copy = mj_copyModel(nullptr, m);
    if (!copy) throw std::runtime_error("MuJoCo: cannot copy the scene's model for drawing");
    cache.copy = std::shared_ptr<mjModel>(copy, mj::ModelDeleter());
    cache.source = m;
  }
  if (out.model != cache.copy || !out.data) {
    out.model = cache.copy;
    out.data.reset(mj_makeData(out.model.get()));
    if (!out.data) throw std::runtime_error("MuJoCo: cannot make render-side data");
    out.source_model = m;
  }
  mj_copyData(out.data.get(), m, scene.data());

  out.overlay = scene.overlay();
  // Meshes: several may share one vertex array (the cloth's positions), so each
  // distinct array is copied once and the views re-pointed at the copies.
  std::vector<const float*> sources;
  out.mesh_tri.resize(out.overlay.meshes.size());
  size_t n_xyz = 0;
  for (size_t k = 0; k < out.overlay.meshes.size(); ++k) {
    render::MeshView& mv = out.overlay.meshes[k];
    size_t slot = 0;
    while (slot < sources.size() && sources[slot] != mv.xyz) ++slot;
    if (slot == sources.size()) {
      sources.push_back(mv.xyz);
      if (out.mesh_xyz.size() <= slot) out.mesh_xyz.resize(slot + 1);
      const size_t n = mv.xyz && mv.n_vertices > 0 ? 3 * static_cast<size_t>(mv.n_vertices) : 0;
      out.mesh_xyz[slot].assign(mv.xyz, mv.xyz + n);
      n_xyz = sources.size();
    }
    const size_t nt = mv.tri && mv.n_triangles > 0 ? 3 * static_cast<size_t>(mv.n_triangles) : 0;
    out.mesh_tri[k].assign(mv.tri, mv.tri + nt);
    mv.xyz = out.mesh_xyz[slot].data();
    mv.tri = out.mesh_tri[k].data();
  }
  out.mesh_xyz.resize(n_xyz);
  out.status = scene.status();
  out.region = scene.region();
  out.camera = scene.camera();
  out.sim_s = scene.time();
  out.step = step;
}

}  // namespace sticky::live
