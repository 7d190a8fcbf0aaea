#include "cloth/projection_plan.h"

#include <algorithm>

namespace sticky::cloth {

namespace {

// Plans the group of W constraints starting at c with up to K windows: appends its
// windows and permutations (window 0 = -1 if its particles need more than K windows).
void planGroup(const ClothModel& m, int c, int W, int K, PlanLanes& out) {
  const int n = m.particles();
  std::int32_t p[32];
  for (int l = 0; l < W; ++l) {
    p[l] = m.ci[c + l];
    p[W + l] = m.cj[c + l];
  }
  std::sort(p, p + 2 * W);
  bool ok = n >= W;
  for (int k = 1; ok && k < 2 * W; ++k) ok = p[k] != p[k - 1];  // distinct: a colour's promise
  // Windows greedily from the smallest particle; each starts at most at n - W.
  std::int32_t win[4] = {0, 0, 0, 0};
  int used = 0;
  for (int k = 0; ok && k < 2 * W; ++used) {
    if (used == K) {
      ok = false;  // too spread
      break;
    }
    win[used] = std::min(p[k], n - W);
    if (used > 0 && win[used] < win[used - 1] + W) ok = false;  // the end clamp overlapped
    while (k < 2 * W && p[k] < win[used] + W) ++k;
  }
  const size_t at = out.perm.size();
  out.perm.resize(at + static_cast<size_t>(2 * W + K * W), 0xFF);
  if (!ok) {
    for (int k = 0; k < K; ++k) out.window.push_back(-1);
    out.kind.push_back(kPlanGeneric);
    return;
  }
  for (int k = used; k < K; ++k) win[k] = win[used - 1];
  for (int k = 0; k < K; ++k) out.window.push_back(win[k]);
  auto position = [&](std::int32_t particle) {
    int k = used - 1;
    while (particle < win[k]) --k;
    return static_cast<std::uint8_t>(k * W + particle - win[k]);
  };
  std::uint8_t* gi = &out.perm[at];
  std::uint8_t* gj = gi + W;
  std::uint8_t* q = gj + W;
  for (int l = 0; l < W; ++l) {
    gi[l] = position(m.ci[c + l]);
    gj[l] = position(m.cj[c + l]);
    q[gi[l]] = static_cast<std::uint8_t>(l);
    q[gj[l]] = static_cast<std::uint8_t>(W + l);
  }
  // The cheapest kind that fits.
  bool full2 = used == 2, identity = used == 2, pairs = used == 2 && win[1] == win[0] + W, pairs2 = pairs;
  for (int p2 = 0; p2 < 2 * W; ++p2) full2 = full2 && q[p2] != 0xFF;
  for (int l = 0; l < W; ++l) {
    identity = identity && gi[l] == l && gj[l] == W + l;
    pairs = pairs && gi[l] == 2 * l && gj[l] == 2 * l + 1;
    pairs2 = pairs2 && gi[l] == 4 * (l / 2) + l % 2 && gj[l] == gi[l] + 2;
  }
  out.kind.push_back(identity        ? kPlanIdentity
                     : pairs           ? kPlanPairs
                     : pairs2          ? kPlanPairs2
                     : full2           ? kPlanFull2
                     : used <= 2       ? kPlanWindows
                     : K == 3          ? kPlanWindows3
                                       : kPlanWindows);
}

void planLanes(const ClothModel& m, int W, int K, PlanLanes& out) {
  out.width = W;
  out.windows = K;
  out.first_group.clear();
  out.window.clear();
  out.perm.clear();
  out.kind.clear();
  const auto& batch = m.batch_begin;
  int groups = 0;
  for (size_t k = 0; k + 1 < batch.size(); ++k) {
    out.first_group.push_back(groups);
    for (int c = batch[k]; c + W <= batch[k + 1]; c += W) {
      planGroup(m, c, W, K, out);
      ++groups;
    }
  }
  out.first_group.push_back(groups);
}

}  // namespace

void buildProjectionPlan(const ClothModel& model, ProjectionPlan& plan) {
  // Three windows for 8 lanes (97% of a 128x128 grid's groups fit, 87% in two; more
  // would cost AVX2 more permutes than one at a time), four for 16 (99%, 81% in two).
  planLanes(model, 8, 3, plan.lanes8);
  planLanes(model, 16, 4, plan.lanes16);
  plan.stretch.clear();
  for (int c = 0; c < model.constraints(); ++c)
    if (model.type[c] == static_cast<std::uint8_t>(ConstraintType::Stretch)) plan.stretch.push_back(c);
  plan.batch_stretch.clear();
  for (size_t b = 0; b + 1 < model.batch_begin.size(); ++b) {
    int count = 0;
    for (int c = model.batch_begin[b]; c < model.batch_begin[b + 1]; ++c)
      count += model.type[c] == static_cast<std::uint8_t>(ConstraintType::Stretch);
    plan.batch_stretch.push_back(count == 0 ? 0 : count == model.batch_begin[b + 1] - model.batch_begin[b] ? 1 : 2);
  }
  plan.constraints = model.constraints();
  plan.batches = static_cast<int>(model.batch_begin.size());
  plan.stride = (model.particles() + 15) / 16 * 16;
  plan.planes.assign(4 * static_cast<size_t>(plan.stride) + 16, 0.0f);
}

float* planesOf(ProjectionPlan& plan) {
  const auto at = reinterpret_cast<std::uintptr_t>(plan.planes.data());
  return plan.planes.data() + ((64 - at % 64) % 64) / sizeof(float);
}

bool projectionPlanCurrent(const ClothModel& model, const ProjectionPlan& plan) {
  return plan.constraints == model.constraints() &&
         plan.batches == static_cast<int>(model.batch_begin.size()) &&
         plan.stride >= model.particles() && plan.planes.size() == 4 * static_cast<size_t>(plan.stride) + 16;
}

}  // namespace sticky::cloth
