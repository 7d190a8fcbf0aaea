#include "render/scene_renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace sticky::render {

namespace {

// Column-major 4x4 matrices, as OpenGL takes them.
using Mat4 = std::array<double, 16>;

// Perspective frustum of an mjvGLCamera for a viewport of this aspect (w / h):
// vertical extent [bottom, top] at the near plane, horizontal extent centred on
// frustum_center with half-width aspect·(top − bottom)/2, as MuJoCo draws it.
Mat4 frustumMatrix(const mjvGLCamera& c, double aspect) {
  const double half_w = 0.5 * aspect * (c.frustum_top - c.frustum_bottom);
  const double l = c.frustum_center - half_w, r = c.frustum_center + half_w;
  const double b = c.frustum_bottom, t = c.frustum_top, n = c.frustum_near, f = c.frustum_far;
  Mat4 m{};
  m[0] = 2 * n / (r - l);
  m[5] = 2 * n / (t - b);
  m[8] = (r + l) / (r - l);
  m[9] = (t + b) / (t - b);
  m[10] = -(f + n) / (f - n);
  m[11] = -1;
  m[14] = -2 * f * n / (f - n);
  return m;
}

// World -> eye transform of a camera at pos looking along forward with up.
Mat4 lookAtMatrix(const mjvGLCamera& c) {
  const double fw[3] = {c.forward[0], c.forward[1], c.forward[2]};
  const double up0[3] = {c.up[0], c.up[1], c.up[2]};
  double s[3] = {fw[1] * up0[2] - fw[2] * up0[1], fw[2] * up0[0] - fw[0] * up0[2],
                 fw[0] * up0[1] - fw[1] * up0[0]};
  const double sn = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  for (double& x : s) x /= sn > 0 ? sn : 1;
  const double u[3] = {s[1] * fw[2] - s[2] * fw[1], s[2] * fw[0] - s[0] * fw[2],
                       s[0] * fw[1] - s[1] * fw[0]};
  Mat4 m{};
  for (int i = 0; i < 3; ++i) {
    m[4 * i + 0] = s[i];
    m[4 * i + 1] = u[i];
    m[4 * i + 2] = -fw[i];
  }
  m[12] = -(s[0] * c.pos[0] + s[1] * c.pos[1] + s[2] * c.pos[2]);
  m[13] = -(u[0] * c.pos[0] + u[1] * c.pos[1] + u[2] * c.pos[2]);
  m[14] = (fw[0] * c.pos[0] + fw[1] * c.pos[1] + fw[2] * c.pos[2]);
  m[15] = 1;
  return m;
}

void mul(const Mat4& a, const double v[4], double out[4]) {
  for (int r = 0; r < 4; ++r)
    out[r] = a[r] * v[0] + a[4 + r] * v[1] + a[8 + r] * v[2] + a[12 + r] * v[3];
}

}  // namespace

SceneRenderer::SceneRenderer(const mjModel* m, const RendererSettings& s) : model_(m), settings_(s) {
  if (s.width < 16 || s.height < 16 || s.width > 8192 || s.height > 8192)
    throw std::invalid_argument("frame size must be within 16..8192 pixels");
  // MuJoCo sizes its offscreen buffer from the model's vis.global.offwidth/offheight
  // when it makes the context, and reads nothing else there that a frame size
  // changes. A shallow copy of the model's struct (the arrays stay the model's,
  // read only) carries our frame size into mjr_makeContext; the model itself, which
  // a running simulation may share, is never written.
  mjModel sized = *m;
  sized.vis.global.offwidth = std::max(m->vis.global.offwidth, s.width);
  sized.vis.global.offheight = std::max(m->vis.global.offheight, s.height);
  if (!s.multisample) sized.vis.quality.offsamples = 0;
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &scene_, s.max_geoms);
  // Text scales with the frame: MuJoCo's 150% font at 720 rows, the nearest of its
  // font scales (50..300%) elsewhere, so a 640x360 video is not half text.
  const int font = std::clamp(50 * static_cast<int>(std::floor(3.0 * s.height / 720.0 + 0.25)), 50, 300);
  mjr_makeContext(&sized, &context_, font);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("MuJoCo: no offscreen framebuffer in this GL context");
  scene_.flags[mjRND_SHADOW] = s.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = s.reflections ? 1 : 0;
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::setCamera(const CameraDef& c) {
  camera_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = c.lookat[i];
  camera_.distance = c.distance;
  camera_.azimuth = c.azimuth_deg;
  camera_.elevation = c.elevation_deg;
}

