// Rendering: MuJoCo's renderer in an OSMesa context, our meshes and decor in the
// same camera, and real MP4 files checked with ffprobe.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>

#include "mj/mj.h"
#include "render/offscreen_context.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "touch/region.h"

using namespace sticky::render;

namespace {

const char* kScene = R"(<mujoco>
  <visual><global offwidth="64" offheight="64"/></visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom type="plane" size="2 2 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom name="ball" type="sphere" pos="0.3 0.2 0.1" size="0.1" rgba="1 0 0 1"/>
  </worldbody>
</mujoco>)";

// Fixture: one GL context and model for the whole test program.
struct Scene {
  Scene() : gl(64, 64) {
    // From memory: a file in the working directory was shared by the test cases that
    // ctest runs in parallel, and one's remove could come before another's load.
    m = sticky::mj::loadModelFromString(kScene).release();
    d = mj_makeData(m);
    mj_forward(m, d);
  }
  ~Scene() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  OffscreenContext gl;
  mjModel* m = nullptr;
  mjData* d = nullptr;
};

Scene& scene() {
  static Scene s;
  return s;
}

CameraDef topCamera() {
  CameraDef c;
  c.lookat = {0, 0, 0};
  c.distance = 2.5;
  c.azimuth_deg = 90;
  c.elevation_deg = -60;
  return c;
}

RendererSettings size(int w, int h, bool shadows) {
  RendererSettings rs;
  rs.width = w;
  rs.height = h;
  rs.shadows = shadows;
  return rs;
}

struct Pixel { int r, g, b; };
Pixel at(const std::vector<std::uint8_t>& rgb, int w, double x, double y) {
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

}  // namespace

TEST_CASE("render: project() lands on MuJoCo's own drawing of a sphere", "[render]") {
  Scene& s = scene();
  const RendererSettings rs = size(320, 240, false);
  SceneRenderer r(s.m, rs);
  r.setCamera(topCamera());
  r.render(s.d, {});
  std::vector<std::uint8_t> rgb;
  r.readRgb(rgb);
  // Centroid of the clearly red pixels.
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < rs.height; ++y)
    for (int x = 0; x < rs.width; ++x) {
      const Pixel p = at(rgb, rs.width, x, y);
      if (p.r > 120 && p.g < 60 && p.b < 60) sx += x, sy += y, ++n;
    }
  REQUIRE(n > 50);
  double px = 0, py = 0;
  REQUIRE(r.project({0.3, 0.2, 0.1}, px, py));
  // A sphere's silhouette centroid is within a pixel or two of its projected centre.
  CHECK(sx / n == Approx(px).margin(2.0));
  CHECK(sy / n == Approx(py).margin(2.0));
  // Drawn at 320x240 from a model whose offscreen buffer is 64x64: the renderer sized
  // its own buffer and left the model as it was (a stepping simulation may share it).
  CHECK(s.m->vis.global.offwidth == 64);
  CHECK(s.m->vis.global.offheight == 64);
}

TEST_CASE("render: multisampling off changes only the edges", "[render]") {
  Scene& s = scene();
  RendererSettings rs = size(320, 240, false);
  std::vector<std::uint8_t> with, without;
  {
    SceneRenderer r(s.m, rs);
    r.setCamera(topCamera());
    r.render(s.d, {});
    r.readRgb(with);
  }
  rs.multisample = false;
  {
    SceneRenderer r(s.m, rs);
    r.setCamera(topCamera());
    r.render(s.d, {});
    r.readRgb(without);
  }
  REQUIRE(with.size() == without.size());
  // Pixels that differ: some (the sphere's and the plane's silhouettes lose their
  // blend), but few (the inside of every surface is the same colour).
  int differ = 0;
  for (size_t i = 0; i < with.size(); i += 3)
    if (std::abs(with[i] - without[i]) + std::abs(with[i + 1] - without[i + 1]) + std::abs(with[i + 2] - without[i + 2]) > 30)
      ++differ;
  INFO(differ << " of " << with.size() / 3 << " pixels differ");
  CHECK(differ > 20);
  CHECK(differ < static_cast<int>(with.size() / 3 / 20));
}

