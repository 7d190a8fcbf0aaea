#include "cloth/stretch_limit.h"

#include <cmath>

#include "cloth/constraints.h"
#include "cloth/projection_kernels.h"

namespace sticky::cloth {

void limitPair(float* x, const float* w, int i, int j, float len_max, bool live) {
  float* pi = x + 3 * static_cast<size_t>(i);
  float* pj = x + 3 * static_cast<size_t>(j);
  const float dx = pj[0] - pi[0], dy = pj[1] - pi[1], dz = pj[2] - pi[2];
  const float len = std::sqrt(dx * dx + dy * dy + dz * dz);
  const float wi = w[i], wj = w[j];
  const float denom = len * (wi + wj);
  const float over = len - len_max;
  const float s = denom > 1e-20f && live ? (over > 0.0f ? over : 0.0f) / denom : 0.0f;
  const float si = s * wi, sj = s * wj;
  pi[0] += si * dx;
  pi[1] += si * dy;
  pi[2] += si * dz;
  pj[0] -= sj * dx;
  pj[1] -= sj * dy;
  pj[2] -= sj * dz;
}

void limitStretch(const ClothModel& model, ClothState& state, ProjectionPlan& plan, float limit, int max_passes,
                  int width) {
  if (max_passes <= 0 || !(limit > 0) || !projectionPlanCurrent(model, plan)) return;
  const float grow = 1.0f + limit;
  const int lanes = resolveWidth(width);
  const auto& batch = model.batch_begin;
  const bool batched = batch.size() >= 2 && batch.front() == 0 && batch.back() <= model.constraints() &&
                       plan.batch_stretch.size() + 1 == batch.size();
  if (lanes < 8 || !batched) {
    for (int pass = 0; pass < max_passes; ++pass)
      for (std::int32_t c : plan.stretch)
        limitPair(state.x.data(), state.w.data(), model.ci[c], model.cj[c], model.rest[c] * grow, state.k_live[c] > 0.0f);
    return;
  }
  const int n = model.particles(), m = model.constraints(), stride = plan.stride;
  const std::int32_t* ci = model.ci.data();
  const std::int32_t* cj = model.cj.data();
  const float* rest = model.rest.data();
  const float* k = state.k_live.data();
  const std::uint8_t* type = model.type.data();
  const PlanLanes& pl = lanes == 16 ? plan.lanes16 : plan.lanes8;
  auto kernel = lanes == 16 ? kernels::limitPlanned16 : kernels::limitPlanned8;
  float* planes = planesOf(plan);
  kernels::toPlanes(state.x.data(), state.w.data(), planes, n, stride, lanes);
  for (int pass = 0; pass < max_passes; ++pass) {
    for (size_t b = 0; b + 1 < batch.size(); ++b) {
      if (plan.batch_stretch[b] != 0)  // the kernels skip other types lane by lane
        kernel(ci, cj, rest, k, type, planes, stride, batch[b], batch[b + 1], grow, pl.window.data(),
               pl.perm.data(), pl.kind.data(), pl.first_group[b]);
    }
    kernels::limitRangePlanes(ci, cj, rest, k, type, planes, stride, batch.back(), m, grow);
  }
  kernels::fromPlanes(planes, state.x.data(), n, stride, lanes);
}

}  // namespace sticky::cloth
