// ClothApp: the cloth application. Reads touch frames (keyed on Touch::uid) and mode
// commands, turns touches into sticky fingers, pins and drawn cloths over the capture
// region, and steps the world at a fixed frame time. Exposes what a renderer needs
// (positions, visible triangles, pins, fingers, region) but renders nothing.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "cloth/cloth_mode.h"
#include "cloth/cloth_world.h"
#include "cloth/creation.h"
#include "cloth/cut.h"
#include "cloth/outline.h"
#include "cloth/step.h"
#include "cloth/step_settings.h"
#include "touch/region.h"
#include "touch/touch_frame.h"

namespace sticky::cloth {

// How an overstretched constraint tears.
enum class TearMode : std::uint8_t {
  RemoveConstraints,  // §2.3.5: the constraint is removed (area beside it is lost)
  SplitParticles,     // ch. 4: an end particle splits, both sides keep their triangles
};

struct ClothAppSettings {
  StepSettings step;                  // solver settings; the app steps frame_dt_s per frame
  ClothMaterial material;             // material of drawn cloths
  float particle_spacing_m = 0.025f;  // grid spacing of drawn cloths, m
  int max_grid_side = 96;             // cap on particles per side of a drawn cloth
  float cloth_density_kg_m2 = 0.2f;   // areal density of drawn cloths
  float layer_gap_m = 0.003f;         // a drawn cloth starts this far above cloth under it
  float finger_radius_m = 0.03f;      // sticky finger capture radius (a few particles wide)
  // When a touch reports its contact area (Touch::area, fraction of the pad), use the
  // radius of a disc of that area in the capture region instead (§2.4.1's "more
  // accurate" option), clamped to [0.25, 4] x finger_radius_m. Off: the thesis's
  // adjustable fixed radius.
  bool radius_from_touch_area = false;
  // Thesis ch. 4: "stick particles based on exact touch contact areas instead of
  // assuming circular finger area contacts". When a touch reports its contact ellipse
  // (TUIO 2Dblb width, height, angle), a finger holds exactly the particles inside
  // that ellipse mapped into the capture region, and re-selects them whenever the
  // blob changes. Touches without one keep the disc. Off: the thesis's disc.
  bool stick_by_contact_ellipse = false;
  float pin_radius_m = 0.015f;        // pin capture radius
  TearMode tear_mode = TearMode::RemoveConstraints;  // the thesis's tearing by default
  // Smooth mode: friction of a non-sticky finger on the cloth (fraction of the
  // relative tangential motion removed, [0, 1]); its radius is the finger radius.
  float smooth_friction = 0.9f;
  // Stitch mode: cloth edges within this distance of the swipe are sewn, m.
  float stitch_reach_m = 0.03f;
  // Two or more fingers over cloth closer than this (xy, m) pinch-lift (§2.2.3); the
  // group holds until they part past pinch_release_factor times it.
  float pinch_distance_m = 0.05f;
  float pinch_release_factor = 1.5f;
  double tap_max_s = 0.35;            // a tap: down for at most this long...
  double tap_max_move_pad = 0.02;     // ...and moving at most this far, pad units
  double pad_aspect = 4.0 / 3.0;      // pad width / height (iPad landscape)
  touch::Region region;               // initial capture region (clamped to the pad aspect)
  CreationSettings creation;
  // Thesis ch. 4: a closed stroke of any outline becomes a cloth of that shape
  // (simplified, refused if open or self-crossing, meshed by CGAL at
  // particle_spacing_m). Off: the thesis's rectangle of the stroke's box.
  bool create_outline = false;
  OutlineSettings outline;
};

// A sticky finger as a renderer sees it.
struct FingerView {
  std::int64_t uid = 0;
  std::array<float, 3> p{0, 0, 0};  // world, m
  float radius = 0;                 // m
  int stuck = 0;                    // particles held
  bool lifting = false;             // pad-y moves it along +z (hot-key or pinch)
  bool pinched = false;             // in a pinch-lift group
};

struct PinView {
  AnchorId id;
  std::array<float, 3> p{0, 0, 0};
  float radius = 0;
};

class ClothApp {
 public:
  explicit ClothApp(const ClothAppSettings& settings = {});

  // ---- scene setup ----
  ClothId addCloth(const GridDef& def);
  void addCollider(const Collider& c);

