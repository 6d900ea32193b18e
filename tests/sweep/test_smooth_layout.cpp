// In-slice smoothing before hex assembly (sweep/smooth_layout.h) on real
// five-patch layouts of synthetic flat slices: it must never leave a layout
// with a sliver corner worse than it had, and it must still smooth where a
// plain Laplacian does no harm.
#include <gtest/gtest.h>

#include <algorithm>

#include "skeleton2d/boundary_curve.h"
#include "skeleton2d/corners.h"
#include "skeleton2d/five_patch_layout.h"
#include "skeleton2d/layout_topology.h"
#include "skeleton2d/synthetic_slices.h"
#include "sweep/smooth_layout.h"

namespace hexsweep {
namespace {

// Smallest corner sine over the layout's quads (planar slices in z = const,
// so orientation is read against +z).
double min_corner_sine(const SliceLayout& L) {
  const LayoutTopology T = layout_topology(L.resolution);
  double m = 1;
  for (int q = 0; q < T.quads.rows(); ++q)
    for (int c = 0; c < 4; ++c) {
      const Vec3 p = L.V.row(T.quads(q, c)).transpose();
      const Vec3 a = L.V.row(T.quads(q, (c + 1) % 4)).transpose() - p;
      const Vec3 b = L.V.row(T.quads(q, (c + 3) % 4)).transpose() - p;
      m = std::min(m, a.cross(b).z() / (a.norm() * b.norm()));
    }
  return m;
}

SliceLayout ellipse_layout(double a, double b, const LayoutResolution& res) {
  const SliceComponent s = test::ellipse_slice(a, b, 400);
  const BoundaryCurve c = boundary_curve(s);
  const SliceCorners k = extract_corners(c, CornerConfig{});
  return five_patch_layout(s, c, k.p, res, FivePatchConfig{});
}

TEST(SmoothLayout, ThinLensKeepsItsWorstCorner) {
  // A 15:1 lens at the resolution the finned tube's last slices get: a plain
  // Laplacian pulls Q's ends back from the tips and its tip cells become
  // slivers (measured on the finned tube: worst corner sine 0.81 -> 0.16).
  SliceLayout L = ellipse_layout(1.5, 0.1, LayoutResolution{9, 9, 2});
  const double before = min_corner_sine(L);
  ASSERT_GT(before, 0);
  const Eigen::MatrixX3d boundary_before = L.V;
  smooth_layout(L);
  // The plain Laplacian would leave 0.07 here: the quality-monotone sweeps run instead.
  EXPECT_GE(min_corner_sine(L), before - 1e-12);
  // The boundary ring is where the slice boundary is: untouched.
  const LayoutTopology T = layout_topology(L.resolution);
  for (int v : T.boundary_loop) EXPECT_EQ((L.V.row(v) - boundary_before.row(v)).norm(), 0.0);
  // Vertices stay in the slice's plane.
  EXPECT_LT(L.V.col(2).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SmoothLayout, EllipseIsSmoothedWithoutLosingItsWorstCorner) {
  // On a 2:1 ellipse the plain Laplacian is kept: the layout moves (the
  // smoothing is not switched off); its worst corner may close (0.85 -> 0.67
  // here), but never to a sliver below 30 degrees and half of what it was.
  SliceLayout L = ellipse_layout(2.0, 1.0, LayoutResolution{8, 5, 2});
  const double before = min_corner_sine(L);
  const double moved = smooth_layout(L);
  EXPECT_GT(moved, 1e-3);
  EXPECT_GE(min_corner_sine(L), std::min(0.5, 0.5 * before) - 1e-12);
  EXPECT_LT(L.V.col(2).cwiseAbs().maxCoeff(), 1e-12);
  const LayoutTopology T = layout_topology(L.resolution);
  for (size_t c = 0; c < 4; ++c)
    EXPECT_EQ((L.inner_corners[c] - Vec3(L.V.row(T.inner_corner[c]).transpose())).norm(), 0.0);
}

}  // namespace
}  // namespace hexsweep
