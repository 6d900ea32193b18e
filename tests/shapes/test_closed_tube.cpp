// Closed tubes (shapes/closed_tube.h): valid genus-1 surfaces (closed,
// manifold, outward, no self-intersection) with the volume of their tube.
#include <gtest/gtest.h>

#include <cmath>

#include "shapes/closed_tube.h"
#include "validate/validate_surface.h"

namespace hexsweep {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ClosedTube, TwistedEllipticRing) {
  const SurfaceMesh m = shapes::twisted_elliptic_ring(3.0, 1.0, 0.6, 32);
  const ValidatedSurface v = validate_surface(m, "twisted ring");
  EXPECT_EQ(v.genus, 1);
  // Pappus: section area x path of its centroid (inscribed polygons: a little less).
  const double exact = kPi * 1.0 * 0.6 * 2 * kPi * 3.0;
  EXPECT_NEAR(enclosed_volume(m), exact, 0.02 * exact);
}

TEST(ClosedTube, TrefoilKnot) {
  const SurfaceMesh m = shapes::trefoil_knot(0.45, 20);
  const ValidatedSurface v = validate_surface(m, "trefoil");
  EXPECT_EQ(v.genus, 1);
  // Length of the trefoil centreline by sampling, times the section area.
  double length = 0;
  auto knot = [](double s) {
    return Vec3(std::sin(s) + 2 * std::sin(2 * s), std::cos(s) - 2 * std::cos(2 * s), -std::sin(3 * s));
  };
  for (int i = 0; i < 4000; ++i) length += (knot(2 * kPi * (i + 1) / 4000) - knot(2 * kPi * i / 4000)).norm();
  const double exact = kPi * 0.45 * 0.45 * length;
  EXPECT_NEAR(enclosed_volume(m), exact, 0.03 * exact);
}

}  // namespace
}  // namespace hexsweep