void SceneRenderer::addDecor(const Overlay& ov) {
  auto next = [this]() -> mjvGeom* {
    if (scene_.ngeom >= scene_.maxgeom) return nullptr;
    return &scene_.geoms[scene_.ngeom++];
  };
  const mjtNum eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (const auto& d : ov.touches) {
    mjvGeom* g = next();
    if (!g) return;
    const mjtNum size[3] = {d.radius, d.radius, 0.0015};
    if (d.normal[0] == 0 && d.normal[1] == 0 && d.normal[2] == 1) {
      const mjtNum pos[3] = {d.center[0], d.center[1], d.center[2] + 0.002};
      mjv_initGeom(g, mjGEOM_CYLINDER, size, pos, eye, d.rgba.data());
    } else {  // a disk on a tilted plane: its axis along the normal, 2 mm out along it
      const mjtNum pos[3] = {d.center[0] + 0.002 * d.normal[0], d.center[1] + 0.002 * d.normal[1],
                             d.center[2] + 0.002 * d.normal[2]};
      mjtNum quat[4], mat[9];
      const mjtNum z[3] = {d.normal[0], d.normal[1], d.normal[2]};
      mju_quatZ2Vec(quat, z);
      mju_quat2Mat(mat, quat);
      mjv_initGeom(g, mjGEOM_CYLINDER, size, pos, mat, d.rgba.data());
    }
    g->category = mjCAT_DECOR;
  }
  for (const auto& r : ov.regions) {
    if (r.axis_u != Vec3{1, 0, 0} || r.axis_v != Vec3{0, 1, 0}) {  // a tilted region
      const Vec3 n{r.axis_u[1] * r.axis_v[2] - r.axis_u[2] * r.axis_v[1], r.axis_u[2] * r.axis_v[0] - r.axis_u[0] * r.axis_v[2],
                   r.axis_u[0] * r.axis_v[1] - r.axis_u[1] * r.axis_v[0]};
      const double sx[5] = {-1, 1, 1, -1, -1}, sy[5] = {-1, -1, 1, 1, -1};
      mjtNum pts[5][3];
      for (int k = 0; k < 5; ++k)
        for (int i = 0; i < 3; ++i)
          pts[k][i] = r.center[static_cast<size_t>(i)] + sx[k] * r.half_x * r.axis_u[static_cast<size_t>(i)] +
                      sy[k] * r.half_y * r.axis_v[static_cast<size_t>(i)] + 0.002 * n[static_cast<size_t>(i)];
      for (int k = 0; k < 4; ++k) {
        mjvGeom* g = next();
        if (!g) return;
        mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, r.rgba.data());
        mjv_makeConnector(g, mjGEOM_CAPSULE, 0.003, pts[k][0], pts[k][1], pts[k][2], pts[k + 1][0], pts[k + 1][1],
                          pts[k + 1][2]);
        g->category = mjCAT_DECOR;
      }
      continue;
    }
    const double x0 = r.center[0] - r.half_x, x1 = r.center[0] + r.half_x;
    const double y0 = r.center[1] - r.half_y, y1 = r.center[1] + r.half_y;
    const double z = r.center[2] + 0.002;
    const double pts[5][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
    for (int k = 0; k < 4; ++k) {
      mjvGeom* g = next();
      if (!g) return;
      mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, r.rgba.data());
      mjv_makeConnector(g, mjGEOM_CAPSULE, 0.003, pts[k][0], pts[k][1], z, pts[k + 1][0],
                        pts[k + 1][1], z);
      g->category = mjCAT_DECOR;
    }
  }
  for (const auto& mk : ov.markers) {
    mjvGeom* g = next();
    if (!g) return;
    const mjtNum size[3] = {mk.radius, mk.radius, mk.radius};
    const mjtNum pos[3] = {mk.center[0], mk.center[1], mk.center[2]};
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, eye, mk.rgba.data());
    g->category = mjCAT_DECOR;
  }
}

