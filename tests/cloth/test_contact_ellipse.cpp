// Sticking by the exact contact area (thesis ch. 4): a touch's 2Dblb ellipse (width,
// height, angle) selects exactly the particles inside it, and re-selects them as the
// blob changes.
#include <catch2/catch.hpp>

#include "cloth_test_context.h"

using namespace clothtest;

namespace {

// Particles this close to the ellipse's boundary (in |M q|², dimensionless) are not
// judged: float32 positions and the float shape matrix disagree there.
constexpr double kBoundaryBand = 1e-3;

touch::TouchFrame blobFrame(double t, double w, double h, double angle) {
  touch::TouchFrame f;
  f.t_s = t;
  touch::Touch k;
  k.uid = 1;
  k.id = 1;
  k.u = 0.5;
  k.v = 0.5;
  k.width = w;
  k.height = h;
  k.angle = angle;
  f.touches.push_back(k);
  return f;
}

ClothApp ellipseApp() {
  ClothAppSettings st;
  st.stick_by_contact_ellipse = true;
  ClothApp app(st);
  app.addCloth(flatCloth(0, 0, 0.6, 0.44, 0.01));
  return app;
}

// Checks that the stuck particles are exactly those inside the world ellipse of
// semi-axes (sa along world angle th, sb across it) centred at the origin; returns how many.
int checkExact(const ClothApp& app, double sa, double sb, double th) {
  const ClothWorld& w = app.world();
  int stuck = 0, judged = 0;
  for (int i = 0; i < w.model.particles(); ++i) {
    const double x = w.state.x[3 * i], y = w.state.x[3 * i + 1];
    const double s = (x * std::cos(th) + y * std::sin(th)) / sa, t = (-x * std::sin(th) + y * std::cos(th)) / sb;
    const double q = s * s + t * t;
    stuck += w.state.n_stuck[i] > 0;
    if (std::fabs(q - 1) < kBoundaryBand) continue;
    ++judged;
    CHECK((w.state.n_stuck[i] > 0) == (q < 1));
  }
  CHECK(judged > w.model.particles() - 20);
  return stuck;
}

}  // namespace

TEST_CASE("contact ellipse: a finger laid flat holds exactly the particles under it", "[cloth][task][ellipse]") {
  // Region half sizes 0.5 x 0.375 m: pad width 0.3 -> semi-axis 0.15 m along x;
  // pad height 0.03 -> 0.011 m along y.
  ClothApp app = ellipseApp();
  app.ingest(blobFrame(0.1, 0.3, 0.03, 0.0));
  const int n = checkExact(app, 0.15, 0.03 * 0.375, 0.0);
  // About the ellipse's area over the 1 cm grid cell: pi·0.15·0.01125 / 1e-4 = 53.
  INFO("stuck " << n);
  CHECK(n == Approx(M_PI * 0.15 * 0.01125 / 1e-4).epsilon(0.25));
  // Turned a quarter turn on the pad (from +u towards +v): along world -y, where a pad
  // unit is 0.75 m: semi-axis 0.1125 m along y, 0.015 m along x.
  ClothApp app2 = ellipseApp();
  app2.ingest(blobFrame(0.1, 0.3, 0.03, M_PI / 2));
  checkExact(app2, 0.3 * 0.375, 0.03 * 0.5, -M_PI / 2);
}

TEST_CASE("contact ellipse: the held set follows the blob as it grows and shrinks", "[cloth][ellipse]") {
  ClothApp app = ellipseApp();
  app.ingest(blobFrame(0.1, 0.1, 0.04, 0.3));
  const int n0 = app.fingers().at(0).stuck;
  app.ingest(blobFrame(0.2, 0.2, 0.08, 0.3));
  const int n1 = app.fingers().at(0).stuck;
  app.ingest(blobFrame(0.3, 0.1, 0.04, 0.3));
  const int n2 = app.fingers().at(0).stuck;
  INFO("stuck " << n0 << " -> " << n1 << " -> " << n2);
  CHECK(n1 >= 3 * n0);
  CHECK(n2 == n0);
  int total = 0;
  for (int i = 0; i < app.world().model.particles(); ++i) total += app.world().state.n_stuck[i];
  CHECK(total == n2);  // released particles are free again
}

TEST_CASE("contact ellipse off (the thesis): the finger is a disc whatever the blob", "[cloth][ellipse]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.6, 0.44, 0.01));
  app.ingest(blobFrame(0.1, 0.3, 0.03, 0.0));
  checkExact(app, app.settings().finger_radius_m, app.settings().finger_radius_m, 0.0);
}
