// Hex aspect ratio and edge ratio (quality/hex_aspect.h) on shapes with known
// values: the aspect ratio sees a slab, only the edge ratio sees one edge
// collapsed to a point.
#include <gtest/gtest.h>

#include <cmath>

#include "quality/hex_aspect.h"

using namespace hexsweep;

namespace {

void box(double a, double b, double c, Vec3 (&p)[8]) {
  const Vec3 q[8] = {Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(a, b, 0), Vec3(0, b, 0),
                     Vec3(0, 0, c), Vec3(a, 0, c), Vec3(a, b, c), Vec3(0, b, c)};
  for (int k = 0; k < 8; ++k) p[k] = q[k];
}

TEST(HexAspect, BoxRatiosAreItsSideRatios) {
  Vec3 p[8];
  box(1, 1, 1, p);
  EXPECT_NEAR(hex_aspect_ratio(p), 1.0, 1e-14);
  EXPECT_NEAR(hex_edge_ratio(p), 1.0, 1e-14);
  box(10, 2, 1, p);
  EXPECT_NEAR(hex_aspect_ratio(p), 10.0, 1e-12);
  EXPECT_NEAR(hex_edge_ratio(p), 10.0, 1e-12);
}

TEST(HexAspect, OnlyTheEdgeRatioSeesACollapsedEdge) {
  Vec3 p[8];
  box(1, 1, 1, p);
  p[6] = p[7] + Vec3(1e-4, 0, 0);  // the top edge 6-7 shrinks to 1e-4
  // Each principal axis sums four edges, so the x axis keeps three of its four.
  EXPECT_LT(hex_aspect_ratio(p), 1.5);
  EXPECT_GT(hex_edge_ratio(p), 1e3);
  p[6] = p[7];
  EXPECT_TRUE(std::isinf(hex_edge_ratio(p)));
}

TEST(HexAspect, SummaryTakesTheWorstHex) {
  HexMesh m;
  m.V.resize(12, 3);
  // Two unit cubes side by side, the second stretched to length 4 along x.
  const double xs[3] = {0, 1, 5};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 4; ++k) m.V.row(4 * i + k) << xs[i], (k == 1 || k == 2), (k >= 2);
  // Vertex 4i + k: x = xs[i]; (y, z) = (0,0), (1,0), (1,1), (0,1).
  m.H.resize(2, 8);
  for (int h = 0; h < 2; ++h) {
    const int a = 4 * h, b = 4 * (h + 1);
    m.H.row(h) << a, b, b + 1, a + 1, a + 3, b + 3, b + 2, a + 2;
  }
  const AspectSummary s = summarize_aspect(m);
  EXPECT_EQ(s.degenerate, 0);
  EXPECT_NEAR(s.max, 4.0, 1e-12);
  EXPECT_NEAR(s.mean, 2.5, 1e-12);
  EXPECT_NEAR(s.edge_ratio_max, 4.0, 1e-12);
}

}  // namespace
