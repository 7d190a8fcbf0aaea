// The IK control step (ik.h), as named stages:
//   1. unowned variables: limit recovery, held and released fingers;
//   2. linearised solves (levels 0-4 of the priority stack), each bounded by the joint
//      velocities and never raising the tip error unless a contact constraint shaped it;
//   3. the §3.4 check of the whole step: a step whose result makes a forbidden contact
//      is not executed (or, with stall_fallback, the pre-wave fallbacks).
#include <algorithm>
#include <cmath>

#include "teleop/ik.h"

namespace sticky::teleop {

namespace {

using Vars = std::array<double, kVars>;
using Fingers = std::array<bool, kFingers>;

bool finite3(const Eigen::Vector3d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// Sum of squared errors over active tips at the last ikForward; worst error in *worst.
double tipErrorSq(const IkData& d, const Fingers& act, double* worst) {
  double sum = 0, w = 0;
  for (size_t f = 0; f < kFingers; ++f)
    if (act[f]) {
      const double e2 = (d.target[f] - d.tip[f]).squaredNorm();
      sum += e2;
      w = std::max(w, e2);
    }
  if (worst) *worst = std::sqrt(w);
  return sum;
}

// What one control step works with.
struct StepState {
  Fingers act{};      // fingers with a finite target, not held
  int nact = 0;
  int act_bits = 0;   // act as bits (finger f: bit f), for ikForwardChains
  Vars q0{};          // where the step starts (non-finite entries replaced by rest)
  Vars bound{};       // vmax * dt per variable
  Vars q{};           // the step's current result
  Vars q_stage1{};    // after stage 1
};

// ---- stage 1: variables the solve does not own this step. A variable outside its
// limits recovers at full speed; a held finger stays; a released finger goes to rest.
void stageUnowned(const IkModel& k, IkData& d, const Fingers& hold, StepState& st) {
  st.q = st.q0;
  for (size_t i = 0; i < kVars; ++i) {
    d.fixed[i] = false;
    const int f = k.var_finger[i];
    const double q0 = st.q0[i], b = st.bound[i];
    if (q0 < k.lo[i]) {
      st.q[i] = std::min(k.lo[i], q0 + b);
      d.fixed[i] = true;
    } else if (q0 > k.hi[i]) {
      st.q[i] = std::max(k.hi[i], q0 - b);
      d.fixed[i] = true;
    } else if (f >= 0 && hold[static_cast<size_t>(f)]) {
      d.fixed[i] = true;
    } else if (f >= 0 && !st.act[static_cast<size_t>(f)]) {
      st.q[i] = q0 + std::max(-b, std::min(b, k.rest[i] - q0));
      d.fixed[i] = true;
    }
  }
  st.q_stage1 = st.q;
}

// Headroom above its minimum distance that lets a rigid pair be inert (NearPair::inert):
// its row, zero but for rounding (~1e-16 per entry: the closest points' difference lies
// along the normal, so a rigid motion changes the distance by nothing), could never make
// it hard nor damped, whose tests have ~1e-6 m and ~1e-7 m of room here.
constexpr double kInertHeadroom_m = 1e-6;

double allowedApproach(const IkSettings& s, double dist, double min_dist);

// Whether near pair np moves as one body under the unlocked variables (every joint on
// the path between its two links is locked) and is well clear of its minimum: then its
// row would be rounding noise the solve never acts on, and it is left zero.
bool inertPair(const IkModel& k, const IkSettings& s, const NearPair& np, const std::array<bool, kVars>& lock) {
  if (np.dist < np.min_dist + kInertHeadroom_m || allowedApproach(s, np.dist, np.min_dist) < 1e-9) return false;
  const ProxPair& pr = k.prox_pairs[static_cast<size_t>(np.pair)];
  auto joints = [&](int g) {
    const int node = k.prox[static_cast<size_t>(g)].node;
    return node < 0 ? uint64_t{0} : k.chain_joints[static_cast<size_t>(node)];
  };
  for (uint64_t between = joints(pr.a) ^ joints(pr.b); between; between &= between - 1) {
    const int j = __builtin_ctzll(between);
    if (!lock[static_cast<size_t>(k.var[static_cast<size_t>(j)])]) return false;
  }
  return true;
}

// Task rows at st.q: fingertip errors (clipped) and Jacobian over all variables, the
// roll row, and the near pairs' rows (n^T (J_a - J_b); zero for inert pairs). The tips
// and the roll need only the active chains' kinematics; the near pairs the whole tree.
void buildRows(const IkModel& k, IkData& d, const IkSettings& s, const StepState& st, Eigen::Index m,
               const std::array<bool, kVars>& lock) {
  if (s.avoidance) ikForward(k, d, st.q.data());
  else ikForwardChains(k, d, st.q.data(), st.act_bits);
  d.e.resize(m);
  d.J.setZero(m, kVars);
  Eigen::Index r = 0;
  for (size_t f = 0; f < kFingers; ++f) {
    if (!st.act[f]) continue;
    Eigen::Vector3d e = d.target[f] - d.tip[f];
    const double n = e.norm();
    if (n > s.max_task_step_m) e *= s.max_task_step_m / n;
    d.e.segment<3>(r) = e;
    for (int node : k.tip_chain[f]) {
      const size_t i = static_cast<size_t>(node);
      d.J.block<3, 1>(r, k.var[i]) += d.axis[i].cross(d.tip[f] - d.p[i]);
    }
    r += 3;
  }
  d.J2.setZero(1, kVars);
  const Eigen::Vector3d x = d.R[static_cast<size_t>(k.palm_node)].col(0);
  for (int node : k.palm_chain) {
    const size_t i = static_cast<size_t>(node);
    d.J2(k.var[i]) += d.axis[i].cross(x).z();
  }
  const int nn = s.avoidance ? ikNearPairs(k, d, s) : 0;
  if (!s.avoidance) d.near_pairs = 0;
  d.Anear.setZero(nn, kVars);
  for (int i = 0; i < nn; ++i) {
    NearPair& np = d.near[static_cast<size_t>(i)];
    np.inert = inertPair(k, s, np, lock);
    if (np.inert) continue;
    const ProxPair& pr = k.prox_pairs[static_cast<size_t>(np.pair)];
    auto row = d.Anear.row(i);
    ikAddPointRow(k, d, k.prox[static_cast<size_t>(pr.a)].node, np.pa, np.n, 1.0, row);
    ikAddPointRow(k, d, k.prox[static_cast<size_t>(pr.b)].node, np.pb, np.n, -1.0, row);
  }
}

constexpr double kPushTol_m = 2.5e-4;
// A pair inside its minimum that the step would take deeper by more than this joins
// level 0 (SolveMode::release_held); rows are exact to ~1e-16, so this is rounding room.
constexpr double kDeeper_m = 1e-9;

// Level 3 is a velocity damper (Faverjon & Tournassoud 1987): a pair in the activation
// band may approach at most this much per control step, avoid_speed_m at the band's
// edge, falling to 0 at its minimum distance (so the damping rises as it closes in).
// A pair the step does not bring closer faster is left alone: no row, no motion, so a
// still hand does not drift.
double allowedApproach(const IkSettings& s, double dist, double min_dist) {
  const double band = s.avoid_activation_m - min_dist;
  const double u = band > 0 ? std::clamp((dist - min_dist) / band, 0.0, 1.0) : 0.0;
  return s.avoid_speed_m * u;
}

// How one linearised solve treats its levels (stageSolve tries them in turn).
struct SolveMode {
  bool with_roll = true;     // level 2, the palm roll, on
  bool release_held = false; // a pair just inside its minimum (within kPushTol_m) joins
                             // level 0 only if the step would take it deeper, not
                             // from the start: held there, it is an equality that also
                             // forbids moving it apart
};

// ---- stage 2, one linearised solve at st.q (ikForward done): d.dq over all variables.
// Rounds: solve the levels over the free variables; a variable that would cross a limit
// is clamped there and leaves the solve; a near pair the step would bring below its
// minimum distance (or, one inside it, deeper) joins level 0; repeat until neither
// happens. *pushed: a pair was deeper than kPushTol_m inside its minimum before the
// step, so the step must push it out even at the cost of the tip error. *roll_held,
// *shallow_held: level 0 held the roll at its limit, a pair just inside its minimum.
void solveOnce(const IkModel& k, IkData& d, const IkSettings& s, StepState& st, double roll_s, bool tips_met,
               SolveMode mode, bool* pushed, bool* roll_held, bool* shallow_held) {
  const Eigen::Index m = 3 * st.nact;
  std::array<bool, kVars> lock = d.fixed;
  for (size_t i = 0; i < kVars; ++i) {
    const int f = k.var_finger[i];
    if (f >= 0 && !st.act[static_cast<size_t>(f)]) lock[i] = true;
  }
  buildRows(k, d, s, st, m, lock);
  const int nn = d.near_pairs;
  const double x2dot = -s.roll_gain * roll_s;
  std::array<bool, kMaxNear> hard{};
  *pushed = false;
  // The palm-roll limit is a level-0 constraint too: beyond it the roll row joins level 0
  // (held at the limit, or brought back to it).
  // (a limit of 90 degrees or more is none: sin would fold back)
  const double roll_lim_s = s.roll_limit_rad >= M_PI / 2 ? 2.0 : std::sin(s.roll_limit_rad);
  bool roll_hard = std::abs(roll_s) > roll_lim_s;
  double roll_to = std::copysign(roll_lim_s, roll_s);  // the limit it is held at
  for (int i = 0; i < nn; ++i) {
    const NearPair& np = d.near[static_cast<size_t>(i)];
    const bool released = mode.release_held && !k.prox_pairs[static_cast<size_t>(np.pair)].surface;
    if (np.dist < (released ? np.min_dist - kPushTol_m : np.min_dist)) hard[static_cast<size_t>(i)] = true;
    // Deeper than kPushTol_m inside its minimum: the step must push it out even
    // if the tips lose (shallower, it is only held, and the tips' monotone rule stays:
    // else the push and the tips alternate, a chatter at the edge of reach).
    if (np.dist < np.min_dist - kPushTol_m) *pushed = true;
  }
  d.dq.setZero(kVars);
  for (int round = 0; round < 8; ++round) {
    int nf = 0;
    for (size_t i = 0; i < kVars; ++i)
      if (!lock[i]) d.free_vars[static_cast<size_t>(nf++)] = static_cast<int>(i);
    if (nf == 0) break;
    d.Jfree.resize(m, nf);
    d.J2free.resize(1, nf);
    d.Afree.resize(nn, nf);
    for (int c = 0; c < nf; ++c) {
      const int i = d.free_vars[static_cast<size_t>(c)];
      d.Jfree.col(c) = d.J.col(i).head(m);
      d.J2free(c) = d.J2(i);
      d.Afree.col(c) = d.Anear.col(i).head(nn);
    }
    // Rates left after the moves already fixed this solve (clamped variables).
    d.dq_free.setZero(nf);
    PriorityStack<kMaxLevelRows, kVars>& stack = d.stack;
    stack.reset(nf);
    // Level 0: pairs held at their minimum distance.
    {
      int nh = roll_hard ? 1 : 0;
      for (int i = 0; i < nn; ++i) nh += hard[static_cast<size_t>(i)] ? 1 : 0;
      if (nh > 0) {
        MatN H(nh, nf);
        PriorityStack<kMaxLevelRows, kVars>::VecS x(nh);
        int r = 0;
        if (roll_hard) {
          H.row(r) = d.J2free;
          x(r) = roll_to - roll_s - d.J2.dot(d.dq);
          ++r;
        }
        for (int i = 0; i < nn; ++i) {
          if (!hard[static_cast<size_t>(i)]) continue;
          const NearPair& np = d.near[static_cast<size_t>(i)];
          H.row(r) = d.Afree.row(i);
          // Land at the minimum; a pair just inside it (within kPushTol_m) is held.
          const bool shallow = np.dist < np.min_dist && np.dist >= np.min_dist - kPushTol_m;
          x(r) = (shallow ? 0.0 : np.min_dist - np.dist) - d.Anear.row(i).dot(d.dq);
          ++r;
        }
        stack.add(H, x, d.dq_free, s.avoid_lambda_m);
      }
    }
    // Level 1: fingertips.
    if (m > 0) {
      VecR e = d.e;
      e.noalias() -= d.J.topRows(m) * d.dq;
      d.lambda_m = stack.add(d.Jfree, e, d.dq_free, s.lambda_min_m, s.lambda_max_m, s.sigma0_m);
    }
    // A lower level never moves a variable by more than its velocity bound on its own:
    // a nearly vanishing row in the nullspace of the levels above would otherwise ask
    // for a huge move, and the uniform bound scaling would shrink the fingertips' step.
    VecV before(nf);
    auto limitLevel = [&]() {
      if (!s.bound_each_level) return;
      double ratio = 0;
      for (int c = 0; c < nf; ++c)
        ratio = std::max(ratio, std::abs(d.dq_free(c) - before(c)) / st.bound[static_cast<size_t>(d.free_vars[static_cast<size_t>(c)])]);
      if (ratio > 1) d.dq_free = before + (d.dq_free - before) / ratio;
    };
    // Level 2: palm roll (eq. 3.5) in the damped nullspace of the tips, as eq. 3.5 reads
    // with the damped J+ (near a singularity the roll takes what the tips gave up: the
    // palm stays level at full stretch); the tiny damping only guards a vanishing row.
    // Without it (mode.with_roll false) only level 0 keeps the roll within its limit.
    if (mode.with_roll) {
      Eigen::Matrix<double, 1, 1> x2;
      x2(0) = x2dot - d.J2.dot(d.dq);
      before = d.dq_free;
      stack.add(d.J2free, x2, d.dq_free, 1e-6, 0, 0, true);
      limitLevel();
    }
    // Level 3: avoidance of the pairs in the activation band. Levels 3 and 4 shape the
    // path while the tips move: once the tips are on their targets they rest, so a still
    // target gives a still hand (they have no end of their own within the nullspace).
    if (!tips_met) {
      // The step of levels 0-2 as it will be executed (scaled into the velocity bounds).
      double scale = 1.0;
      for (int c = 0; c < nf; ++c) {
        const size_t i = static_cast<size_t>(d.free_vars[static_cast<size_t>(c)]);
        const double move = std::abs(d.dq(static_cast<Eigen::Index>(i)) + d.dq_free(c));
        if (move * scale > st.bound[i]) scale = st.bound[i] / move;
      }
      std::array<bool, kMaxNear> damp{};
      int ns = 0;
      for (int i = 0; i < nn; ++i) {
        const NearPair& np = d.near[static_cast<size_t>(i)];
        if (hard[static_cast<size_t>(i)] || k.prox_pairs[static_cast<size_t>(np.pair)].surface || np.witness >= 0) continue;
        const double rate = scale * (d.Anear.row(i).dot(d.dq) + d.Afree.row(i).dot(d.dq_free));
        if (rate < -allowedApproach(s, np.dist, np.min_dist)) damp[static_cast<size_t>(i)] = true, ++ns;
      }
      if (ns > 0) {
        MatN S(ns, nf);
        PriorityStack<kMaxLevelRows, kVars>::VecS x(ns);
        int r = 0;
        for (int i = 0; i < nn; ++i) {
          if (!damp[static_cast<size_t>(i)]) continue;
          const NearPair& np = d.near[static_cast<size_t>(i)];
          S.row(r) = d.Afree.row(i);
          // At the bound, in the unscaled step's units.
          x(r) = -allowedApproach(s, np.dist, np.min_dist) / scale - d.Anear.row(i).dot(d.dq);
          ++r;
        }
        before = d.dq_free;
        stack.add(S, x, d.dq_free, s.avoid_soft_lambda_m);
        limitLevel();
      }
    }
    // The step of levels 0-3 decides which pairs join level 0 (below): the posture's
    // motion must not constrain the tasks above it.
    VecV dq_tasks = d.dq_free;
    // Level 4: posture, the projected offset from the start pose.
    if (s.posture_gain > 0 && !tips_met) {
      VecV z(nf);
      for (int c = 0; c < nf; ++c) {
        const size_t i = static_cast<size_t>(d.free_vars[static_cast<size_t>(c)]);
        const bool arm = k.var_finger[i] < 0;  // arm and wrist; fingers have their targets
        z(c) = (arm ? s.posture_gain * (k.rest[i] - st.q[i]) : 0.0) - d.dq_free(c);
      }
      stack.project(z);
      before = d.dq_free;
      d.dq_free += z;
      limitLevel();
    }
    // Limits: clamp, and the clamped variables leave the next round.
    bool again = false;
    for (int c = 0; c < nf; ++c) {
      const size_t i = static_cast<size_t>(d.free_vars[static_cast<size_t>(c)]);
      const double qn = st.q[i] + d.dq(static_cast<Eigen::Index>(i)) + d.dq_free(c);
      if (qn > k.hi[i] || qn < k.lo[i]) {
        d.dq(static_cast<Eigen::Index>(i)) = (qn > k.hi[i] ? k.hi[i] : k.lo[i]) - st.q[i];
        lock[i] = true;
        again = true;
        ++d.clamped;
      }
    }
    // Pairs the step of levels 0-3, as it will be executed (scaled into the velocity
    // bounds), would bring below their minimum distance (or, already inside it, deeper)
    // join level 0.
    VecV total = d.dq;  // clamped moves plus the free variables' step of levels 0-3
    for (int c = 0; c < nf; ++c) total(d.free_vars[static_cast<size_t>(c)]) += dq_tasks(c);
    double scale = 1.0;
    for (size_t i = 0; i < kVars; ++i) {
      const double move = std::abs(total(static_cast<Eigen::Index>(i)));
      if (move * scale > st.bound[i]) scale = st.bound[i] / move;
    }
    for (int i = 0; i < nn; ++i) {
      if (hard[static_cast<size_t>(i)]) continue;
      const NearPair& np = d.near[static_cast<size_t>(i)];
      const double moved = d.Anear.row(i).dot(d.dq) + d.Afree.row(i).dot(dq_tasks);
      const double floor = mode.release_held && np.dist < np.min_dist ? np.dist - kDeeper_m : np.min_dist;
      if (np.dist + scale * moved < floor) hard[static_cast<size_t>(i)] = again = true;
    }
    const double roll_next = roll_s + scale * (d.J2.dot(d.dq) + d.J2free.dot(dq_tasks));
    if (!roll_hard && std::abs(roll_next) > roll_lim_s) {
      roll_hard = again = true;
      roll_to = std::copysign(roll_lim_s, roll_next);
    }
    if (!again || round == 7) {
      for (int c = 0; c < nf; ++c) d.dq(d.free_vars[static_cast<size_t>(c)]) += d.dq_free(c);
      break;
    }
    // A clamped variable's move stays in d.dq; the free ones are solved again.
  }
  *roll_held = roll_hard;
  *shallow_held = false;
  for (int i = 0; i < nn; ++i) {
    const NearPair& np = d.near[static_cast<size_t>(i)];
    if (hard[static_cast<size_t>(i)] && !k.prox_pairs[static_cast<size_t>(np.pair)].surface && np.dist < np.min_dist &&
        np.dist >= np.min_dist - kPushTol_m)
      *shallow_held = true;
  }
}

// Largest uniform scale in [0, 1] that keeps every variable within its velocity bound
// of where the control step started.
double boundScale(const IkData& d, const StepState& st) {
  double scale = 1.0;
  for (size_t i = 0; i < kVars; ++i) {
    const double dqi = d.dq(static_cast<Eigen::Index>(i));
    if (!std::isfinite(dqi)) return 0;
    const double room = dqi > 0 ? st.q0[i] + st.bound[i] - st.q[i] : st.q[i] - (st.q0[i] - st.bound[i]);
    if (std::abs(dqi) > 1e-15 && std::abs(dqi) * scale > room) scale = std::max(0.0, room / std::abs(dqi));
  }
  return scale;
}

// The near pairs where an iteration starts, by (pair, witness): what a trial step is
// checked against (nearDeepened). Entries [0, n) are set.
struct StartPairs {
  int n = 0;
  std::array<int, kMaxNear> pair, witness;
  std::array<double, kMaxNear> dist;
};

// Whether the trial step to qc takes some near pair more than kPushTol_m below its
// minimum and more than kPushTol_m deeper than at the iteration's start, by the IK's
// own distances (computes the whole tree and the near pairs at qc, into d). A point
// not listed at the start (a witness then within ik_collision.cpp's kWitnessApart_m of
// the closest point)
// is compared with its pair's closest point there, never nearer; a pair not listed
// came from beyond the activation distance. The retry with level 0's holds released
// needs the check: its pairs join level 0 one round after another while earlier
// rounds' clamped variables keep their moves, and landings and holds on one chain can
// conflict, which level 0's damped solve meets halfway (src/teleop/README.md).
bool nearDeepened(const IkModel& k, IkData& d, const IkSettings& s, const Vars& qc, const StartPairs& start) {
  ikForward(k, d, qc.data());
  const int n = ikNearPairs(k, d, s);
  for (int i = 0; i < n; ++i) {
    const NearPair& np = d.near[static_cast<size_t>(i)];
    if (np.dist >= np.min_dist - kPushTol_m) continue;
    double start_dist = s.avoid_activation_m, start_closest = s.avoid_activation_m;
    bool listed = false;
    for (int j = 0; j < start.n; ++j) {
      if (start.pair[static_cast<size_t>(j)] != np.pair) continue;
      if (start.witness[static_cast<size_t>(j)] == np.witness) start_dist = start.dist[static_cast<size_t>(j)], listed = true;
      if (start.witness[static_cast<size_t>(j)] < 0) start_closest = start.dist[static_cast<size_t>(j)];
    }
    if (np.dist < (listed ? start_dist : start_closest) - kPushTol_m) return true;
  }
  return false;
}

// ---- stage 2: the linearised solves. Each step is scaled into the velocity bounds and
// halved until it does not raise the tip error, unless it pushes a pair that is already
// too close apart (its targets then lie in the known world, or beyond a link). A step
// whose every halving raises the tip error, from a solve in which level 0 held the roll,
// is solved once more without the palm-roll level (a retry after any refused step
// changed pick_place_cup's release and lifted the cup). While level 0 holds the roll at
// its limit, what the roll row keeps after level
// 0's damped projection is leakage, and its near-undamped solve can turn that into a
// move at the velocity bound against the tips; every trial is then refused, and the
// next control step starts from the same pose (a freeze at full reach, no stall). The
// palm-roll level stays in every step it does not spoil. Every trial, with the level or
// without, keeps the roll within its limit (or no further past it than at the start of
// the iteration): level 0's hold alone is damped and predicts the roll linearly, and
// at the edge of reach it let the palm roll to 0.32 rad against the 0.3 limit (with a
// retry after every refused iteration) and to 0.306 rad (with the retry as it is).
// A step still refused, from a solve in which level 0 held a link pair just inside its
// minimum, is solved once more with such holds released (SolveMode::release_held), its
// trials checked by nearDeepened.
void stageSolve(const IkModel& k, IkData& d, const IkSettings& s, StepState& st) {
  // Trial points need only the active tips and the palm (the error and the roll); the
  // rest of the tree is computed where it is read (near pairs, the §3.4 check, outputs).
  ikForwardChains(k, d, st.q.data(), st.act_bits);
  double worst = 0;
  double E = tipErrorSq(d, st.act, &worst);
  Vars qc{};
  double Ec = E, worst_c = worst;
  // Halves the step in d.dq (scaled into the bounds by `scale`) until it does not raise
  // the tip error, keeps |sin(palm roll)| within roll_cap and (with start, the near
  // pairs at st.q) takes no pair deeper (nearDeepened); true with qc, Ec and worst_c set
  // to the accepted trial.
  auto tryStep = [&](double scale, bool pushed, double roll_cap, const StartPairs* start) {
    for (int h = 0; h <= s.max_halvings; ++h) {
      for (size_t i = 0; i < kVars; ++i) {
        qc[i] = st.q[i] + scale * d.dq(static_cast<Eigen::Index>(i));
        qc[i] = std::max(std::min(qc[i], std::max(k.hi[i], st.q[i])), std::min(k.lo[i], st.q[i]));
      }
      ikForwardChains(k, d, qc.data(), st.act_bits);
      Ec = tipErrorSq(d, st.act, &worst_c);
      const bool roll_ok = std::abs(d.R[static_cast<size_t>(k.palm_node)](2, 0)) <= roll_cap;
      if (roll_ok && (Ec <= E || st.nact == 0 || pushed) && !(start && nearDeepened(k, d, s, qc, *start))) return true;
      scale *= 0.5;
    }
    return false;
  };
  const double roll_lim_s = s.roll_limit_rad >= M_PI / 2 ? 2.0 : std::sin(s.roll_limit_rad);  // as solveOnce
  for (int it = 0; it < s.iterations; ++it) {
    const double roll_s = d.R[static_cast<size_t>(k.palm_node)](2, 0);  // sin(roll)
    if (worst < s.tol_m && std::abs(roll_s) < s.roll_tol_rad) break;
    d.iterations_used = it + 1;
    bool accepted = false, bounded = true, refused = false;
    bool roll_held = false, shallow_held = false;
    const int clamped0 = d.clamped;
    // The solve, then its retries: without the palm-roll level, then with the shallow
    // holds released (each only after a refusal whose solve had the cause it removes).
    constexpr SolveMode kModes[] = {{true, false}, {false, false}, {true, true}};
    for (const SolveMode& mode : kModes) {
      if (!mode.with_roll && !(s.retry_without_roll && roll_held)) continue;
      if (mode.release_held && !(s.retry_release_held && shallow_held)) continue;
      d.clamped = clamped0;  // a retry's clamps replace the refused solve's
      bool pushed = false, roll_now = false, shallow_now = false;
      solveOnce(k, d, s, st, roll_s, worst < s.tol_m, mode, &pushed, &roll_now, &shallow_now);
      // The released retry's trials are checked against the near pairs at st.q
      // (buildRows left them in d.near).
      StartPairs start;
      if (mode.release_held) {
        ++d.release_tries;
        start.n = d.near_pairs;
        for (int i = 0; i < start.n; ++i) {
          const NearPair& np = d.near[static_cast<size_t>(i)];
          start.pair[static_cast<size_t>(i)] = np.pair;
          start.witness[static_cast<size_t>(i)] = np.witness;
          start.dist[static_cast<size_t>(i)] = np.dist;
        }
      }
      roll_held = roll_held || roll_now;
      shallow_held = shallow_held || shallow_now;
      d.constrained = d.constrained || pushed;
      const double scale = boundScale(d, st);
      if (scale <= 0) {
        bounded = false;
        break;
      }
      // No trial may take the roll past its limit, nor further past it: solveOnce's
      // level-0 hold is damped and predicts the roll linearly (see above).
      accepted = tryStep(scale, pushed, std::max(std::abs(roll_s), roll_lim_s), mode.release_held ? &start : nullptr);
      if (accepted) {
        if (!mode.with_roll) ++d.roll_dropped;
        if (mode.release_held) ++d.held_released;
        break;
      }
      refused = true;
      ikForwardChains(k, d, st.q.data(), st.act_bits);  // the trials' cache, back to st.q
    }
    if (refused && !accepted) ++d.refused;
    if (!bounded || !accepted) break;
    st.q = qc;
    E = Ec;
    worst = worst_c;
  }
}

// The §3.4 test of a candidate: a forbidden contact that is new, or deeper than at q0
// by more than the slack. base_ready caches the contacts at q0.
struct CollisionTest {
  const IkModel& k;
  IkData& d;
  const IkSettings& s;
  const Vars& q0;
  bool base_ready = false;

  bool known(const IkData::Contact& c) const {
    for (const auto& b : d.base_contacts)
      if ((b.g1 == c.g1 && b.g2 == c.g2) || (b.g1 == c.g2 && b.g2 == c.g1))
        return c.dist >= b.dist - s.penetration_slack_m;
    return false;
  }
  bool operator()(const Vars& cand) {
    if (s.proximity_prefilter && !ikMayCollide(k, d, cand.data())) {
      ++d.prefilter_skips;
      return false;
    }
    if (ikForbiddenContacts(k, d, cand.data(), d.cand_contacts) == 0) return false;
    if (!base_ready) {
      ikForbiddenContacts(k, d, q0.data(), d.base_contacts);
      base_ready = true;
    }
    for (const auto& c : d.cand_contacts)
      if (!known(c)) return true;
    return false;
  }
};

void stepImpl(const IkModel& k, IkData& d, const IkSettings& s, const Fingers& hold, bool allow_resolve);

// The pre-wave fallbacks for a refused step (IkSettings::stall_fallback): a re-solve
// with the fingers of the new contacts held and their targets dropped; the solver's step
// with those fingers held; half the step; stage 1 only; else no motion.
Vars fallbackStep(const IkModel& k, IkData& d, const IkSettings& s, const StepState& st, CollisionTest& collides,
                  double E_stage1, bool allow_resolve) {
  Fingers frozen{};
  bool any_frozen = false;
  for (const auto& c : d.cand_contacts) {
    if (collides.known(c)) continue;
    for (int g : {c.g1, c.g2}) {
      const int f = k.view.geom_finger[static_cast<size_t>(g)];
      if (f >= 0) frozen[static_cast<size_t>(f)] = any_frozen = true;
    }
  }
  Vars part = st.q, half{};
  for (size_t i = 0; i < kVars; ++i) {
    const int f = k.var_finger[i];
    if (f >= 0 && frozen[static_cast<size_t>(f)]) part[i] = st.q_stage1[i];
    half[i] = st.q_stage1[i] + 0.5 * (st.q[i] - st.q_stage1[i]);
  }
  ikForward(k, d, part.data());
  const bool part_ok = any_frozen && tipErrorSq(d, st.act, nullptr) <= E_stage1;
  ikForward(k, d, half.data());
  const bool half_ok = tipErrorSq(d, st.act, nullptr) <= E_stage1;
  if (any_frozen && allow_resolve) {
    d.q = st.q0;
    stepImpl(k, d, s, frozen, false);
    const bool resolved = !d.stalled && d.q != st.q0;
    d.stalled = true;
    if (resolved) return d.q;
  }
  if (part_ok && !collides(part)) return part;
  if (half_ok && !collides(half)) return half;
  if (st.q_stage1 != st.q0 && !collides(st.q_stage1)) return st.q_stage1;
  return st.q0;
}

// One control step. Fingers in `hold` keep their pose and their targets are dropped
// (the fallback's re-solve); allow_resolve is false inside that re-solve.
void stepImpl(const IkModel& k, IkData& d, const IkSettings& s, const Fingers& hold, bool allow_resolve) {
  d.stalled = false;
  d.constrained = false;
  d.clamped = 0;
  d.iterations_used = 0;
  d.refused = 0;
  d.roll_dropped = 0;
  d.held_released = 0;
  d.release_tries = 0;
  StepState st;
  for (size_t f = 0; f < kFingers; ++f) {
    st.act[f] = d.active[f] && finite3(d.target[f]) && !hold[f];
    st.nact += st.act[f] ? 1 : 0;
    st.act_bits |= st.act[f] ? 1 << f : 0;
  }
  for (size_t i = 0; i < kVars; ++i) {
    st.q0[i] = std::isfinite(d.q[i]) ? d.q[i] : k.rest[i];  // never propagate a NaN
    st.bound[i] = k.vmax[i] * s.dt_s;
  }
  stageUnowned(k, d, hold, st);
  ikForwardChains(k, d, st.q.data(), st.act_bits);
  const double E_stage1 = tipErrorSq(d, st.act, nullptr);
  stageSolve(k, d, s, st);
  // ---- stage 3: the §3.4 check of the whole step.
  if (s.check_collisions && st.q != st.q0) {
    CollisionTest collides{k, d, s, st.q0};
    if (collides(st.q)) {
      d.stalled = true;
      if (allow_resolve) d.stall_contacts = d.cand_contacts;  // within reserved capacity
      st.q = s.stall_fallback ? fallbackStep(k, d, s, st, collides, E_stage1, allow_resolve) : st.q0;
    }
  }
  d.q = st.q;
}

}  // namespace

void ikStep(const IkModel& k, IkData& d, const IkSettings& s) {
  d.stall_contacts.clear();
  stepImpl(k, d, s, Fingers{}, true);
  // Outputs over the caller's active set (a fallback re-solve may have dropped fingers).
  Fingers act{};
  int nact = 0;
  for (size_t f = 0; f < kFingers; ++f) {
    act[f] = d.active[f] && finite3(d.target[f]);
    nact += act[f] ? 1 : 0;
  }
  ikForward(k, d, d.q.data());
  double worst = 0;
  const double E = tipErrorSq(d, act, &worst);
  d.error_m = worst;
  d.rms_error_m = nact > 0 ? std::sqrt(E / nact) : 0.0;
  d.roll_rad = ikPalmRoll(k, d);
}

}  // namespace sticky::teleop