  // ---- mode commands ----
  void setMode(ClothMode mode);  // releases held fingers and cancels a stroke
  ClothMode mode() const { return mode_; }
  void setLiftHotkey(bool on) { lift_hotkey_ = on; }
  void setStickToTopOnly(bool on) { top_only_ = on; }
  // Particle-particle repulsion at this thickness, m (StepSettings::repulsion_m); 0 = off.
  void setRepulsion(float thickness_m) { settings_.step.repulsion_m = thickness_m > 0 ? thickness_m : 0.0f; }
  float repulsion() const { return settings_.step.repulsion_m; }
  // Multiplies every constraint's tear ratio by f, now and for constraints made later
  // (new cloths, stitches), applied at the end of each step(); tearScale() is the
  // product of the factors so far (1 at the start: the materials' ratios).
  void scaleTearRatios(double f);
  double tearScale() const { return tear_scale_; }
  bool liftHotkey() const { return lift_hotkey_; }
  bool stickToTopOnly() const { return top_only_; }
  float fingerRadius() const { return finger_radius_m_; }
  void setTearMode(TearMode m) { tear_mode_ = m; }
  void setContactEllipse(bool on) { ellipse_ = on; }
  void setCreateOutline(bool on) { outline_ = on; }
  bool createOutline() const { return outline_; }
  bool contactEllipse() const { return ellipse_; }
  TearMode tearMode() const { return tear_mode_; }
  void setFingerRadius(float radius_m);
  // Capture region (§2.2.5). The aspect b/a follows the pad's unless overridden.
  // Its axes set the touch plane (touch/region.h): world x, y by default (the thesis's
  // floor plane); any orthonormal pair tilts it (ch. 4: a plane that follows the
  // camera). On a tilted plane fingers drag particles within it, lift along its
  // normal, and capture the particles whose offset within the plane is inside their
  // radius; Smooth mode's fingers still press along world -z (a floor tool).
  void setRegion(const touch::Region& r);
  // Moves the centre by dx along the region's u axis and dy along its v axis (world x
  // and y on the thesis's plane).
  void moveRegion(double dx_m, double dy_m);
  void scaleRegion(double factor);
  void setAspectOverride(std::optional<double> half_y_over_half_x);
  const touch::Region& region() const { return region_; }

  // ---- input and stepping ----
  // Applies one touch frame: lift-offs, moves, touch-downs (in that order).
  void ingest(const touch::TouchFrame& frame);
  // One frame of settings.step.frame_dt_s (or of dt_s: a spike, a pause).
  StepReport step();
  StepReport stepDt(double dt_s);
  // Plays frames at the fixed frame rate until t_end_s: before the step at time t,
  // every frame with t_s <= t not yet played (t_s later than the last frame played
  // by any call) is ingested. Frames must be in time order.
  void play(const std::vector<touch::TouchFrame>& frames, double t_end_s);
  double time() const { return t_s_; }

  // ---- outputs ----
  const ClothWorld& world() const { return world_; }
  ClothWorld& world() { return world_; }
  const std::vector<float>& positions() const { return world_.state.x; }  // (3n) world, m
  std::vector<std::int32_t> visibleTriangles() const;  // (3t') triangles with no torn edge
  std::vector<FingerView> fingers() const;
  std::vector<PinView> pins() const;
  const StrokeRect& lastCreation() const { return last_creation_; }
  ClothId lastCreated() const { return last_created_; }
  // The last cut or stitch swipe's outcome (ok, or the reason it was refused).
  const EditReport& lastEdit() const { return last_edit_; }
  int editsRefused() const { return edits_refused_; }
  const ClothAppSettings& settings() const { return settings_; }

 private:
  struct Finger {
    std::int64_t uid = 0;
    AnchorId anchor;
    std::array<double, 3> p{0, 0, 0};     // world, m
    std::array<double, 3> p_stepped{0, 0, 0};  // p when the last frame was stepped (Smooth)
    std::array<double, 2> pad_start{0, 0}, pad_last{0, 0};
    double t_down_s = 0;
    double max_move_pad = 0;
    bool lifting = false, pinched = false;
    std::array<double, 3> blob{0, 0, 0};  // contact ellipse last used: width, height, angle (pad)
  };
  // The touch's contact ellipse in the capture region's plane; false if it has none.
  bool contactShape(const touch::Touch& t, ContactShape& shape, float& radius_m) const;
  void touchDown(const touch::Touch& t, double t_s);
  void touchMove(Finger& f, const touch::Touch& t);
  void liftOff(Finger& f, double t_s);
  void updatePinch();
  void finishStroke(bool valid);
  void finishSwipe(bool valid);
  void updatePushers(double dt_s);
  void applyAspect();
  CaptureFrame captureFrame() const;  // the region's plane as anchors capture in it

  ClothAppSettings settings_;
  ClothWorld world_;
  touch::Region region_;
  std::optional<double> aspect_override_;
  ClothMode mode_ = ClothMode::Manipulate;
  bool lift_hotkey_ = false;
  bool top_only_ = false;
  TearMode tear_mode_;
  bool ellipse_;
  bool outline_;
  void finishOutline();
  // A created rectangle of wx x wy metres: its grid at the settings' spacing (at least
  // 2 x 2, at most max_grid_side a side), then its mass and material, added to the world
  // (last_created_; last_creation_ says why when it cannot be built).
  GridDef rectangleGrid(double wx, double wy) const;
  void addCreatedRectangle(GridDef def, double wx, double wy);
  void finishRectangleInPlane();  // creation on a tilted touch plane
  int pushers_ = 0;  // smoothing fingers' pushers at the end of world_.colliders (last frame)
  EditReport last_edit_;
  int edits_refused_ = 0;
  float finger_radius_m_;
  double tear_scale_ = 1.0;   // scaleTearRatios' product
  size_t tear_scaled_ = 0;    // constraints it has been applied to (the rest are newer)
  std::vector<Finger> fingers_;
  std::vector<AnchorId> pins_;
  std::vector<std::array<double, 2>> stroke_;
  std::int64_t stroke_uid_ = -1;
  bool stroke_valid_ = false;
  StrokeRect last_creation_;
  ClothId last_created_;
  double t_s_ = 0;
  double last_ingested_t_s_ = -1e300;
};

}  // namespace sticky::cloth
