#include <gtest/gtest.h>

#include <cmath>

#include "skeleton2d/build_layouts.h"
#include "synthetic_slices.h"

using namespace hexsweep;

namespace {

double angle_of(const Vec3& x) { return std::atan2(x.y(), x.x()); }

void expect_valid_layouts(const std::vector<SliceLayout>& L, const LayoutStats& st) {
  ASSERT_FALSE(L.empty());
  const LayoutTopology T = layout_topology(st.resolution);
  for (size_t i = 0; i < L.size(); ++i) {
    EXPECT_TRUE(L[i].resolution == st.resolution);
    EXPECT_EQ(L[i].V.rows(), T.vertex_count);
    EXPECT_EQ(st.slices[i].folded_quads, 0) << "slice " << i;
    EXPECT_EQ(st.slices[i].degenerate_quads_3d, 0) << "slice " << i;
    EXPECT_GT(st.slices[i].min_quad_area_uv, 0) << "slice " << i;
    EXPECT_EQ(st.slices[i].flipped_map_triangles, 0) << "slice " << i;
    // After smoothing every quad is strictly convex, and smoothing never made it worse.
    EXPECT_GT(st.slices[i].min_corner_cross_uv, 0) << "slice " << i;
    EXPECT_GE(st.slices[i].min_corner_sine_uv, st.slices[i].min_corner_sine_before) << "slice " << i;
    // Boundary corners are the layout's boundary-corner vertices.
    for (int c = 0; c < 4; ++c)
      EXPECT_LT((L[i].boundary_corners[size_t(c)] - L[i].V.row(T.boundary_corner[size_t(c)]).transpose()).norm(), 1e-12);
  }
  // Chains keep one CCW cyclic order on every slice.
  for (const auto& p : st.chains.smoothed) {
    int descents = 0;
    for (int j = 0; j < 4; ++j) descents += p[size_t((j + 1) % 4)].s < p[size_t(j)].s;
    EXPECT_EQ(descents, 1);
  }
}

}  // namespace

TEST(Layouts, CircularCylinderCornersEvenAndStable) {
  std::vector<SliceComponent> sweep;
  for (int i = 0; i < 24; ++i) {
    // Each slice triangulated with a different rotation so extraction sees different meshes.
    SliceComponent s = test::star_slice([](double) { return 1.0; }, 90, 10, {}, i, 0.1 * i, Vec2::Zero(), 0.37 * i);
    for (int v = 0; v < s.V.rows(); ++v) s.V(v, 2) = 0.1 * i;
    sweep.push_back(s);
  }
  LayoutStats st;
  const auto L = build_layouts(sweep, LayoutConfig{}, &st);
  expect_valid_layouts(L, st);
  for (size_t i = 0; i < L.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      double d = angle_of(L[i].boundary_corners[size_t((c + 1) % 4)]) - angle_of(L[i].boundary_corners[size_t(c)]);
      while (d < 0) d += 2 * M_PI;
      EXPECT_NEAR(d * 180 / M_PI, 90.0, 10.0) << "slice " << i << " corner " << c;
    }
    if (i > 0)
      for (int c = 0; c < 4; ++c) {
        const Vec3 a = L[i].boundary_corners[size_t(c)], b = L[i - 1].boundary_corners[size_t(c)];
        EXPECT_LT((Vec2(a.x(), a.y()) - Vec2(b.x(), b.y())).norm(), 0.1) << "slice " << i;
      }
  }
  // Symmetric slices (lambda small) follow the previous slice.
  EXPECT_GT(st.matched_previous, 10);
  EXPECT_EQ(st.resolution.n_u, st.resolution.n_v);
}

TEST(Layouts, EllipticCylinderCornersNearTheLongAxisEnds) {
  std::vector<SliceComponent> sweep;
  for (int i = 0; i < 12; ++i) sweep.push_back(test::ellipse_slice(3.0, 1.0, 120, 12, 0.2 * i, i, 0.21 * i));
  LayoutStats st;
  const auto L = build_layouts(sweep, LayoutConfig{}, &st);
  expect_valid_layouts(L, st);
  EXPECT_EQ(st.two_ends, 12);
  for (const auto& l : L) {
    int left = 0;
    for (const auto& p : l.boundary_corners) {
      EXPECT_GT(std::abs(p.x()), 0.6 * 3.0);
      left += p.x() < 0;
    }
    EXPECT_EQ(left, 2);
    EXPECT_EQ(l.corner_rule, "two-ends");
  }
  EXPECT_GT(st.resolution.n_u, st.resolution.n_v);
  // Long pieces p0->p1 and p2->p3 get n_u cells: p0, p1 are at opposite ends.
  EXPECT_LT(L[0].boundary_corners[0].x() * L[0].boundary_corners[1].x(), 0);
}