void SceneRenderer::drawMeshes(const Overlay& ov) {
  if (ov.meshes.empty()) return;
  const double aspect = static_cast<double>(settings_.width) / settings_.height;
  const Mat4 proj = frustumMatrix(gl_camera_, aspect);
  const Mat4 view = lookAtMatrix(gl_camera_);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glViewport(0, 0, settings_.width, settings_.height);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadMatrixd(proj.data());
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  // A headlight-like directional light, in eye coordinates (set before the view).
  const float light_dir[4] = {0.3f, 0.6f, 1.0f, 0.0f};
  const float white[4] = {0.85f, 0.85f, 0.85f, 1.0f};
  const float ambient[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  for (int i = 0; i < 8; ++i) glDisable(GL_LIGHT0 + i);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLoadMatrixd(view.data());
  // MuJoCo leaves colour-material tracking on: it would override glMaterial.
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  for (const MeshView& mv : ov.meshes) {
    if (!mv.xyz || !mv.tri || mv.n_vertices <= 0 || mv.n_triangles <= 0) continue;
    // Area-weighted vertex normals (unnormalised; GL_NORMALIZE scales them).
    normals_.assign(static_cast<size_t>(mv.n_vertices) * 3, 0.0f);
    for (int k = 0; k < mv.n_triangles; ++k) {
      const int* t = mv.tri + 3 * k;
      if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= mv.n_vertices || t[1] >= mv.n_vertices ||
          t[2] >= mv.n_vertices)
        continue;
      const float* a = mv.xyz + 3 * t[0];
      const float* b = mv.xyz + 3 * t[1];
      const float* c = mv.xyz + 3 * t[2];
      const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const float n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                          e1[0] * e2[1] - e1[1] * e2[0]};
      for (int j = 0; j < 3; ++j)
        for (int q = 0; q < 3; ++q) normals_[3 * static_cast<size_t>(t[j]) + q] += n[q];
    }
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mv.front.data());
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, mv.back.data());
    glPushMatrix();
    glTranslatef(0, 0, mv.z_offset);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < mv.n_triangles; ++k) {
      const int* t = mv.tri + 3 * k;
      if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= mv.n_vertices || t[1] >= mv.n_vertices ||
          t[2] >= mv.n_vertices)
        continue;
      for (int j = 0; j < 3; ++j) {
        const float* n = &normals_[3 * static_cast<size_t>(t[j])];
        const float* p = mv.xyz + 3 * t[j];
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const float s = len > 0 ? mv.fold_gap / len : 0.0f;
        glNormal3fv(n);
        glVertex3f(p[0] - s * n[0], p[1] - s * n[1], p[2] - s * n[2]);
      }
    }
    glEnd();
    glPopMatrix();
  }
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glPopAttrib();
}

