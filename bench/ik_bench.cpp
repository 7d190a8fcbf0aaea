// IK benchmark: per-control-step time and worst fingertip error of the whole-tree IK
// (teleop/ik.h) while 1..5 fingertip targets move along a teleoperation-like path,
// against its damping and iteration settings, with Orocos KDL's TreeIkSolverPos_NR_JL
// (+ TreeIkSolverVel_wdls) on the same tree, limits and targets as the peer.
//
// Path: every target starts on its fingertip at the start pose and moves 50 Hz step by
// step along a 3 cm circle in the table plane at 0.5 Hz (9.4 cm/s), with 5 mm of
// vertical motion and an 8 mm spread/pinch of each finger about the hand's centre.
// error = mean over the control steps of the worst active fingertip error after the
// step, metres. time_us = median wall time of one control step's solve.
// Case "reach" (ours only, the damping sweep): the targets run away from the shoulder
// at 0.15 m/s for 6 s, far past the arm's reach, so the arm stretches into its
// singularity; there the damping schedule decides how close the tips get and how
// calmly. Its settings column adds the largest per-step joint motion as a fraction of
// the velocity bound.
//
// Differences the peer gets, stated so the numbers are read right:
//  - KDL trees have no joint coupling: each J1/J2 pair is two free joints (31 vs 27
//    variables), so KDL's solutions need not be executable by the hand.
//  - KDL solves position only here (task-space weights 0 on rotation rows) and has
//    neither the palm-roll task nor velocity bounds; it starts each control step from
//    its previous solution, with maxiter Newton iterations.
//  - Our rows with "collision" include the §3.4 MuJoCo collision check; the others do not.
//    Rows with "avoidance" add ik.h's levels 0, 3 and 4 (contact constraints with the
//    near pairs, avoidance, posture at its default, off): "track+avoidance+collision" is
//    the teleop default.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/segment.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeiksolverpos_nr_jl.hpp>
#include <kdl/treeiksolvervel_wdls.hpp>

#include "bench/bench.h"
#include "teleop/ik.h"
#include "teleop/scene.h"

