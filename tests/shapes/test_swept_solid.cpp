// The robust-core test shapes (shapes/swept_solid.h, shapes/robust_shapes.h)
// are closed, manifold, outward-oriented surfaces of the volume they claim.
#include <gtest/gtest.h>

#include <cmath>

#include "shapes/robust_shapes.h"
#include "shapes/swept_solid.h"
#include "validate/validate_surface.h"

namespace hexsweep {
namespace {

const double pi = std::acos(-1.0);

TEST(SweptSolid, EveryRobustShapeIsAClosedManifoldSphere) {
  for (const shapes::RobustShape& s : shapes::robust_shapes()) {
    const ValidatedSurface v = validate_surface(s.surface, s.name);
    EXPECT_TRUE(v.warnings.empty()) << s.name << ": " << (v.warnings.empty() ? "" : v.warnings[0]);
    EXPECT_EQ(v.genus, 0) << s.name;
    EXPECT_EQ(v.components, 1) << s.name;
    EXPECT_GT(v.volume, 0) << s.name;
    EXPECT_FALSE(s.config_json.empty()) << s.name;
  }
}

// Direction (degrees in [0, 180)) of the section's major axis: the vertex
// farthest from the z axis among those within dz of height z.
double major_axis_deg(const SurfaceMesh& m, double z, double dz) {
  double best = -1, deg = 0;
  for (int v = 0; v < m.V.rows(); ++v) {
    if (std::abs(m.V(v, 2) - z) > dz) continue;
    const double r = std::hypot(m.V(v, 0), m.V(v, 1));
    if (r > best) best = r, deg = std::atan2(m.V(v, 1), m.V(v, 0)) * 180 / pi;
  }
  return std::fmod(deg + 360.0, 180.0);
}

TEST(SweptSolid, TwistTurnsTheSection) {
  // A 2:1 bar twisted by 90 degrees over its length: the major axis turns by
  // 45 degrees at mid-length and 90 at the end (within the 48-gon's 7.5).
  const SurfaceMesh bar = shapes::twisted_bar(1.0, 0.5, 6.0, pi / 2, 0.0);
  const double a0 = major_axis_deg(bar, 0.0, 1e-6), a_mid = major_axis_deg(bar, 3.0, 0.2),
               a1 = major_axis_deg(bar, 6.0, 1e-6);
  auto turn = [](double from, double to) { return std::fmod(to - from + 360.0, 180.0); };
  EXPECT_NEAR(turn(a0, a_mid), 45.0, 8.0);
  EXPECT_NEAR(turn(a0, a1), 90.0, 8.0);
}

TEST(SweptSolid, VolumesMatchTheirFormulas) {
  // Capsule: cylinder plus a sphere (polygon of 48 sides: -0.3 %).
  const double r = 0.6, L = 2.4;
  EXPECT_NEAR(enclosed_volume(shapes::capsule(r, L)), pi * r * r * L + 4.0 / 3 * pi * r * r * r,
              0.01 * pi * r * r * L);
  // Twisted bar without fillets: an elliptic cylinder (twist keeps the volume).
  EXPECT_NEAR(enclosed_volume(shapes::twisted_bar(1.0, 0.5, 6.0, pi / 2, 0.0)), pi * 0.5 * 6.0,
              0.01 * pi * 3.0);
  // A fillet of radius f removes (1 - pi / 4) f^2 per unit of the end rim,
  // rotated around the end: about perimeter * (1 - pi / 4) f^2 per end.
  const double f = 0.1, perimeter = pi * (3 * 1.5 - std::sqrt((3 + 0.5) * (1 + 1.5)));
  const double filleted = enclosed_volume(shapes::twisted_bar(1.0, 0.5, 6.0, pi / 2, f));
  EXPECT_NEAR(filleted, pi * 0.5 * 6.0 - 2 * perimeter * (1 - pi / 4) * f * f, 0.01 * pi * 3.0);
  EXPECT_LT(filleted, enclosed_volume(shapes::twisted_bar(1.0, 0.5, 6.0, pi / 2, 0.0)));
  // The bulges add volume to the plain tube.
  EXPECT_GT(enclosed_volume(shapes::bulged_tube(0.6, 6.0, 0.5, 0.6)), 1.05 * pi * 0.36 * 6.0);
  // The fin's end section is the thin ellipse asked for.
  const SurfaceMesh fin = shapes::finned_tube(0.5, 5.0, 3.0, 0.2, 1.5);
  const double zmax = fin.V.col(2).maxCoeff();
  double width = 0, thick = 0;
  for (int v = 0; v < fin.V.rows(); ++v)
    if (fin.V(v, 2) > zmax - 1e-9)
      width = std::max(width, std::abs(fin.V(v, 0))), thick = std::max(thick, std::abs(fin.V(v, 1)));
  EXPECT_NEAR(2 * std::max(width, thick), 3.0, 0.01);
  EXPECT_NEAR(2 * std::min(width, thick), 0.2, 0.01);
}

}  // namespace
}  // namespace hexsweep
