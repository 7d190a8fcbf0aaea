// Test context for the cloth: one-line scenes and scripted touches, so that a test
// reads like its scenario, and the tolerance policy: every tolerance is named here
// with its reason.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "cloth/cloth_app.h"
#include "cloth/cloth_world.h"
#include "cloth/measures.h"
#include "cloth/step.h"
#include "touch/region.h"
#include "touch/track.h"

namespace clothtest {

using namespace sticky::cloth;
namespace touch = sticky::touch;

// ---- tolerances ----
// float32 positions of order 1 m carry ~6e-8 m of rounding per operation; a few
// hundred steps of Verlet accumulate well under this.
constexpr double kFloatPathM = 2e-5;
// One projection of a constraint of length ~1 m in float32: residual rounding.
constexpr double kFloatOneOpM = 1e-6;
// Task tests drag cloth with fingers whose stuck patches are a few particles wide:
// geometry measured on the whole cloth is good to about one grid spacing.
constexpr double kSpacingM = 0.025;

// A flat cloth on the floor, centred at (cx, cy), size wx by wy, grid spacing
// kSpacingM (so (wx / spacing + 1) particles per row).
inline GridDef flatCloth(double cx, double cy, double wx, double wy, double spacing = kSpacingM) {
  GridDef d;
  d.cols = static_cast<int>(std::lround(wx / spacing)) + 1;
  d.rows = static_cast<int>(std::lround(wy / spacing)) + 1;
  d.origin = {static_cast<float>(cx - wx / 2), static_cast<float>(cy - wy / 2), 0.002f};
  d.edge_u = {static_cast<float>(wx), 0, 0};
  d.edge_v = {0, static_cast<float>(wy), 0};
  d.mass_kg = static_cast<float>(0.2 * wx * wy);
  return d;
}

// Builds a world of explicit particles and stretch constraints (rest given or, if
// negative, the initial distance). Particles are free (inverse mass 1).
struct Link {
  int i, j;
  float rest;
};
inline ClothWorld customWorld(const std::vector<std::array<float, 3>>& p, const std::vector<Link>& links) {
  ClothWorld w;
  ClothModel& m = w.model;
  ClothState& s = w.state;
  for (const auto& q : p) {
    m.inv_mass.push_back(1.0f);
    m.movable.push_back(1.0f);
    m.cloth_of.push_back(0);
    m.layer_of.push_back(0);
    s.x.insert(s.x.end(), q.begin(), q.end());
    s.x_prev.insert(s.x_prev.end(), q.begin(), q.end());
    s.w.push_back(1.0f);
    s.n_stuck.push_back(0);
  }
  for (const Link& l : links) {
    float rest = l.rest;
    if (rest < 0)
      rest = std::sqrt((p[l.j][0] - p[l.i][0]) * (p[l.j][0] - p[l.i][0]) +
                       (p[l.j][1] - p[l.i][1]) * (p[l.j][1] - p[l.i][1]) +
                       (p[l.j][2] - p[l.i][2]) * (p[l.j][2] - p[l.i][2]));
    m.ci.push_back(l.i);
    m.cj.push_back(l.j);
    m.rest.push_back(rest);
    m.type.push_back(0);
    m.stiffness.push_back(1.0f);
    m.tear_ratio.push_back(2.0f);
    m.span_a.push_back(-1);
    m.span_b.push_back(-1);
    s.alive.push_back(1);
    s.k_live.push_back(1.0f);
  }
  ClothInfo info;
  info.n_particles = static_cast<int>(p.size());
  info.n_constraints = static_cast<int>(links.size());
  w.cloths.push_back(info);
  w.next_layer = 1;
  ensureAnchorScratch(w.anchors, m.particles());
  w.tear_scratch.reserve(links.size());
  return w;
}

inline std::array<float, 3> pos(const ClothWorld& w, int i) {
  return {w.state.x[3 * i], w.state.x[3 * i + 1], w.state.x[3 * i + 2]};
}
inline double dist(const std::array<float, 3>& a, const std::array<float, 3>& b) {
  return std::sqrt((double(a[0]) - b[0]) * (double(a[0]) - b[0]) + (double(a[1]) - b[1]) * (double(a[1]) - b[1]) +
                   (double(a[2]) - b[2]) * (double(a[2]) - b[2]));
}

// Scripted touches in world coordinates of the app's capture region.
class Script {
 public:
  explicit Script(const ClothApp& app) : region_(app.region()) {}
  // A finger through world points (t_s, x, y) in the region plane; returns its index.
  int finger(const std::vector<std::array<double, 3>>& keys) {
    touch::TrackTouch tt;
    tt.id = static_cast<int>(def_.touches.size()) + 1;
    for (const auto& k : keys) {
      const auto uv = touch::worldToPad(region_, k[1], k[2]);
      tt.keys.push_back({k[0], uv[0], uv[1]});
    }
    def_.touches.push_back(tt);
    return tt.id;
  }
  std::vector<touch::TouchFrame> frames() const { return touch::sampleTrack(def_); }
  double end() const { return touch::trackEnd(def_); }

 private:
  touch::Region region_;
  touch::TrackDef def_;
};

// Indices of the particles of a cloth satisfying pred(x, y, z).
template <class Pred>
std::vector<int> particlesWhere(const ClothWorld& w, ClothId id, Pred pred) {
  std::vector<int> out;
  const ClothInfo& ci = w.cloths[id.index];
  for (int i = ci.first_particle; i < ci.first_particle + ci.n_particles; ++i)
    if (pred(w.state.x[3 * i], w.state.x[3 * i + 1], w.state.x[3 * i + 2])) out.push_back(i);
  return out;
}

}  // namespace clothtest
