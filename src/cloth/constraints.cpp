#include "cloth/constraints.h"

#include <algorithm>
#include <cmath>

#include "cloth/projection_kernels.h"

namespace sticky::cloth {

namespace {

using kernels::projectRange;

// The width solveConstraints uses for a requested one: 0 = the preferred width;
// otherwise the widest supported width not above the request (1 = scalar).
int chooseWidth(int requested) {
  static const int widest = kernels::cpuWidestWidth();
  // 8 lanes where AVX2 exists: on the Zen 4 this was measured on, AVX-512 runs as two
  // 256-bit halves and the 16-lane kernel needs more permutes per lane, so 8 lanes
  // are faster (476 against 388 M projections/s on a 128x128 grid, one run).
  if (requested <= 0) return std::min(widest, 8);
  int w = 1;
  for (int cand : {4, 8, 16})
    if (cand <= requested && cand <= widest) w = cand;
  return w;
}

}  // namespace

void projectConstraint(const ClothModel& model, ClothState& state, int c, float relaxation) {
  projectRange(model.ci.data(), model.cj.data(), model.rest.data(), state.k_live.data(),
               state.w.data(), state.x.data(), c, c + 1, relaxation);
}

int resolveWidth(int requested) { return chooseWidth(requested); }
int widestSupportedWidth() { return chooseWidth(16); }
int preferredWidth() { return chooseWidth(0); }

int solveConstraints(const ClothModel& model, ClothState& state, int iterations, float relaxation,
                     int width, ProjectionPlan* plan) {
  const int m = model.constraints();
  const int n = model.particles();
  const std::int32_t* ci = model.ci.data();
  const std::int32_t* cj = model.cj.data();
  const float* rest = model.rest.data();
  const float* k = state.k_live.data();
  float* x = state.x.data();
  const auto& batch = model.batch_begin;
  const bool batched = batch.size() >= 2 && batch.front() == 0 && batch.back() <= m;
  int lanes = batched ? chooseWidth(width) : 1;
  // 8 and 16 lanes work on planes by a plan; without a current one, four lanes.
  if (lanes > 4 && !(plan && projectionPlanCurrent(model, *plan))) lanes = std::min(lanes, 4);
  if (iterations <= 0) return lanes;
  if (lanes <= 4) {
    const float* w = state.w.data();
    auto kernel = lanes == 4 ? kernels::projectBatch4 : kernels::projectRange;
    for (int it = 0; it < iterations; ++it) {
      if (!batched) {
        projectRange(ci, cj, rest, k, w, x, 0, m, relaxation);
        continue;
      }
      for (size_t b = 0; b + 1 < batch.size(); ++b)
        kernel(ci, cj, rest, k, w, x, batch[b], batch[b + 1], relaxation);
      projectRange(ci, cj, rest, k, w, x, batch.back(), m, relaxation);  // unbatched rest
    }
    return lanes;
  }
  const PlanLanes& pl = lanes == 16 ? plan->lanes16 : plan->lanes8;
  auto kernel = lanes == 16 ? kernels::projectPlanned16 : kernels::projectPlanned8;
  float* planes = planesOf(*plan);
  const int stride = plan->stride;
  kernels::toPlanes(x, state.w.data(), planes, n, stride, lanes);
  for (int it = 0; it < iterations; ++it) {
    for (size_t b = 0; b + 1 < batch.size(); ++b)
      kernel(ci, cj, rest, k, planes, stride, batch[b], batch[b + 1], relaxation, pl.window.data(),
             pl.perm.data(), pl.kind.data(), pl.first_group[b]);
    kernels::projectRangePlanes(ci, cj, rest, k, planes, stride, batch.back(), m, relaxation);
  }
  kernels::fromPlanes(planes, x, n, stride, lanes);
  return lanes;
}

void applyTethers(const ClothModel& model, ClothState& state) {
  // A torn-off piece must be free to fall: tethers are rest-shape distances and would
  // keep holding it, so they switch off for good once anything has torn.
  if (state.tears > 0) return;
  const int k = static_cast<int>(model.tether_p.size());
  float* x = state.x.data();
  for (int t = 0; t < k; ++t) {
    const int i = model.tether_p[t];
    if (state.w[i] <= 0) continue;  // stuck: the anchor of a finger or pin rules
    pullWithin(x + 3 * i, x + 3 * model.tether_anchor[t], model.tether_len[t]);
  }
}

}  // namespace sticky::cloth