TEST(Layouts, TwistingNoisyEllipsesSmoothedChainsAreShorter) {
  std::vector<SliceComponent> sweep;
  for (int i = 0; i < 40; ++i) {
    const double tw = 0.02 * i;
    // Boundary wobble changes per slice: raw corners zig-zag.
    const double amp = 0.06 * ((i % 2) ? 1 : -1);
    sweep.push_back(test::star_slice(
        [amp, tw](double th) {
          th -= tw;  // the shape twists with i
          return 2.0 * 1.0 / std::hypot(1.0 * std::cos(th), 2.0 * std::sin(th)) * (1 + amp * std::cos(3 * th));
        },
        120, 10, [z = 0.1 * i](const Vec2& x) { return Vec3(x.x(), x.y(), z); }, i, 0.1 * i, Vec2::Zero(), 0.1 * i));
  }
  LayoutStats st;
  const auto L = build_layouts(sweep, LayoutConfig{}, &st);
  expect_valid_layouts(L, st);
  EXPECT_LT(st.chains.roughness_after, 0.5 * st.chains.roughness_before);
  EXPECT_LE(st.chains.total_variation_after, st.chains.total_variation_before + 1e-9);
}

TEST(Layouts, LiftedDumbbellIsFoldFreeAndOnTheSurface) {
  std::vector<SliceComponent> sweep{test::dumbbell_slice(0.45), test::dumbbell_slice(0.3)};
  sweep[1].level = 1;
  LayoutStats st;
  LayoutConfig cfg;
  cfg.resolution = {8, 4, 3};
  const auto L = build_layouts(sweep, cfg, &st);
  expect_valid_layouts(L, st);
  for (const auto& l : L)
    for (int v = 0; v < l.V.rows(); ++v) {
      const double x = l.V(v, 0), y = l.V(v, 1);
      EXPECT_NEAR(l.V(v, 2), 0.15 * std::sin(x) + 0.1 * y * y, 5e-3);
      EXPECT_NEAR(l.uv(v, 0), x, 1e-9);
    }
}

TEST(Layouts, NarrowNeckLowersTheContour) {
  std::vector<SliceComponent> sweep{test::dumbbell_slice(0.08, 200, 20)};
  LayoutStats st;
  LayoutConfig cfg;
  cfg.resolution = {8, 3, 2};
  const auto L = build_layouts(sweep, cfg, &st);
  EXPECT_TRUE(L[0].contour_lowered);
  EXPECT_EQ(st.contour_lowered, 1);
  EXPECT_LT(st.slices[0].inner.d, st.slices[0].inner.d_max / 3);
  expect_valid_layouts(L, st);
}

TEST(Layouts, ResolutionIsRoughlySquare) {
  std::vector<SliceComponent> sweep{test::ellipse_slice(3.0, 1.0, 120, 12)};
  const LayoutResolution r = choose_layout_resolution(sweep, 0.25);
  // Rectangle model of the ellipse: a ~ 4.3, b ~ 1.0 (perimeter 16.9, area 9.4).
  EXPECT_GE(r.n_u, 12);
  EXPECT_LE(r.n_u, 20);
  EXPECT_GE(r.n_v, 3);
  EXPECT_LE(r.n_v, 8);
  EXPECT_GE(r.n_ring, 1);
}

namespace hexsweep {
namespace {

TEST(BuildLayouts, FailedSlicesAreLeftOutOnlyWhenFewAndScattered) {
  std::vector<char> f(40, 0);
  EXPECT_TRUE(can_leave_out(f));  // nothing failed
  f[5] = f[20] = 1;
  EXPECT_TRUE(can_leave_out(f));
  f[21] = f[22] = 1;  // 4 failures, 3 in a row: still a tenth at most
  EXPECT_TRUE(can_leave_out(f));
  f[23] = 1;  // 4 in a row
  EXPECT_FALSE(can_leave_out(f));
  std::vector<char> many(40, 0);
  for (int i = 0; i < 40; i += 8) many[size_t(i)] = 1;  // 5 of 40, scattered: more than a tenth
  EXPECT_FALSE(can_leave_out(many));
  EXPECT_FALSE(can_leave_out(std::vector<char>(1, 1)));  // the only slice
}

}  // namespace
}  // namespace hexsweep

