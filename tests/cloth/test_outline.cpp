// Arbitrarily shaped cloth (thesis ch. 4): a closed stroke of any outline becomes a
// cloth meshed by CGAL's constrained Delaunay mesher; open or self-crossing strokes
// are refused with a reason.
#include <catch2/catch.hpp>

#include "cloth/mesh_cloth.h"
#include "cloth/outline.h"
#include "cloth/outline_mesh.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

using P = std::array<double, 2>;

// Points every `step` along the closed polyline through corners (and back to the first).
std::vector<P> sampled(const std::vector<P>& corners, double step, bool close = true) {
  std::vector<P> out;
  const size_t n = corners.size();
  for (size_t k = 0; k + (close ? 0 : 1) < n; ++k) {
    const P& a = corners[k];
    const P& b = corners[(k + 1) % n];
    const int m = std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / step)));
    for (int i = 0; i < m; ++i) out.push_back({a[0] + (b[0] - a[0]) * i / m, a[1] + (b[1] - a[1]) * i / m});
  }
  if (close) out.push_back(corners.front());
  return out;
}

// An L: a 0.3 m square without its top-right quarter (area 0.0675 m^2), world xy.
const std::vector<P> kL = {{-0.15, -0.15}, {0.15, -0.15}, {0.15, 0.0}, {0.0, 0.0}, {0.0, 0.15}, {-0.15, 0.15}};
constexpr double kLArea = 0.0675;

double angleAt(const P& a, const P& b, const P& c) {  // angle at a, radians
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
  return std::acos((ux * vx + uy * vy) / (std::hypot(ux, uy) * std::hypot(vx, vy)));
}

}  // namespace

TEST_CASE("outline: a closed L is kept with its six corners; open and crossing strokes are refused", "[cloth][outline]") {
  const StrokeOutline l = recognizeOutline(sampled(kL, 0.01));
  REQUIRE(l.ok);
  CHECK(l.polygon.size() == 6);
  const StrokeOutline open = recognizeOutline(sampled({{0, 0}, {0.3, 0}, {0.3, 0.3}, {0, 0.3}}, 0.01, false));
  CHECK_FALSE(open.ok);
  CHECK(open.reason.find("open") != std::string::npos);
  // A figure eight (a bow tie): closed, but crossing itself.
  const StrokeOutline eight = recognizeOutline(sampled({{0, 0}, {0.3, 0.3}, {0.3, 0}, {0, 0.3}}, 0.01));
  CHECK_FALSE(eight.ok);
  CHECK(eight.reason.find("crosses itself") != std::string::npos);
}

TEST_CASE("outline mesh: covers the polygon exactly, edges within the resolution, angles >= 20 deg", "[cloth][outline]") {
  const double h = 0.02;
  const PolygonMesh mesh = meshPolygon(kL, h);
  REQUIRE(mesh.ok);
  double area = 0, longest = 0, smallest = M_PI;
  for (const auto& t : mesh.triangles) {
    const P& a = mesh.vertices[static_cast<size_t>(t[0])];
    const P& b = mesh.vertices[static_cast<size_t>(t[1])];
    const P& c = mesh.vertices[static_cast<size_t>(t[2])];
    const double tri = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    CHECK(tri > 0);  // counter-clockwise
    area += tri;
    longest = std::max({longest, std::hypot(b[0] - a[0], b[1] - a[1]), std::hypot(c[0] - b[0], c[1] - b[1]),
                        std::hypot(a[0] - c[0], a[1] - c[1])});
    smallest = std::min({smallest, angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)});
  }
  INFO(mesh.vertices.size() << " vertices, " << mesh.triangles.size() << " triangles, longest edge " << longest
                            << ", smallest angle " << smallest * 180 / M_PI);
  CHECK(area == Approx(kLArea).epsilon(1e-9));
  CHECK(longest <= h * (1 + 1e-9));
  CHECK(smallest * 180 / M_PI >= 20.0);
}

TEST_CASE("outline creation: an L stroke becomes an L cloth that can be dragged", "[cloth][task][outline]") {
  ClothAppSettings st;
  st.create_outline = true;
  st.particle_spacing_m = 0.02f;
  ClothApp app(st);
  app.setMode(ClothMode::Create);
  Script s(app);
  std::vector<std::array<double, 3>> keys;
  const auto path = sampled(kL, 0.02);
  for (size_t k = 0; k < path.size(); ++k) keys.push_back({0.1 + 0.02 * k, path[k][0], path[k][1]});
  s.finger(keys);
  app.play(s.frames(), s.end() + 0.1);
  REQUIRE(app.lastCreation().ok);
  const ClothWorld& w = app.world();
  REQUIRE(w.cloths.size() == 1);
  // The pad samples the stroke at 60 Hz, so a corner can be cut by part of a sample's
  // travel (here 1.2 cm/sample): well under 0.5% of the area.
  CHECK(w.cloths[0].rest_area_m2 == Approx(kLArea).epsilon(5e-3));
  CHECK(triangleArea(w.model, w.state) == Approx(kLArea).epsilon(1e-3));
  // No particle of the cloth lies in the missing quarter.
  CHECK(particlesWhere(w, {0}, [](float x, float y, float) { return x > 0.005f && y > 0.005f; }).empty());
  // Drag it by its two arms.
  app.setMode(ClothMode::Manipulate);
  Script d(app);
  const double t0 = app.time() + 0.1;
  for (const P& p : std::vector<P>{{0.1, -0.08}, {-0.08, 0.1}}) d.finger({{t0, p[0], p[1]}, {t0 + 1.0, p[0] + 0.1, p[1]}});
  const auto c0 = centroid(w.model, w.state);
  app.play(d.frames(), d.end() + 0.5);
  const auto c1 = centroid(w.model, w.state);
  INFO("moved " << c1[0] - c0[0]);
  CHECK(c1[0] - c0[0] == Approx(0.1).margin(0.03));
  CHECK(triangleArea(w.model, w.state) == Approx(kLArea).epsilon(0.02));
  CHECK(allFinite(w.state));
}
