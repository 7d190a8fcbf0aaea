#include "teleop/teleop_app.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace sticky::teleop {

TeleopApp::TeleopApp(const TeleopSettings& s) : s_(s) {
  xml_ = composeSceneXml(s_.scene);
  owned_ = mj::loadModelFromString(xml_);
  applyPhysicalVariations(owned_.get(), s_.scene);
  m_ = owned_.get();
  init();
}

TeleopApp::TeleopApp(const TeleopSettings& s, const mjModel* scene) : s_(s), m_(scene) { init(); }

void TeleopApp::init() {
  d_.reset(mj_makeData(m_));
  IkWorldSpec world;
  world.objects_known = s_.scene.objects_known;
  for (const ObjectPlacement& o : s_.scene.objects)
    if (o.known) world.known_bodies.push_back(o.name);
  ik_ = std::make_unique<IkModel>(makeIkModel(m_, world));
  ikd_ = std::make_unique<IkData>(makeIkData(*ik_));
  setRobotPose(m_, d_.get(), ik_->view, startPose().data());
  ikSyncWorld(*ik_, *ikd_, d_.get());
  region_ = makeControlRegion(s_.region);
  substeps_ = std::max(1, static_cast<int>(std::lround(s_.ik.dt_s / m_->opt.timestep)));
}

void TeleopApp::raiseRegion(double dz_m) {
  double& z = region_.region.center[2];
  z = std::min(s_.region.z_max_m, std::max(s_.region.z_min_m, z + dz_m));
}

void TeleopApp::step(const touch::TouchFrame* frame) {
  if (frame) frame_ = *frame;
  const double dt = s_.ik.dt_s;
  // 1. registration
  updateRegistration(reg_, frame_);
  // 2. region scroll
  updateControlRegion(region_, s_.region, frame_, t_s_, dt);
  // 3. fingertip targets
  IkData& ik = *ikd_;
  for (int f = 0; f < kFingers; ++f) {
    const size_t fi = static_cast<size_t>(f);
    const touch::Touch* t = reg_.uid[fi] == Registration::kFree ? nullptr : frame_.find(reg_.uid[fi]);
    ik.active[fi] = t != nullptr;
    if (t) {
      const auto p = touchTarget(region_, s_.region, *t);
      ik.target[fi] = Eigen::Vector3d(p[0], p[1], p[2]);
    }
  }
  // 4. IK on the commanded pose, objects from the simulation
  ikSyncWorld(*ik_, ik, d_.get());
  ikStep(*ik_, ik, s_.ik);
  // 5. actuators
  varsToCtrl(ik_->view, ik.q.data(), d_->ctrl);
  // 6. physics until the next control step (and what is coupled to it)
  for (int i = 0; i < substeps_; ++i) {
    if (!hook_) {
      stepPhysics(m_, d_.get(), ik_->view);
      continue;
    }
    mj_step1(m_, d_.get());
    compensateGravity(m_, d_.get(), ik_->view);
    hook_->physicsStep(m_, d_.get());
    mj_step2(m_, d_.get());
  }
  // mj_step leaves positions (xpos, site_xpos) computed for the qpos before its last
  // integration: recompute them, so the trace's tips, the measures and the next IK
  // sync all see the state the qpos describes (DESIGN.md trace contract).
  mj_kinematics(m_, d_.get());
  t_s_ += dt;
}

void TeleopApp::run(touch::TouchSource& source, double max_time_s, std::ostream* trace) {
  while (t_s_ < max_time_s - 1e-9) {
    const auto frames = source.take(t_s_);
    const bool done = frames.empty() && source.finished(t_s_);
    step(frames.empty() ? nullptr : &frames.back());
    if (trace) *trace << traceLine() << '\n';
    if (done) break;
  }
}

std::vector<std::pair<std::string, std::string>> stallBodyPairs(const mjModel* m, const IkData& ik) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const IkData::Contact& c : ik.stall_contacts) {
    const char* a = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[c.g1]);
    const char* b = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[c.g2]);
    std::pair<std::string, std::string> pair{a ? a : "?", b ? b : "?"};
    if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) pairs.push_back(pair);
  }
  return pairs;
}

std::string TeleopApp::traceLine() const {
  using json = nlohmann::ordered_json;  // keys in the documented order, "t" first
  json j;
  j["t"] = t_s_;
  j["qpos"] = std::vector<double>(d_->qpos, d_->qpos + m_->nq);
  json targets = json::object(), tips = json::object();
  const IkData& ik = *ikd_;
  for (int f = 0; f < kFingers; ++f) {
    const size_t fi = static_cast<size_t>(f);
    if (ik.active[fi]) targets[fingerName(f)] = {ik.target[fi].x(), ik.target[fi].y(), ik.target[fi].z()};
    const double* p = d_->site_xpos + 3 * ik_->view.tip_site[fi];
    tips[fingerName(f)] = {p[0], p[1], p[2]};
  }
  j["targets"] = targets;
  j["tips"] = tips;
  j["ik_error_m"] = ik.error_m;
  j["stalled"] = ik.stalled;
  if (ik.stalled) {
    json pairs = json::array();
    for (const auto& [a, b] : stallBodyPairs(m_, ik)) pairs.push_back({a, b});
    j["stall_pairs"] = pairs;
  }
  if (ik.refused > 0) j["ik_refused"] = true;  // the step left its targets unmet (refused_fraction)
  const auto& r = region_.region;
  j["region"] = {{"center", {r.center[0], r.center[1], r.center[2]}}, {"half", {r.half_x, r.half_y}}};
  return j.dump();
}

bool TeleopApp::saveScene(const std::string& path, std::string* error) const {
  if (!xml_.empty()) {  // the composed scene itself: same bodies, joints and qpos order
    std::ofstream out(path);
    out << xml_;
    if (!out && error) *error = path + ": cannot write";
    return static_cast<bool>(out);
  }
  char err[1024] = "";
  const int ok = mj_saveLastXML(path.c_str(), m_, err, sizeof(err));
  if (error) *error = err;
  return ok != 0;
}

}  // namespace sticky::teleop