namespace sticky::bench {

namespace {

using namespace sticky::teleop;
namespace mj = sticky::mj;
using Clock = std::chrono::steady_clock;

constexpr double kDt = 0.02;

struct Path {
  std::array<Eigen::Vector3d, kFingers> start;  // fingertips at the start pose
  Eigen::Vector3d centre;
  Eigen::Vector3d at(int finger, int step) const {
    const double t = step * kDt, w = 2 * M_PI * 0.5;
    const Eigen::Vector3d circle(0.03 * (std::cos(w * t) - 1.0), 0.03 * std::sin(w * t),
                                 0.005 * std::sin(2 * w * t));
    Eigen::Vector3d radial = start[static_cast<size_t>(finger)] - centre;
    radial.z() = 0;
    if (radial.norm() > 0) radial.normalize();
    return start[static_cast<size_t>(finger)] + circle + 0.008 * std::sin(1.3 * w * t) * radial;
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

// ---- KDL: the same tree. Each node is a fixed segment (the body offset) followed by a
// segment whose joint turns about the node's axis, as MuJoCo and our FK compose them.
struct KdlModel {
  KDL::Tree tree{"root"};
  std::array<std::string, kFingers> tip;
  std::vector<int> node_qnr;  // per IK node, KDL joint index or -1
  KDL::JntArray qmin, qmax;
};

KDL::Frame toFrame(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

KdlModel buildKdl(const IkModel& k) {
  KdlModel kd;
  auto add = [&](const KDL::Segment& s, const std::string& hook) {
    if (!kd.tree.addSegment(s, hook)) throw std::runtime_error("KDL tree: cannot add " + s.getName());
  };
  add(KDL::Segment("base", KDL::Joint(KDL::Joint::None), toFrame(k.base_rot, k.base_pos)), "root");
  auto name = [](int n) { return "n" + std::to_string(n); };
  for (int n = 0; n < k.nnode; ++n) {
    const size_t i = static_cast<size_t>(n);
    const std::string parent = k.parent[i] < 0 ? "base" : name(k.parent[i]);
    add(KDL::Segment(name(n) + "_fix", KDL::Joint(KDL::Joint::None), toFrame(k.rot_local[i], k.pos_local[i])),
        parent);
    if (k.var[i] >= 0) {
      const Eigen::Vector3d& a = k.axis_local[i];
      add(KDL::Segment(name(n), KDL::Joint("j" + std::to_string(n), KDL::Vector::Zero(),
                                           KDL::Vector(a.x(), a.y(), a.z()), KDL::Joint::RotAxis),
                       KDL::Frame::Identity()),
          name(n) + "_fix");
    } else {
      add(KDL::Segment(name(n), KDL::Joint(KDL::Joint::None), KDL::Frame::Identity()), name(n) + "_fix");
    }
  }
  for (size_t f = 0; f < kFingers; ++f) {
    kd.tip[f] = std::string("tip_") + fingerName(static_cast<int>(f));
    const Eigen::Vector3d& p = k.tip_local[f];
    add(KDL::Segment(kd.tip[f], KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(p.x(), p.y(), p.z()))),
        name(k.tip_node[f]));
  }
  const unsigned nj = kd.tree.getNrOfJoints();
  kd.qmin.resize(nj);
  kd.qmax.resize(nj);
  kd.node_qnr.assign(static_cast<size_t>(k.nnode), -1);
  const auto& segs = kd.tree.getSegments();
  for (int n = 0; n < k.nnode; ++n) {
    const size_t i = static_cast<size_t>(n);
    if (k.var[i] < 0) continue;
    const auto it = segs.find(name(n));
    const int qnr = static_cast<int>(GetTreeElementQNr(it->second));
    kd.node_qnr[i] = qnr;
    kd.qmin(static_cast<unsigned>(qnr)) = k.lo[static_cast<size_t>(k.var[i])];
    kd.qmax(static_cast<unsigned>(qnr)) = k.hi[static_cast<size_t>(k.var[i])];
  }
  return kd;
}

KDL::JntArray kdlFromVars(const IkModel& k, const KdlModel& kd, const std::array<double, kVars>& q) {
  KDL::JntArray out(kd.tree.getNrOfJoints());
  for (size_t i = 0; i < static_cast<size_t>(k.nnode); ++i)
    if (kd.node_qnr[i] >= 0) out(static_cast<unsigned>(kd.node_qnr[i])) = q[static_cast<size_t>(k.var[i])];
  return out;
}

Eigen::Vector3d toEigen(const KDL::Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

struct Setting {
  int iterations;
  double lambda_max;
  bool collision;
  bool avoidance = false;  // levels 0, 3 and 4 of ik.h (contact constraints, avoidance,
                           // posture); off: the fingertip and roll tasks alone
};

}  // namespace

std::vector<Row> runIkBench(const SuiteOptions& opt) {
  std::vector<Row> rows;
  mj::ModelPtr m = loadScene(SceneSpec{});  // robot + table
  const IkModel k = makeIkModel(m.get());
  IkData d = makeIkData(k);
  Path path;
  ikForward(k, d, startPose().data());
  path.start = d.tip;
  path.centre = Eigen::Vector3d::Zero();
  for (const auto& t : d.tip) path.centre += t / kFingers;
  const int steps = opt.quick ? 100 : 300;
  const std::vector<int> sizes = opt.quick ? std::vector<int>{1, 3, 5} : std::vector<int>{1, 2, 3, 4, 5};

  std::vector<Setting> settings;
  if (opt.quick) {
    // push_back, not assignment from a braced list: GCC 12 at -O2 warns falsely
    // (-Wnonnull in the inlined memmove) on the latter.
    settings.push_back({1, 0.02, false});
    settings.push_back({2, 0.02, false});
    settings.push_back({2, 0.02, true});
    settings.push_back({2, 0.02, true, true});
  } else {
    for (int it : {1, 2, 4})
      for (double lm : {0.005, 0.02, 0.05}) settings.push_back({it, lm, false});
    settings.push_back({2, 0.02, true});
    for (int it : {1, 2, 4}) settings.push_back({it, 0.02, false, true});
    settings.push_back({2, 0.02, true, true});  // the teleop default
  }
  for (int size : sizes) {
    for (const Setting& st : settings) {
      IkSettings s;
      s.iterations = st.iterations;
      s.lambda_max_m = st.lambda_max;
      s.check_collisions = st.collision;
      s.avoidance = st.avoidance;
      s.posture_gain = st.avoidance ? IkSettings{}.posture_gain : 0.0;
      d.q = startPose();
      std::vector<double> times, errs;
      int stalls = 0;
      for (int i = 0; i < steps; ++i) {
        for (size_t f = 0; f < kFingers; ++f) {
          d.active[f] = static_cast<int>(f) < size;
          d.target[f] = path.at(static_cast<int>(f), i + 1);
        }
        const auto t0 = Clock::now();
        ikStep(k, d, s);
        times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        errs.push_back(d.error_m);
        stalls += d.stalled ? 1 : 0;
      }
      Row r;
      r.suite = "ik";
      r.case_name = std::string("track") + (st.avoidance ? "+avoidance" : "") + (st.collision ? "+collision" : "");
      r.impl = "sticky";
      r.size = size;
      r.iterations = st.iterations;
      r.time_us = median(times);
      r.sim_s = kDt;
      r.error = mean(errs);
      r.error_unit = "m";
      r.settings = "lambda_max=" + std::to_string(st.lambda_max) + " sigma0=" + std::to_string(s.sigma0_m) +
                   " collision=" + (st.collision ? "on" : "off") + " max_err=" +
                   std::to_string(*std::max_element(errs.begin(), errs.end())) +
                   " stalls=" + std::to_string(stalls);
      rows.push_back(r);
    }
  }

  // ---- damping near the singularity: targets running out of reach
  {
    const std::vector<int> reach_sizes = opt.quick ? std::vector<int>{5} : std::vector<int>{1, 3, 5};
    const std::vector<double> lambdas = opt.quick ? std::vector<double>{0.0, 0.02} : std::vector<double>{0.0, 0.005, 0.02, 0.05};
    const Eigen::Vector3d dir = Eigen::Vector3d(0.8, -0.6, 0.0).normalized();
    for (int size : reach_sizes)
      for (double lm : lambdas) {
        IkSettings s;
        s.lambda_max_m = lm;
        s.check_collisions = false;
        s.avoidance = false;  // the damping alone decides here
        s.posture_gain = 0;
        s.roll_limit_rad = M_PI;
        d.q = startPose();
        std::vector<double> times, errs;
        double max_ratio = 0, max_lambda = 0;
        for (int i = 0; i < steps; ++i) {
          const double travel = 0.15 * kDt * (i + 1) * (opt.quick ? 3.0 : 1.0);
          for (size_t f = 0; f < kFingers; ++f) {
            d.active[f] = static_cast<int>(f) < size;
            d.target[f] = path.start[f] + travel * dir;
          }
          const auto before = d.q;
          const auto t0 = Clock::now();
          ikStep(k, d, s);
          times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
          errs.push_back(d.error_m);
          max_lambda = std::max(max_lambda, d.lambda_m);
          for (size_t v = 0; v < kVars; ++v)
            max_ratio = std::max(max_ratio, std::abs(d.q[v] - before[v]) / (k.vmax[v] * kDt));
        }
        Row r;
        r.suite = "ik";
        r.case_name = "reach";
        r.impl = "sticky";
        r.size = size;
        r.iterations = s.iterations;
        r.time_us = median(times);
        r.sim_s = kDt;
        r.error = mean(errs);
        r.error_unit = "m";
        r.settings = "lambda_max=" + std::to_string(lm) + " sigma0=" + std::to_string(s.sigma0_m) +
                     " final_err=" + std::to_string(errs.back()) + " max_step/bound=" + std::to_string(max_ratio) +
                     " max_lambda_used=" + std::to_string(max_lambda);
        rows.push_back(r);
      }
  }

  // ---- KDL peer
  const KdlModel kd = buildKdl(k);
  {
    // The KDL tree must place the fingertips where our FK does.
    KDL::TreeFkSolverPos_recursive fk(kd.tree);
    const KDL::JntArray q = kdlFromVars(k, kd, startPose());
    for (size_t f = 0; f < kFingers; ++f) {
      KDL::Frame F;
      fk.JntToCart(q, F, kd.tip[f]);
      if ((toEigen(F.p) - path.start[f]).norm() > 1e-9) throw std::runtime_error("KDL tree FK differs from ours");
    }
  }
  const std::vector<int> kdl_iters = opt.quick ? std::vector<int>{1, 5, 20} : std::vector<int>{1, 2, 5, 10, 20, 50};
  const double kdl_lambda = 0.01;
  for (int size : sizes) {
    std::vector<std::string> endpoints;
    for (int f = 0; f < size; ++f) endpoints.push_back(kd.tip[static_cast<size_t>(f)]);
    KDL::TreeFkSolverPos_recursive fk(kd.tree);
    KDL::TreeIkSolverVel_wdls vik(kd.tree, endpoints);
    Eigen::MatrixXd Wts = Eigen::MatrixXd::Zero(6 * size, 6 * size);
    for (int e = 0; e < size; ++e) Wts.block<3, 3>(6 * e, 6 * e).setIdentity();  // position rows only
    vik.setWeightTS(Wts);
    vik.setLambda(kdl_lambda);
    for (int maxiter : kdl_iters) {
      KDL::TreeIkSolverPos_NR_JL ik(kd.tree, endpoints, kd.qmin, kd.qmax, fk, vik,
                                    static_cast<unsigned>(maxiter), 1e-9);
      KDL::JntArray q = kdlFromVars(k, kd, startPose()), qout(q.rows());
      std::vector<double> times, errs;
      for (int i = 0; i < steps; ++i) {
        KDL::Frames targets;
        for (int f = 0; f < size; ++f) {
          KDL::Frame cur;
          fk.JntToCart(q, cur, kd.tip[static_cast<size_t>(f)]);  // rotation: unweighted
          const Eigen::Vector3d p = path.at(f, i + 1);
          targets[kd.tip[static_cast<size_t>(f)]] = KDL::Frame(cur.M, KDL::Vector(p.x(), p.y(), p.z()));
        }
        const auto t0 = Clock::now();
        ik.CartToJnt(q, targets, qout);
        times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        q = qout;
        double worst = 0;
        for (int f = 0; f < size; ++f) {
          KDL::Frame F;
          fk.JntToCart(q, F, kd.tip[static_cast<size_t>(f)]);
          worst = std::max(worst, (toEigen(F.p) - path.at(f, i + 1)).norm());
        }
        errs.push_back(std::isfinite(worst) ? worst : 1e9);
      }
      Row r;
      r.suite = "ik";
      r.case_name = "track";
      r.impl = "kdl";
      r.size = size;
      r.iterations = maxiter;
      r.time_us = median(times);
      r.sim_s = kDt;
      r.error = mean(errs);
      r.error_unit = "m";
      r.settings = "TreeIkSolverPos_NR_JL+wdls lambda=" + std::to_string(kdl_lambda) +
                   " position-only, J1/J2 uncoupled, no velocity bound max_err=" +
                   std::to_string(*std::max_element(errs.begin(), errs.end()));
      rows.push_back(r);
    }
  }
  return rows;
}

}  // namespace sticky::bench