// The offset contour of a thin lens ends in V-shaped sides of Q whose arms
// continue the long sides: Q's corner quads there open to almost 180 degrees.
// Those sides are replaced by their chords (InnerConfig::max_side_sagitta);
// a circle's quarter arcs and a 2:1 ellipse's rounded ends are left alone.
TEST(Layouts, ThinLensSidesOfTheInnerPatchAreStraightened) {
  auto straightened = [](double a, double b) {
    const SliceComponent s = test::ellipse_slice(a, b, 400);
    const BoundaryCurve c = boundary_curve(s);
    const SliceCorners k = extract_corners(c, CornerConfig{});
    return inner_structure(c, k.p, InnerConfig{});
  };
  EXPECT_EQ(straightened(1.0, 1.0).straightened_sides, 0);
  EXPECT_EQ(straightened(2.0, 1.0).straightened_sides, 0);
  const InnerStructure thin = straightened(1.5, 0.1);
  EXPECT_EQ(thin.straightened_sides, 2);
  // The loop is still one closed CCW polyline through the four inner corners in order.
  double area = 0;
  const Eigen::Index n = thin.contour.rows();
  for (Eigen::Index i = 0; i < n; ++i)
    area += cross2(thin.contour.row(i).transpose(), thin.contour.row((i + 1) % n).transpose());
  EXPECT_GT(area, 0);
  for (int j = 0; j < 4; ++j) {
    EXPECT_LT((loop_point(thin.contour, thin.contour_arc, thin.q_s[size_t(j)]) - thin.q[size_t(j)]).norm(),
              1e-9);
    EXPECT_LT(thin.q_s[size_t(j)], thin.q_s[size_t((j + 1) % 4)] + (j == 3 ? thin.contour_arc(n) : 0));
  }
  // Q's short sides are now straight: the end pieces lie on their chords.
  for (int j = 0; j < 4; ++j) {
    const Eigen::MatrixX2d side =
        loop_piece(thin.contour, thin.contour_arc, thin.q_s[size_t(j)], thin.q_s[size_t((j + 1) % 4)]);
    const Vec2 q0 = thin.q[size_t(j)], q1 = thin.q[size_t((j + 1) % 4)];
    if ((q1 - q0).norm() > 0.3) continue;  // a long side
    for (Eigen::Index k = 0; k < side.rows(); ++k)
      EXPECT_LT(std::abs(cross2((q1 - q0).normalized(), side.row(k).transpose() - q0)), 1e-9);
  }
}

// A sweep from a round section into a 15:1 lens: the corners stay in pairs
// across the lens instead of jumping to a diamond with two corners at the
// tips and two mid-side (which shears every cell of the layout). Either the
// radius floor of the two-ends trace or following the previous slice where
// the box corners fold ("arc-spread") keeps them; with neither it fails.
TEST(Layouts, FlatteningSweepKeepsCornerPairsAcrossTheLens) {
  std::vector<SliceComponent> sweep;
  const int N = 24;
  for (int i = 0; i < N; ++i) {
    const double t = double(i) / (N - 1);
    sweep.push_back(test::ellipse_slice(0.5 + t, 0.5 - 0.4 * t, 300, 12, 0.1 * i, i));
  }
  LayoutConfig cfg;
  const SweepCorners corners = match_sweep_corners(sweep, cfg);
  for (size_t i = 0; i < sweep.size(); ++i) {
    const auto& p = corners.stats.chains.smoothed[i];
    int above = 0;
    for (const auto& c : p) above += c.xyz.y() > 0;
    EXPECT_EQ(above, 2) << "slice " << i;  // a diamond has one above, one below and two on the axis
    const double a = 0.5 + double(i) / (N - 1), b = 0.5 - 0.4 * double(i) / (N - 1);
    if (a < 4 * b) continue;  // round enough for corners anywhere
    for (const auto& c : p) {
      EXPECT_LT(std::abs(c.xyz.x()), 0.9 * a) << "slice " << i << " corner " << c.xyz.transpose();
    }
  }
}