TEST_CASE("render: a text block taller than the frame goes on in columns, and pages when wider", "[render]") {
  Scene& s = scene();
  const RendererSettings rs = size(640, 360, false);
  SceneRenderer r(s.m, rs);
  r.setCamera(topCamera());
  std::vector<std::pair<std::string, std::string>> lines;
  Overlay ov;
  for (int i = 0; i < 40; ++i) {
    lines.emplace_back("key " + std::to_string(i), "does thing number " + std::to_string(i));
    ov.text_left += (i ? "\n" : "") + lines.back().first;
    ov.text_right += (i ? "\n" : "") + lines.back().second;
  }
  std::vector<std::uint8_t> bare, text;
  r.render(s.d, {});
  r.readRgb(bare);
  r.render(s.d, ov);
  r.readRgb(text);
  const auto changed = [&](int x0, int x1, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const size_t i = (static_cast<size_t>(y) * 640 + static_cast<size_t>(x)) * 3;
        n += std::abs(bare[i] - text[i]) + std::abs(bare[i + 1] - text[i + 1]) + std::abs(bare[i + 2] - text[i + 2]) > 30;
      }
    return n;
  };
  const size_t rows = r.textRows();
  CHECK(rows >= 8);
  CHECK(rows < 40);
  CHECK(changed(0, 640, 352, 360) == 0);    // nothing drawn in the bottom rows: not cut off there
  CHECK(changed(300, 400, 0, 100) > 200);   // a second column
  // Pages: the 40 lines need more columns than 640 px hold; 5 lines are one page.
  const std::vector<size_t> pages = r.textPages(lines, 1);
  REQUIRE(pages.size() >= 2);
  CHECK(pages[0] == 0);
  for (size_t p = 1; p < pages.size(); ++p) {
    CHECK(pages[p] > pages[p - 1]);
    CHECK((pages[p] - pages[p - 1]) % (rows - 1) == 0);  // whole columns of rows - 1 lines
  }
  CHECK(pages.back() < lines.size());
  lines.resize(5);
  CHECK(r.textPages(lines) == std::vector<size_t>{0});
}

TEST_CASE("render: meshes are drawn two-sided in the same camera, depth-tested", "[render]") {
  Scene& s = scene();
  const RendererSettings rs = size(320, 240, false);
  SceneRenderer r(s.m, rs);
  r.setCamera(topCamera());
  // A green square at z = 0.05 around (-0.3, -0.2), seen from above; and the same
  // square seen from below (reversed winding) must look the same colour family.
  const float xyz[] = {-0.4f, -0.3f, 0.05f, -0.2f, -0.3f, 0.05f, -0.2f, -0.1f, 0.05f, -0.4f, -0.1f, 0.05f,
                       // a square hidden inside the red ball
                       0.28f, 0.18f, 0.1f, 0.32f, 0.18f, 0.1f, 0.32f, 0.22f, 0.1f, 0.28f, 0.22f, 0.1f};
  const int tri[] = {0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6};
  Overlay ov;
  MeshView mv;
  mv.xyz = xyz;
  mv.n_vertices = 8;
  mv.tri = tri;
  mv.n_triangles = 4;
  mv.front = {0.1f, 0.9f, 0.1f, 1};
  mv.back = {0.1f, 0.9f, 0.1f, 1};
  ov.meshes.push_back(mv);
  r.render(s.d, ov);
  std::vector<std::uint8_t> rgb;
  r.readRgb(rgb);
  double px = 0, py = 0;
  REQUIRE(r.project({-0.3, -0.2, 0.05}, px, py));
  const Pixel g = at(rgb, rs.width, px, py);
  CHECK(g.g > 100);
  CHECK(g.g > 2 * g.r);
  REQUIRE(r.project({0.3, 0.2, 0.2}, px, py));  // top of the ball: the hidden square stays hidden
  const Pixel red = at(rgb, rs.width, px, py);
  CHECK(red.r > 2 * red.g);
}

TEST_CASE("render: a camera's view plane (touch::viewPlaneAxes) is the screen: its rectangle projects square-on, centred",
          "[render][touch_plane]") {
  // The touch plane that follows the camera (scene touch_plane: camera) is built from
  // MuJoCo's free-camera angles by our own formula; this checks it against MuJoCo's
  // projection: a rectangle on it must come out axis-aligned and centred, u to the
  // right, v up.
  Scene& s = scene();
  const RendererSettings rs = size(320, 240, false);
  SceneRenderer r(s.m, rs);
  for (const auto& [az, el] : std::vector<std::pair<double, double>>{{0, -60}, {35, -20}, {120, -75}, {90, -90}}) {
    INFO("azimuth " << az << ", elevation " << el);
    CameraDef c;
    c.lookat = {0.1, -0.2, 0.15};
    c.distance = 1.5;
    c.azimuth_deg = az;
    c.elevation_deg = el;
    r.setCamera(c);
    r.render(s.d, {});
    sticky::touch::Axis3 u, v;
    sticky::touch::viewPlaneAxes(az, el, u, v);
    double px[4], py[4];
    const double su[4] = {-1, 1, 1, -1}, sv[4] = {1, 1, -1, -1};  // top left, top right, bottom right, bottom left
    for (int k = 0; k < 4; ++k) {
      const Vec3 p{c.lookat[0] + 0.2 * su[k] * u[0] + 0.15 * sv[k] * v[0], c.lookat[1] + 0.2 * su[k] * u[1] + 0.15 * sv[k] * v[1],
                   c.lookat[2] + 0.2 * su[k] * u[2] + 0.15 * sv[k] * v[2]};
      REQUIRE(r.project(p, px[k], py[k]));
    }
    CHECK(py[0] == Approx(py[1]).margin(0.05));  // top edge level
    CHECK(py[2] == Approx(py[3]).margin(0.05));
    CHECK(px[0] == Approx(px[3]).margin(0.05));  // left edge upright
    CHECK(px[1] == Approx(px[2]).margin(0.05));
    CHECK(px[1] > px[0] + 10);                   // u is to the right, v up (y down)
    CHECK(py[3] > py[0] + 10);
    CHECK((px[0] + px[1]) / 2 == Approx(rs.width / 2.0).margin(0.5));
    CHECK((py[0] + py[3]) / 2 == Approx(rs.height / 2.0).margin(0.5));
  }
}