void SceneRenderer::render(const mjData* d, const Overlay& ov) {
  mjv_updateScene(model_, const_cast<mjData*>(d), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  addDecor(ov);
  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  gl_camera_ = mjv_averageCamera(&scene_.camera[0], &scene_.camera[1]);
  drawMeshes(ov);
  drawText(ov, viewport);
}

namespace {
std::vector<std::string> splitLines(const std::string& s) {
  std::vector<std::string> out;
  if (s.empty()) return out;
  size_t a = 0;
  for (size_t b; (b = s.find('\n', a)) != std::string::npos; a = b + 1) out.push_back(s.substr(a, b - a));
  out.push_back(s.substr(a));
  return out;
}
std::string joinLines(const std::vector<std::string>& lines, size_t from, size_t to) {
  std::string out;
  for (size_t i = from; i < to; ++i) out += (i > from ? "\n" : "") + (i < lines.size() ? lines[i] : std::string());
  return out;
}
}  // namespace

int SceneRenderer::textWidth(const std::string& s) const {
  int w = 0;
  for (unsigned char c : s) w += c < 127 ? context_.charWidth[c] : context_.charWidth[static_cast<int>('?')];
  return w;
}

// mjr_overlay puts lines about 1.28 charHeight apart (23 px at 18, measured) in a box
// with a margin.
int SceneRenderer::textPitch() const { return std::max(1, (context_.charHeight * 13 + 9) / 10); }

size_t SceneRenderer::textRows() const { return static_cast<size_t>(std::max(1, settings_.height / textPitch() - 1)); }

// A column's box: its widest name and value, the box's margins and the gap to the next.
int SceneRenderer::columnWidth(const std::vector<std::pair<std::string, std::string>>& lines, size_t from,
                               size_t to) const {
  int w_left = 0, w_right = 0;
  for (size_t i = from; i < to && i < lines.size(); ++i) {
    w_left = std::max(w_left, textWidth(lines[i].first));
    w_right = std::max(w_right, textWidth(lines[i].second));
  }
  return w_left + w_right + 4 * textWidth(" ") + textPitch();
}

std::vector<size_t> SceneRenderer::textPages(const std::vector<std::pair<std::string, std::string>>& lines,
                                             size_t reserve) const {
  const size_t rows = std::max<size_t>(1, textRows() > reserve ? textRows() - reserve : 1);
  std::vector<size_t> starts{0};
  int x = 0;
  for (size_t from = 0; from < lines.size(); from += rows) {
    const int w = columnWidth(lines, from, std::min(lines.size(), from + rows));
    if (x > 0 && x + w > settings_.width) starts.push_back(from), x = 0;  // a new page
    x += w;
  }
  return starts;
}

void SceneRenderer::drawText(const Overlay& ov, const mjrRect& viewport) {
  if (ov.text_left.empty() && ov.text_right.empty()) return;
  const std::vector<std::string> left = splitLines(ov.text_left), right = splitLines(ov.text_right);
  const size_t n = std::max(left.size(), right.size()), rows = textRows();
  if (n <= rows) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, ov.text_left.c_str(),
                ov.text_right.empty() ? nullptr : ov.text_right.c_str(), &context_);
    return;
  }
  // More lines than a column holds: the rest in columns to the right, so a block
  // longer than the frame is high is never cut off at the bottom (textPages tells a
  // caller how to page a block wider than the frame).
  std::vector<std::pair<std::string, std::string>> lines(n);
  for (size_t i = 0; i < n; ++i) lines[i] = {i < left.size() ? left[i] : "", i < right.size() ? right[i] : ""};
  int x = viewport.left;
  for (size_t from = 0; from < n && x < viewport.left + viewport.width; from += rows) {
    const size_t to = std::min(n, from + rows);
    const mjrRect column{x, viewport.bottom, viewport.left + viewport.width - x, viewport.height};
    const std::string l = joinLines(left, from, to), r = joinLines(right, from, to);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, column, l.c_str(), right.empty() ? nullptr : r.c_str(), &context_);
    x += columnWidth(lines, from, to);
  }
}

void SceneRenderer::readRgb(std::vector<std::uint8_t>& rgb) const {
  const size_t row = static_cast<size_t>(settings_.width) * 3;
  rgb.resize(row * static_cast<size_t>(settings_.height));
  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  mjr_readPixels(rgb.data(), nullptr, viewport, &context_);
  // OpenGL rows run bottom-up; flip in place so the top row comes first.
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < settings_.height / 2; ++y) {
    std::uint8_t* a = rgb.data() + row * static_cast<size_t>(y);
    std::uint8_t* b = rgb.data() + row * static_cast<size_t>(settings_.height - 1 - y);
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

bool SceneRenderer::project(const Vec3& p, double& x_px, double& y_px) const {
  const double aspect = static_cast<double>(settings_.width) / settings_.height;
  const Mat4 proj = frustumMatrix(gl_camera_, aspect);
  const Mat4 view = lookAtMatrix(gl_camera_);
  const double w[4] = {p[0], p[1], p[2], 1.0};
  double e[4], c[4];
  mul(view, w, e);
  mul(proj, e, c);
  if (c[3] <= 0) return false;
  x_px = (c[0] / c[3] * 0.5 + 0.5) * settings_.width;
  y_px = (0.5 - c[1] / c[3] * 0.5) * settings_.height;
  return true;
}

}  // namespace sticky::render
