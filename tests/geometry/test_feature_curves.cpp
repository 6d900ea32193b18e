// Sharp feature curves (geometry/feature_curves.h) on procedural shapes with
// known creases: a box (12 edges, 8 corners), a cylinder (two rim loops), a
// torus (none).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/feature_curves.h"
#include "shapes/procedural.h"

namespace hexsweep {
namespace {

TEST(FeatureCurves, BoxHasTwelveEdgesBetweenEightCorners) {
  const Vec3 lo(0, 0, 0), hi(3, 2, 1);
  const FeatureCurves f = detect_feature_curves(shapes::box(lo, hi, 4));
  ASSERT_EQ(f.chains.size(), 12u);
  EXPECT_EQ(f.corners.size(), 8u);
  double total = 0;
  for (int c = 0; c < 12; ++c) {
    EXPECT_FALSE(f.closed(c));
    total += f.length(c);
    // Every chain vertex lies on two of the box's faces.
    for (int v : f.chains[size_t(c)]) {
      const Vec3 p = f.V.row(v).transpose();
      int on_faces = 0;
      for (int a = 0; a < 3; ++a)
        on_faces += std::abs(p[a] - lo[a]) < 1e-12 || std::abs(p[a] - hi[a]) < 1e-12;
      EXPECT_GE(on_faces, 2);
    }
  }
  EXPECT_NEAR(total, 4 * (3 + 2 + 1), 1e-12);
  for (int v : f.corners) {
    const Vec3 p = f.V.row(v).transpose();
    for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::abs(p[a] - lo[a]) < 1e-12 || std::abs(p[a] - hi[a]) < 1e-12);
  }
  // Closest point on a chain: the edge along x at y = z = 0, from a point beside it.
  for (int c = 0; c < 12; ++c) {
    const Vec3 a = f.V.row(f.chains[size_t(c)].front()).transpose(), b = f.V.row(f.chains[size_t(c)].back()).transpose();
    if ((a - b).cwiseAbs().maxCoeff() == 3 && a.y() == 0 && a.z() == 0) {
      double d = -1;
      const Vec3 q = closest_on_chain(f, c, Vec3(1.25, -0.5, -0.5), &d);
      EXPECT_LT((q - Vec3(1.25, 0, 0)).norm(), 1e-12);
      EXPECT_NEAR(d, std::sqrt(0.5), 1e-12);
    }
  }
  // A stricter angle than the box's 90 degrees finds nothing; short chains can be dropped.
  FeatureOptions strict;
  strict.angle_degrees = 95;
  EXPECT_TRUE(detect_feature_curves(shapes::box(lo, hi, 4), strict).chains.empty());
  FeatureOptions long_only;
  long_only.min_length = 1.5;  // keeps the 3- and 2-long edges, drops the 1-long ones
  const FeatureCurves l = detect_feature_curves(shapes::box(lo, hi, 4), long_only);
  EXPECT_EQ(l.chains.size(), 8u);
}

TEST(FeatureCurves, CylinderRimsAreClosedLoopsAndATorusHasNone) {
  const FeatureCurves f = detect_feature_curves(shapes::cylinder(1.0, 4.0, 48));
  ASSERT_EQ(f.chains.size(), 2u);
  EXPECT_TRUE(f.corners.empty());
  const double perimeter = 2 * 48 * std::sin(std::acos(-1.0) / 48);  // inscribed 48-gon
  for (int c = 0; c < 2; ++c) {
    EXPECT_TRUE(f.closed(c));
    EXPECT_NEAR(f.length(c), perimeter, 1e-9);
  }
  EXPECT_TRUE(detect_feature_curves(shapes::torus(3.0, 1.0, 32)).chains.empty());
}

}  // namespace
}  // namespace hexsweep