TEST_CASE("render: decor shows touches at their world points", "[render]") {
  Scene& s = scene();
  const RendererSettings rs = size(320, 240, false);
  SceneRenderer r(s.m, rs);
  r.setCamera(topCamera());
  Overlay ov;
  Overlay::Disk disk;
  disk.center = {-0.5, 0.3, 0.0};
  disk.radius = 0.06;
  disk.rgba = {0.0f, 0.2f, 1.0f, 1.0f};
  ov.touches.push_back(disk);
  ov.text_left = "t\nerror";
  ov.text_right = "1.00\n0.001";
  r.render(s.d, ov);
  std::vector<std::uint8_t> rgb;
  r.readRgb(rgb);
  double px = 0, py = 0;
  REQUIRE(r.project(disk.center, px, py));
  const Pixel b = at(rgb, rs.width, px, py);
  CHECK(b.b > 2 * b.r);
}

TEST_CASE("video: an MP4 with the right frame count and size (ffprobe)", "[render][video]") {
  Scene& s = scene();
  const RendererSettings rs = size(160, 120, true);
  SceneRenderer r(s.m, rs);
  r.setCamera(topCamera());
  VideoSettings vs;
  vs.width = 160;
  vs.height = 120;
  vs.fps = 24;
  const std::string path = "test_render_video.mp4";
  {
    VideoWriter w(path, vs);
    std::vector<std::uint8_t> rgb;
    for (int k = 0; k < 12; ++k) {
      r.render(s.d, {});
      r.readRgb(rgb);
      w.write(rgb.data());
    }
    w.close();
    CHECK(w.frames() == 12);
  }
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=codec_name,width,height,nb_read_frames,r_frame_rate -of csv=p=0 " + path;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  REQUIRE(p);
  char line[256] = "";
  REQUIRE(std::fgets(line, sizeof line, p.get()));
  CHECK(std::string(line).find("h264,160,120,24/1,12") == 0);
  std::remove(path.c_str());
}

TEST_CASE("video: bad sizes are refused", "[render][video]") {
  VideoSettings vs;
  vs.width = 161;
  CHECK_THROWS_AS(VideoWriter("x.mp4", vs), std::invalid_argument);
}

TEST_CASE("render: a cloth folded onto itself shows its top layer, without z-fighting", "[render]") {
  Scene& s = scene();
  const RendererSettings rs = size(320, 240, false);
  SceneRenderer r(s.m, rs);
  r.setCamera(topCamera());
  // Two squares at z = 0.05: the lower one lies flat (front up, counter-clockwise
  // seen from above), the upper one is folded over (reversed winding, its back up)
  // and, as a solver leaves folded layers, 0.2 mm off, here on the wrong side. Seen
  // from above every pixel must be the folded layer's back colour.
  const float xyz[] = {-0.4f, -0.3f, 0.05f, -0.2f, -0.3f, 0.05f, -0.2f, -0.1f, 0.05f, -0.4f, -0.1f, 0.05f,
                       -0.4f, -0.3f, 0.0498f, -0.2f, -0.3f, 0.0498f, -0.2f, -0.1f, 0.0498f, -0.4f, -0.1f, 0.0498f};
  const int tri[] = {0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6};
  Overlay ov;
  MeshView mv;
  mv.xyz = xyz;
  mv.n_vertices = 8;
  mv.tri = tri;
  mv.n_triangles = 4;
  mv.front = {0.1f, 0.9f, 0.1f, 1};  // green: the lower layer's top side
  mv.back = {0.1f, 0.1f, 0.9f, 1};   // blue: the folded layer's back, facing up
  ov.meshes.push_back(mv);
  r.render(s.d, ov);
  std::vector<std::uint8_t> rgb;
  r.readRgb(rgb);
  int green = 0, blue = 0;
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j) {
      double px = 0, py = 0;
      REQUIRE(r.project({-0.38 + 0.01 * i, -0.28 + 0.01 * j, 0.05}, px, py));
      const Pixel p = at(rgb, rs.width, px, py);
      green += p.g > 2 * p.b ? 1 : 0;
      blue += p.b > 2 * p.g ? 1 : 0;
    }
  CHECK(green == 0);
  CHECK(blue == 17 * 17);
}
