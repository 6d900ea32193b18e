// A layout carried to the next slice (skeleton2d/transport_layout.h): on a
// slowly changing sweep it stays fold-free, keeps its boundary ring on the new
// slice's boundary between the new corners, and follows the new slice; the
// resolution from the matched corners gives square cells on a 2:1 ellipse.
#include <gtest/gtest.h>

#include <cmath>

#include "skeleton2d/build_layouts.h"
#include "skeleton2d/transport_layout.h"
#include "synthetic_slices.h"

namespace hexsweep {
namespace {

TEST(TransportLayout, CarriedLayoutFollowsAGrowingTwistingEllipse) {
  // Five ellipses along z that grow and turn a little each step.
  std::vector<SliceComponent> sweep;
  for (int i = 0; i < 5; ++i)
    sweep.push_back(test::ellipse_slice(2.0 + 0.1 * i, 1.0 + 0.05 * i, 96, 12, 0.3 * i, i, 0.05 * i));
  LayoutConfig cfg;
  cfg.target_edge = 0.2;
  LayoutStats st;
  const std::vector<SliceLayout> own = build_layouts(sweep, cfg, &st);
  ASSERT_EQ(own.size(), 5u);
  const LayoutTopology T = layout_topology(st.resolution);
  SliceLayout L = own[0];
  for (size_t i = 1; i < 5; ++i) {
    const BoundaryCurve curve = boundary_curve(sweep[i]);
    SliceLayoutInfo info;
    L = transport_layout(L, sweep[i], curve, st.chains.smoothed[i], cfg.patches, &info);
    EXPECT_EQ(info.folded_quads, 0) << i;
    EXPECT_GT(info.min_quad_area_uv, 0) << i;
    // On the slice's plane, and the boundary ring exactly where the slice's own layout has it.
    for (int v = 0; v < T.vertex_count; ++v) EXPECT_NEAR(L.V(v, 2), 0.3 * double(i), 1e-9) << i << " " << v;
    for (int v : T.boundary_loop) EXPECT_LT((L.V.row(v) - own[i].V.row(v)).norm(), 1e-9) << i << " " << v;
    // The interior follows the slice it is on: every vertex within a cell of
    // where the slice's own layout puts it.
    double worst = 0;
    for (int v = 0; v < T.vertex_count; ++v) worst = std::max(worst, (L.V.row(v) - own[i].V.row(v)).norm());
    EXPECT_LT(worst, 0.2) << i;
  }
}

TEST(TransportLayout, ResolutionFromCornersGivesSquareCellsOnAnEllipse) {
  // A 2:1 ellipse (semi-axes 2 and 1): the rectangle model reads it as a
  // square (perimeter^2 / 16 < area); the matched corners see its sides.
  std::vector<SliceComponent> sweep{test::ellipse_slice(2.0, 1.0, 120, 12)};
  LayoutConfig cfg;
  cfg.target_edge = 0.15;
  LayoutStats st;
  build_layouts(sweep, cfg, &st);
  const auto sides = side_lengths_3d(boundary_curve(sweep[0]), st.chains.smoothed[0]);
  double perimeter = 0;
  for (double s : sides) perimeter += s;
  EXPECT_NEAR(perimeter, 9.688, 0.05);  // Ramanujan: pi (3 (a + b) - sqrt((3a + b)(a + 3b)))
  const double ratio =
      double(std::max(st.resolution.n_u, st.resolution.n_v)) / std::min(st.resolution.n_u, st.resolution.n_v);
  const double side_ratio =
      std::max(sides[0] + sides[2], sides[1] + sides[3]) / std::min(sides[0] + sides[2], sides[1] + sides[3]);
  EXPECT_GT(side_ratio, 1.3);
  EXPECT_NEAR(ratio, side_ratio, 0.35 * side_ratio) << st.resolution.n_u << " x " << st.resolution.n_v;
}

}  // namespace
}  // namespace hexsweep
