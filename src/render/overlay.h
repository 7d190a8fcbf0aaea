// What is drawn over the simulated scene: touches, the capture or control region,
// fingertip targets, cloth meshes and lines of text. All positions in the world
// frame, metres. Keep decor opaque (alpha 1) where a mesh may cover it: MuJoCo draws
// transparent geoms without writing depth, so meshes drawn after would hide them. Plain data: the applications fill it, the renderer draws it.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sticky::render {

using Rgba = std::array<float, 4>;
using Vec3 = std::array<double, 3>;

// A triangle mesh in flat arrays (e.g. a cloth): xyz[3·i..3·i+2] is vertex i,
// tri[3·k..3·k+2] the vertices of triangle k (any winding: drawn two-sided).
// The pointers must stay valid until render() returns.
struct MeshView {
  const float* xyz = nullptr;
  int n_vertices = 0;
  const int* tri = nullptr;
  int n_triangles = 0;
  Rgba front{0.85f, 0.35f, 0.25f, 1.0f};
  Rgba back{0.55f, 0.20f, 0.15f, 1.0f};
  float z_offset = 0;  // drawn this far above its positions (display layering), m
  // Each vertex is drawn this far behind its front side (against its normal), m:
  // where a cloth folds onto itself the two layers face opposite ways, so they are
  // drawn 2 x fold_gap apart instead of z-fighting. Assumes the front faces up
  // where the cloth lies flat (counter-clockwise triangles seen from above).
  float fold_gap = 0.001f;
};

struct Overlay {
  struct Disk {       // a touch: a flat disk on the region plane
    Vec3 center{};
    double radius = 0.01;
    Rgba rgba{0.1f, 0.6f, 1.0f, 1.0f};
    Vec3 normal{0, 0, 1};  // the disk's axis (unit): +z on the thesis's plane
  };
  struct Rect {       // a region: an outline in its plane (z = center[2] by default)
    Vec3 center{};
    double half_x = 0, half_y = 0;
    Rgba rgba{1.0f, 0.85f, 0.1f, 1.0f};
    Vec3 axis_u{1, 0, 0}, axis_v{0, 1, 0};  // unit, world: the half sizes' directions
  };
  struct Marker {     // a target: a small sphere
    Vec3 center{};
    double radius = 0.006;
    Rgba rgba{0.1f, 1.0f, 0.3f, 1.0f};
  };
  std::vector<Disk> touches;
  std::vector<Rect> regions;
  std::vector<Marker> markers;
  std::vector<MeshView> meshes;
  std::string text_left;   // top-left text block (lines separated by \n)
  std::string text_right;  // top-right values block (same number of lines)
};

}  // namespace sticky::render
