#include "cloth/cloth_app.h"

#include <algorithm>
#include <cmath>

#include "cloth/mesh_cloth.h"
#include "cloth/outline_mesh.h"
#include "cloth/split_tear.h"

namespace sticky::cloth {

namespace {

std::array<float, 3> toFloat(const std::array<double, 3>& p) {
  return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
}

// Distance between two points within the region's plane (their offset's part along
// the normal left out): xy distance on the thesis's plane, as it always was.
double inPlaneDistance(const touch::Region& r, const std::array<double, 3>& a, const std::array<double, 3>& b) {
  if (touch::isLevel(r)) return std::hypot(a[0] - b[0], a[1] - b[1]);
  const touch::Axis3 d{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return std::hypot(touch::dot(d, r.axis_u), touch::dot(d, r.axis_v));
}

}  // namespace

ClothApp::ClothApp(const ClothAppSettings& settings)
    : settings_(settings),
      region_(settings.region),
      tear_mode_(settings.tear_mode),
      ellipse_(settings.stick_by_contact_ellipse),
      outline_(settings.create_outline),
      finger_radius_m_(settings.finger_radius_m) {
  applyAspect();
}

ClothId ClothApp::addCloth(const GridDef& def) {
  return addGridCloth(world_, def, settings_.step.frame_dt_s / std::max(1, settings_.step.substeps));
}

void ClothApp::addCollider(const Collider& c) {
  // Pushers are rebuilt every frame at the end of the list: drop them first.
  world_.colliders.resize(world_.colliders.size() - static_cast<size_t>(pushers_));
  pushers_ = 0;
  world_.colliders.push_back(c);
}

void ClothApp::setMode(ClothMode mode) {
  for (Finger& f : fingers_) {
    releaseAnchor(world_.model, world_.state, world_.anchors, f.anchor);
    f.anchor = {};
  }
  stroke_uid_ = -1;
  stroke_.clear();
  mode_ = mode;
}

void ClothApp::setFingerRadius(float radius_m) {
  if (std::isfinite(radius_m) && radius_m > 0) finger_radius_m_ = radius_m;
}

void ClothApp::applyAspect() {
  if (!(region_.half_x > 0) || !std::isfinite(region_.half_x)) region_.half_x = 0.5;
  // A tilted plane's axes are made orthonormal; axes that cannot be are the thesis's.
  if (!touch::isLevel(region_) && !touch::setPlaneAxes(region_, region_.axis_u, region_.axis_v)) {
    region_.axis_u = {1, 0, 0};
    region_.axis_v = {0, 1, 0};
  }
  if (aspect_override_ && *aspect_override_ > 0)
    region_.half_y = region_.half_x * *aspect_override_;
  else
    touch::clampToPadAspect(region_, settings_.pad_aspect);
}

void ClothApp::setRegion(const touch::Region& r) {
  region_ = r;
  applyAspect();
}

void ClothApp::moveRegion(double dx_m, double dy_m) {
  if (!std::isfinite(dx_m) || !std::isfinite(dy_m)) return;
  if (touch::isLevel(region_)) {
    region_.center[0] += dx_m;
    region_.center[1] += dy_m;
    return;
  }
  for (int k = 0; k < 3; ++k) region_.center[k] += dx_m * region_.axis_u[k] + dy_m * region_.axis_v[k];
}

CaptureFrame ClothApp::captureFrame() const {
  CaptureFrame f;
  if (touch::isLevel(region_)) return f;
  f.level = false;
  f.u = toFloat(region_.axis_u);
  f.v = toFloat(region_.axis_v);
  return f;
}

void ClothApp::scaleRegion(double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return;
  region_.half_x *= factor;
  region_.half_y *= factor;
  applyAspect();
}

void ClothApp::setAspectOverride(std::optional<double> ratio) {
  aspect_override_ = ratio;
  applyAspect();
}

void ClothApp::ingest(const touch::TouchFrame& frame) {
  // Lift-offs.
  for (size_t k = 0; k < fingers_.size();) {
    if (!frame.find(fingers_[k].uid)) {
      liftOff(fingers_[k], frame.t_s);
      fingers_.erase(fingers_.begin() + static_cast<long>(k));
    } else {
      ++k;
    }
  }
  // Moves, then touch-downs (frame touches are sorted by uid).
  for (const touch::Touch& t : frame.touches) {
    if (!std::isfinite(t.u) || !std::isfinite(t.v)) continue;
    auto it = std::find_if(fingers_.begin(), fingers_.end(),
                           [&](const Finger& f) { return f.uid == t.uid; });
    if (it != fingers_.end())
      touchMove(*it, t);
    else
      touchDown(t, frame.t_s);
  }
  updatePinch();
}

void ClothApp::touchDown(const touch::Touch& t, double t_s) {
  Finger f;
  f.uid = t.uid;
  f.p = touch::padToWorld(region_, t.u, t.v);
  f.pad_start = f.pad_last = {t.u, t.v};
  f.t_down_s = t_s;
  f.p_stepped = f.p;
  if (mode_ == ClothMode::Create || mode_ == ClothMode::Cut || mode_ == ClothMode::Stitch) {
    if (fingers_.empty() && stroke_uid_ < 0) {
      stroke_uid_ = t.uid;
      stroke_valid_ = true;
      stroke_.clear();
      stroke_.push_back({t.u, t.v});
    } else {
      stroke_valid_ = false;  // a second finger: not a single continuous stroke
    }
  } else if (mode_ == ClothMode::Manipulate) {
    float radius = finger_radius_m_;
    if (settings_.radius_from_touch_area && t.area && std::isfinite(*t.area) && *t.area > 0) {
      const double region_area = 4.0 * region_.half_x * region_.half_y;
      radius = std::clamp(static_cast<float>(std::sqrt(*t.area * region_area / M_PI)),
                          0.25f * finger_radius_m_, 4.0f * finger_radius_m_);
    }
    ContactShape shape;
    const bool blob = contactShape(t, shape, radius);
    f.anchor = createAnchor(world_.anchors, AnchorKind::Finger, toFloat(f.p), radius);
    const StickSelect sel = top_only_ ? StickSelect::TopOnly : StickSelect::AllLayers;
    if (blob) {
      restickParticles(world_.model, world_.state, world_.anchors, f.anchor, sel, shape, false, captureFrame());
      f.blob = {*t.width, *t.height, t.angle.value_or(0.0)};
    } else {
      stickParticles(world_.model, world_.state, world_.anchors, f.anchor, sel, captureFrame());
    }
  }
  fingers_.push_back(f);
}

bool ClothApp::contactShape(const touch::Touch& t, ContactShape& shape, float& radius_m) const {
  if (!ellipse_ || !t.width || !t.height || !(*t.width > 0) || !(*t.height > 0) || !std::isfinite(*t.width) ||
      !std::isfinite(*t.height))
    return false;
  const double al = t.angle && std::isfinite(*t.angle) ? *t.angle : 0.0;
  // Pad ellipse: |diag(2/w, 2/h)·R(-al)·d_pad| <= 1; the pad maps to the region by
  // d_world = diag(2a, -2b)·d_pad, so M_world = M_pad·diag(1/(2a), -1/(2b)).
  const double c = std::cos(al), s = std::sin(al);
  const double r1[2] = {2 / *t.width * c, 2 / *t.width * s}, r2[2] = {-2 / *t.height * s, 2 / *t.height * c};
  const double ia = 1 / (2 * region_.half_x), ib = -1 / (2 * region_.half_y);
  shape.m = {static_cast<float>(r1[0] * ia), static_cast<float>(r1[1] * ib), static_cast<float>(r2[0] * ia),
             static_cast<float>(r2[1] * ib)};
  // Shown as the disc of the same area.
  radius_m = static_cast<float>(std::sqrt(*t.width * region_.half_x * *t.height * region_.half_y));
  return true;
}

void ClothApp::touchMove(Finger& f, const touch::Touch& t) {
  ContactShape shape;
  float radius = 0;
  if (mode_ == ClothMode::Manipulate && contactShape(t, shape, radius)) {
    const std::array<double, 3> blob{*t.width, *t.height, t.angle.value_or(0.0)};
    if (blob != f.blob) {  // the contact changed shape: hold what lies under it now
      restickParticles(world_.model, world_.state, world_.anchors, f.anchor,
                       top_only_ ? StickSelect::TopOnly : StickSelect::AllLayers, shape, true, captureFrame());
      if (anchorAlive(world_.anchors, f.anchor)) world_.anchors.slots[static_cast<size_t>(f.anchor.slot)].radius = radius;
      f.blob = blob;
    }
  }
  if (touch::isLevel(region_)) {
    const auto a = touch::padToWorld(region_, f.pad_last[0], f.pad_last[1]);
    const auto b = touch::padToWorld(region_, t.u, t.v);
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    f.p[0] += dx;
    if (f.lifting) {
      // Pad-y motion becomes motion along +z (fig. 2.6, §2.2.3); never below the plane.
      f.p[2] = std::max(region_.center[2], f.p[2] + dy);
    } else {
      f.p[1] += dy;
    }
  } else {
    // A tilted touch plane: pad x moves along axis_u, pad y along axis_v, or, lifting,
    // along the plane's normal (towards the camera), never below the plane.
    const double ds = (t.u - f.pad_last[0]) * 2.0 * region_.half_x, dt = (f.pad_last[1] - t.v) * 2.0 * region_.half_y;
    const touch::Axis3 n = touch::regionNormal(region_);
    const touch::Axis3& along = f.lifting ? n : region_.axis_v;
    for (int k = 0; k < 3; ++k) f.p[k] += ds * region_.axis_u[k] + dt * along[k];
    const double h = touch::dot({f.p[0] - region_.center[0], f.p[1] - region_.center[1], f.p[2] - region_.center[2]}, n);
    if (f.lifting && h < 0)
      for (int k = 0; k < 3; ++k) f.p[k] -= h * n[k];
  }
  f.pad_last = {t.u, t.v};
  f.max_move_pad = std::max(f.max_move_pad, std::hypot(t.u - f.pad_start[0], t.v - f.pad_start[1]));
  moveAnchor(world_.anchors, f.anchor, toFloat(f.p));
  if ((mode_ == ClothMode::Create || mode_ == ClothMode::Cut || mode_ == ClothMode::Stitch) &&
      t.uid == stroke_uid_)
    stroke_.push_back({t.u, t.v});
}

void ClothApp::liftOff(Finger& f, double t_s) {
  const bool tap = t_s - f.t_down_s <= settings_.tap_max_s && f.max_move_pad <= settings_.tap_max_move_pad;
  switch (mode_) {
    case ClothMode::Manipulate:
      releaseAnchor(world_.model, world_.state, world_.anchors, f.anchor);
      break;
    case ClothMode::Pin:
      if (tap) {
        const AnchorId pin = createAnchor(world_.anchors, AnchorKind::Pin, toFloat(f.p),
                                          settings_.pin_radius_m);
        if (stickParticles(world_.model, world_.state, world_.anchors, pin, StickSelect::AllLayers, captureFrame()) > 0)
          pins_.push_back(pin);
        else
          releaseAnchor(world_.model, world_.state, world_.anchors, pin);  // no cloth there
      }
      break;
    case ClothMode::DeletePin:
      if (tap) {
        int best = -1;
        double best_d = finger_radius_m_;
        for (size_t k = 0; k < pins_.size(); ++k) {
          const Anchor* a = findAnchor(world_.anchors, pins_[k]);
          if (!a) continue;
          const double d = inPlaneDistance(region_, {a->p[0], a->p[1], a->p[2]}, f.p);
          if (d <= best_d) {
            best_d = d;
            best = static_cast<int>(k);
          }
        }
        if (best >= 0) {
          releaseAnchor(world_.model, world_.state, world_.anchors, pins_[best]);
          pins_.erase(pins_.begin() + best);
        }
      }
      break;
    case ClothMode::Create:
      if (f.uid == stroke_uid_) finishStroke(stroke_valid_ && fingers_.size() == 1);
      break;
    case ClothMode::Cut:
    case ClothMode::Stitch:
      if (f.uid == stroke_uid_) finishSwipe(stroke_valid_ && fingers_.size() == 1);
      break;
    case ClothMode::Smooth:
      break;  // a non-sticky finger holds nothing
  }
  f.anchor = {};
}

void ClothApp::finishStroke(bool valid) {
  stroke_uid_ = -1;
  last_created_ = {};
  if (!valid) {
    last_creation_ = StrokeRect{};
    last_creation_.reason = "not a single continuous stroke: another finger touched during it";
    return;
  }
  if (outline_) {
    finishOutline();
    return;
  }
  last_creation_ = recognizeRectangle(stroke_, settings_.creation);
  stroke_.clear();
  if (!last_creation_.ok) return;
  if (!touch::isLevel(region_)) {
    finishRectangleInPlane();
    return;
  }
  const auto lo = touch::padToWorld(region_, last_creation_.u_min, last_creation_.v_max);
  const auto hi = touch::padToWorld(region_, last_creation_.u_max, last_creation_.v_min);
  const double wx = hi[0] - lo[0], wy = hi[1] - lo[1];
  GridDef def = rectangleGrid(wx, wy);
  // On top: above every particle already under the new rectangle (fig. 2.1).
  double z = (settings_.step.floor ? settings_.step.floor_z_m : region_.center[2]) +
             settings_.step.surface_offset_m;
  const ClothState& s = world_.state;
  for (int i = 0; i < world_.model.particles(); ++i) {
    const float x = s.x[3 * i], y = s.x[3 * i + 1];
    if (x >= lo[0] && x <= hi[0] && y >= lo[1] && y <= hi[1])
      z = std::max(z, static_cast<double>(s.x[3 * i + 2]) + settings_.layer_gap_m);
  }
  def.origin = {static_cast<float>(lo[0]), static_cast<float>(lo[1]), static_cast<float>(z)};
  def.edge_u = {static_cast<float>(wx), 0, 0};
  def.edge_v = {0, static_cast<float>(wy), 0};
  addCreatedRectangle(def, wx, wy);
}

GridDef ClothApp::rectangleGrid(double wx, double wy) const {
  const double sp = std::max(1e-3f, settings_.particle_spacing_m);
  const int side = std::max(2, settings_.max_grid_side);
  GridDef def;
  def.cols = std::clamp(static_cast<int>(std::lround(wx / sp)) + 1, 2, side);
  def.rows = std::clamp(static_cast<int>(std::lround(wy / sp)) + 1, 2, side);
  return def;
}

void ClothApp::addCreatedRectangle(GridDef def, double wx, double wy) {
  def.mass_kg = static_cast<float>(std::max(1e-4, wx * wy * settings_.cloth_density_kg_m2));
  def.material = settings_.material;
  last_created_ = addCloth(def);
  if (!last_created_.valid()) {
    last_creation_.ok = false;
    last_creation_.reason = "rectangle could not be built into a cloth";
  }
}

void ClothApp::finishRectangleInPlane() {
  // The rectangle lies in the tilted touch plane, its edges along the plane's axes,
  // one surface offset above the plane (along its normal) and above every particle
  // already over it (the creation rule of fig. 2.1, heights measured along the normal).
  const StrokeRect& rc = last_creation_;
  const auto lo = touch::padToWorld(region_, rc.u_min, rc.v_max);
  const double wx = (rc.u_max - rc.u_min) * 2.0 * region_.half_x, wy = (rc.v_max - rc.v_min) * 2.0 * region_.half_y;
  GridDef def = rectangleGrid(wx, wy);
  const touch::Axis3 n = touch::regionNormal(region_);
  double h = settings_.step.surface_offset_m;
  const ClothState& s = world_.state;
  for (int i = 0; i < world_.model.particles(); ++i) {
    const touch::Axis3 d{s.x[3 * i] - lo[0], s.x[3 * i + 1] - lo[1], s.x[3 * i + 2] - lo[2]};
    const double a = touch::dot(d, region_.axis_u), b = touch::dot(d, region_.axis_v);
    if (a >= 0 && a <= wx && b >= 0 && b <= wy) h = std::max(h, touch::dot(d, n) + settings_.layer_gap_m);
  }
  for (int k = 0; k < 3; ++k) {
    def.origin[static_cast<size_t>(k)] = static_cast<float>(lo[k] + h * n[k]);
    def.edge_u[static_cast<size_t>(k)] = static_cast<float>(wx * region_.axis_u[k]);
    def.edge_v[static_cast<size_t>(k)] = static_cast<float>(wy * region_.axis_v[k]);
  }
  addCreatedRectangle(def, wx, wy);
}

void ClothApp::finishOutline() {
  const StrokeOutline o = recognizeOutline(stroke_, settings_.outline);
  stroke_.clear();
  last_creation_ = StrokeRect{};
  last_creation_.reason = o.reason;
  if (!o.ok) return;
  if (!touch::isLevel(region_)) {  // MeshDef lays a mesh at one height (mesh_cloth.h)
    last_creation_.reason = "outline cloths are made on the floor plane only: turn the camera touch plane off";
    return;
  }
  std::vector<std::array<double, 2>> poly;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& uv : o.polygon) {
    const auto p = touch::padToWorld(region_, uv[0], uv[1]);
    poly.push_back({p[0], p[1]});
    x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  }
  const PolygonMesh mesh = meshPolygon(poly, std::max(1e-3f, settings_.particle_spacing_m));
  if (!mesh.ok) {
    last_creation_.reason = mesh.reason;
    return;
  }
  MeshDef def;
  def.vertices = mesh.vertices;
  def.triangles = mesh.triangles;
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[static_cast<size_t>(t[0])];
    const auto& b = mesh.vertices[static_cast<size_t>(t[1])];
    const auto& c = mesh.vertices[static_cast<size_t>(t[2])];
    area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  // On top of every particle already under the outline's box, as rectangles are.
  double z = (settings_.step.floor ? settings_.step.floor_z_m : region_.center[2]) + settings_.step.surface_offset_m;
  const ClothState& s = world_.state;
  for (int i = 0; i < world_.model.particles(); ++i)
    if (s.x[3 * i] >= x0 && s.x[3 * i] <= x1 && s.x[3 * i + 1] >= y0 && s.x[3 * i + 1] <= y1)
      z = std::max(z, static_cast<double>(s.x[3 * i + 2]) + settings_.layer_gap_m);
  def.z_m = static_cast<float>(z);
  def.mass_kg = static_cast<float>(std::max(1e-4, area * settings_.cloth_density_kg_m2));
  def.material = settings_.material;
  last_created_ = addMeshCloth(world_, def);
  last_creation_.ok = last_created_.valid();
  // The outline's box on the pad.
  last_creation_.u_min = last_creation_.v_min = 1e300;
  last_creation_.u_max = last_creation_.v_max = -1e300;
  for (const auto& uv : o.polygon) {
    last_creation_.u_min = std::min(last_creation_.u_min, uv[0]), last_creation_.u_max = std::max(last_creation_.u_max, uv[0]);
    last_creation_.v_min = std::min(last_creation_.v_min, uv[1]), last_creation_.v_max = std::max(last_creation_.v_max, uv[1]);
  }
  if (!last_creation_.ok) last_creation_.reason = "the outline could not be built into a cloth";
}

void ClothApp::finishSwipe(bool valid) {
  stroke_uid_ = -1;
  if (!valid) {
    last_edit_ = EditReport{};
    last_edit_.reason = "not a single continuous swipe: another finger touched during it";
  } else {
    std::vector<std::array<double, 2>> path;
    for (const auto& uv : stroke_) {
      const auto p = touch::padToWorld(region_, uv[0], uv[1]);
      path.push_back({p[0], p[1]});
    }
    last_edit_ = mode_ == ClothMode::Cut ? cutAlongPath(world_, path)
                                         : stitchAlongPath(world_, path, settings_.stitch_reach_m);
  }
  if (!last_edit_.ok) ++edits_refused_;
  stroke_.clear();
}

void ClothApp::updatePushers(double dt_s) {
  // Last frame's pushers (and only they) come off the end of the list.
  world_.colliders.resize(world_.colliders.size() - static_cast<size_t>(pushers_));
  pushers_ = 0;
  if (mode_ != ClothMode::Smooth || !(dt_s > 0) || !std::isfinite(dt_s)) return;
  const double base = settings_.step.floor ? std::max(region_.center[2], double(settings_.step.floor_z_m))
                                           : region_.center[2];
  // The fingertip's face lies one resting offset above the cloth resting on the
  // plane, so the cloth under it is pressed to its resting height.
  const float bottom = static_cast<float>(base + 2.0 * settings_.step.surface_offset_m);
  for (Finger& f : fingers_) {
    const std::array<float, 3> v{static_cast<float>((f.p[0] - f.p_stepped[0]) / dt_s),
                                 static_cast<float>((f.p[1] - f.p_stepped[1]) / dt_s), 0.0f};
    world_.colliders.push_back(pusherCollider({static_cast<float>(f.p[0]), static_cast<float>(f.p[1]), bottom},
                                              finger_radius_m_, v, settings_.smooth_friction));
    ++pushers_;
    f.p_stepped = f.p;
  }
}

void ClothApp::updatePinch() {
  const float d_on = settings_.pinch_distance_m;
  const float d_off = d_on * std::max(1.0f, settings_.pinch_release_factor);
  std::vector<char> now(fingers_.size(), 0);  // few fingers; allocation outside the step
  for (size_t a = 0; a < fingers_.size(); ++a) {
    const Anchor* fa = findAnchor(world_.anchors, fingers_[a].anchor);
    if (!fa || fa->stuck == 0) continue;
    for (size_t b = a + 1; b < fingers_.size(); ++b) {
      const Anchor* fb = findAnchor(world_.anchors, fingers_[b].anchor);
      if (!fb || fb->stuck == 0) continue;
      const double d = inPlaneDistance(region_, fingers_[a].p, fingers_[b].p);
      const double limit = fingers_[a].pinched && fingers_[b].pinched ? d_off : d_on;
      if (d < limit) now[a] = now[b] = 1;
    }
  }
  for (size_t k = 0; k < fingers_.size(); ++k) {
    Finger& f = fingers_[k];
    f.pinched = now[k] != 0;
    const Anchor* a = findAnchor(world_.anchors, f.anchor);
    f.lifting = f.pinched || (lift_hotkey_ && a && a->stuck > 0);
  }
}

StepReport ClothApp::step() {
  const StepReport r = stepDt(settings_.step.frame_dt_s);
  std::vector<float>& ratio = world_.model.tear_ratio;
  if (tear_scale_ != 1.0)  // constraints made since the last step take the scale too
    for (; tear_scaled_ < ratio.size(); ++tear_scaled_) ratio[tear_scaled_] *= static_cast<float>(tear_scale_);
  else
    tear_scaled_ = ratio.size();
  return r;
}

void ClothApp::scaleTearRatios(double f) {
  std::vector<float>& ratio = world_.model.tear_ratio;
  for (size_t i = 0; i < tear_scaled_; ++i) ratio[i] *= static_cast<float>(f);  // the list only grows
  tear_scale_ *= f;
  for (; tear_scaled_ < ratio.size(); ++tear_scaled_) ratio[tear_scaled_] *= static_cast<float>(tear_scale_);
}

StepReport ClothApp::stepDt(double dt_s) {
  updatePushers(dt_s);
  const bool split = tear_mode_ == TearMode::SplitParticles;
  const bool fingers_moved = maxFingerMotion(world_.anchors) > 0;  // before the step ends the frame
  StepSettings step = settings_.step;
  if (split) step.tearing = false;  // the splitting tear runs after the step (it edits the model)
  StepReport r = stepWorld(world_, step, dt_s);
  if (split && settings_.step.tearing && r.dt_used_s > 0 &&
      (!settings_.step.tear_only_while_fingers_move || fingers_moved))
    r.torn += tearBySplitting(world_, settings_.step.max_tears_per_frame);
  if (dt_s > 0 && std::isfinite(dt_s)) t_s_ += dt_s;
  return r;
}

void ClothApp::play(const std::vector<touch::TouchFrame>& frames, double t_end_s) {
  while (t_s_ < t_end_s - 1e-9) {
    for (const touch::TouchFrame& f : frames)
      if (f.t_s > last_ingested_t_s_ && f.t_s <= t_s_ + 1e-9) {
        ingest(f);
        last_ingested_t_s_ = f.t_s;
      }
    step();
  }
}

std::vector<std::int32_t> ClothApp::visibleTriangles() const {
  std::vector<std::int32_t> out;
  const ClothModel& m = world_.model;
  out.reserve(m.tris.size());
  for (int t = 0; t < m.triangles(); ++t) {
    if (!world_.state.alive[m.tri_edges[3 * t]] || !world_.state.alive[m.tri_edges[3 * t + 1]] ||
        !world_.state.alive[m.tri_edges[3 * t + 2]])
      continue;
    out.insert(out.end(), {m.tris[3 * t], m.tris[3 * t + 1], m.tris[3 * t + 2]});
  }
  return out;
}

std::vector<FingerView> ClothApp::fingers() const {
  std::vector<FingerView> out;
  for (const Finger& f : fingers_) {
    FingerView v;
    v.uid = f.uid;
    v.p = toFloat(f.p);
    const Anchor* a = findAnchor(world_.anchors, f.anchor);
    v.radius = a ? a->radius : finger_radius_m_;
    v.stuck = a ? a->stuck : 0;
    v.lifting = f.lifting;
    v.pinched = f.pinched;
    out.push_back(v);
  }
  return out;
}

std::vector<PinView> ClothApp::pins() const {
  std::vector<PinView> out;
  for (AnchorId id : pins_)
    if (const Anchor* a = findAnchor(world_.anchors, id)) out.push_back({id, a->p, a->radius});
  return out;
}

}  // namespace sticky::cloth
