#include <gtest/gtest.h>

#include <cmath>

#include "mesh/error.h"
#include "skeleton2d/corners.h"
#include "synthetic_slices.h"

using namespace hexsweep;

TEST(MedialAxis, EllipseAxisIsASegmentAlongTheLongAxis) {
  const SliceComponent s = test::ellipse_slice(2.0, 1.0);
  const BoundaryCurve c = boundary_curve(s);
  const MedialAxis m = medial_axis(c, MedialAxisConfig{});
  EXPECT_EQ(m.end_points.size(), 2u);
  EXPECT_TRUE(m.branch_points.empty());
  EXPECT_NEAR(m.total_area, M_PI * 2.0, 0.05);
  // Every kept medial vertex lies near the x axis within |x| <= a - b^2/a = 1.5.
  for (int v = 0; v < int(m.kept.size()); ++v) {
    if (!m.kept[size_t(v)]) continue;
    EXPECT_LT(std::abs(m.centre(v, 1)), 0.05);
    EXPECT_LT(std::abs(m.centre(v, 0)), 1.7);  // 1.5 up to sampling of the tip
  }
  // The largest inscribed circle is the minor semi-axis.
  EXPECT_NEAR(m.radius.maxCoeff(), 1.0, 0.02);
}

TEST(Corners, ElongatedEllipseUsesTwoEndsNearTheLongAxisEnds) {
  const SliceComponent s = test::ellipse_slice(3.0, 1.0);
  const BoundaryCurve c = boundary_curve(s);
  const SliceCorners k = extract_corners(c, CornerConfig{});
  EXPECT_EQ(k.rule, "two-ends");
  EXPECT_GT(k.lambda, 3.0);
  EXPECT_NEAR(std::abs(k.axis.x()), 1.0, 1e-3);
  int left = 0, right = 0;
  for (const auto& p : k.p) {
    // Near the ends: beyond 60% of the semi-axis, two per end, one on each side.
    EXPECT_GT(std::abs(p.uv.x()), 0.6 * 3.0) << p.uv.transpose();
    (p.uv.x() < 0 ? left : right)++;
  }
  EXPECT_EQ(left, 2);
  EXPECT_EQ(right, 2);
  for (int j = 0; j < 4; ++j) EXPECT_LT(k.p[size_t(j)].s, k.p[size_t((j + 1) % 4)].s + (j == 3 ? c.length() : 0));
}

TEST(Corners, CircleGivesFourCornersAboutNinetyDegreesApart) {
  const SliceComponent s = test::ellipse_slice(1.0, 1.0, 100);
  const BoundaryCurve c = boundary_curve(s);
  const SliceCorners k = extract_corners(c, CornerConfig{});
  EXPECT_EQ(k.rule, "pca-box");
  for (int j = 0; j < 4; ++j) {
    const double a0 = std::atan2(k.p[size_t(j)].uv.y(), k.p[size_t(j)].uv.x());
    const double a1 = std::atan2(k.p[size_t((j + 1) % 4)].uv.y(), k.p[size_t((j + 1) % 4)].uv.x());
    double d = a1 - a0;
    while (d < 0) d += 2 * M_PI;
    EXPECT_NEAR(d * 180 / M_PI, 90.0, 10.0);
  }
}

TEST(Corners, DumbbellKeepsTheLobesApartAndIsValid) {
  const SliceComponent s = test::dumbbell_slice();
  const BoundaryCurve c = boundary_curve(s);
  MedialAxis m;
  const SliceCorners k = extract_corners(c, CornerConfig{}, &m);
  EXPECT_GE(m.end_points.size(), 2u);
  std::array<double, 4> ss;
  for (int j = 0; j < 4; ++j) ss[size_t(j)] = k.p[size_t(j)].s;
  EXPECT_TRUE(cyclic_order_ok(c, ss, 0.04 * c.length()));
  // 3D image is on the lifted boundary.
  for (const auto& p : k.p) EXPECT_NEAR(p.xyz.z(), 0.15 * std::sin(p.xyz.x()) + 0.1 * p.xyz.y() * p.xyz.y(), 0.02);
}

TEST(Corners, NotADiskIsATopologyError) {
  SliceComponent s = test::ellipse_slice(1.0, 1.0);
  s.boundary_loops.push_back({1, 2, 3});
  EXPECT_THROW(boundary_curve(s), Error);
}

// A thin 15:1 lens (the end of a fin): the paper's 120-degree trace stops a
// hair from each tip, where the slice is thinner than the inner structure's
// ring; the corners must sit where the inscribed circle is still at least
// CornerConfig::min_radius_fraction of the largest, two per end and mirror
// images across the long axis, so the tip ring's connectors cross the lens
// instead of running along it.
TEST(Corners, ThinLensCornersStayWhereTheSliceIsThickEnough) {
  const double a = 1.5, b = 0.1;
  const SliceComponent s = test::ellipse_slice(a, b, 400);
  const BoundaryCurve c = boundary_curve(s);
  const SliceCorners k = extract_corners(c, CornerConfig{});
  ASSERT_EQ(k.rule, "two-ends");
  for (const auto& p : k.p) {
    const double x = std::abs(p.uv.x());
    // Half-thickness there at least 0.6 b: |x| <= a sqrt(1 - 0.36) = 0.8 a (sampling slack).
    EXPECT_LT(x, 0.85 * a) << p.uv.transpose();
    EXPECT_GT(x, 0.5 * a) << p.uv.transpose();
  }
  // Mirror pairs: each corner has one across the long axis at the same x.
  for (const auto& p : k.p) {
    double best = 1e9;
    for (const auto& q : k.p)
      if (p.uv.y() * q.uv.y() < 0) best = std::min(best, std::abs(p.uv.x() - q.uv.x()));
    EXPECT_LT(best, 0.02 * a);
  }
  // The paper's rule alone (no radius floor) ends within a few percent of the tips.
  CornerConfig paper;
  paper.min_radius_fraction = 0;
  MedialAxis m;
  const SliceCorners k0 = extract_corners(c, paper, &m);
  if (k0.rule == "two-ends") {
    for (const auto& p : k0.p) EXPECT_GT(std::abs(p.uv.x()), 0.9 * a);
  }
}
