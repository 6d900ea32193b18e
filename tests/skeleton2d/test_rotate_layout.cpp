// Renumbering a five-patch layout from another corner (skeleton2d/rotate_layout.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "skeleton2d/rotate_layout.h"

namespace hexsweep {
namespace {

SliceLayout grid_layout(const LayoutResolution& res) {
  const LayoutTopology t = layout_topology(res);
  SliceLayout L;
  L.resolution = res;
  L.V.resize(t.vertex_count, 3);
  L.uv.resize(t.vertex_count, 2);
  for (int v = 0; v < t.vertex_count; ++v) {
    L.V.row(v) << v, 2 * v, 3 * v;  // distinct rows to follow the vertices
    L.uv.row(v) << v, -v;
  }
  for (int c = 0; c < 4; ++c) {
    L.boundary_corners[size_t(c)] = L.V.row(t.boundary_corner[size_t(c)]).transpose();
    L.inner_corners[size_t(c)] = L.V.row(t.inner_corner[size_t(c)]).transpose();
  }
  return L;
}

// Quads as sets of positions' first coordinate, each in cyclic order from its smallest.
std::set<std::array<int, 4>> quads_of(const SliceLayout& L) {
  const LayoutTopology t = layout_topology(L.resolution);
  std::set<std::array<int, 4>> out;
  for (int q = 0; q < t.quads.rows(); ++q) {
    std::array<int, 4> a;
    for (int c = 0; c < 4; ++c) a[size_t(c)] = int(L.V(t.quads(q, c), 0));
    std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
    out.insert(a);
  }
  return out;
}

TEST(RotateLayout, AQuarterTurnKeepsEveryQuadAndItsOrientation) {
  const SliceLayout L = grid_layout({5, 3, 2});
  const auto before = quads_of(L);
  for (int q = 1; q < 4; ++q) {
    const SliceLayout R = rotate_layout(L, q);
    EXPECT_EQ(R.resolution.n_u, q % 2 ? 3 : 5);
    EXPECT_EQ(R.resolution.n_v, q % 2 ? 5 : 3);
    EXPECT_EQ(quads_of(R), before) << "turn " << q;
    const LayoutTopology t = layout_topology(R.resolution);
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(R.boundary_corners[size_t(c)], L.boundary_corners[size_t((c + q) % 4)]);
      // The renumbered corner vertex holds that corner's position.
      EXPECT_EQ(Vec3(R.V.row(t.boundary_corner[size_t(c)]).transpose()), R.boundary_corners[size_t(c)]);
      EXPECT_EQ(Vec3(R.V.row(t.inner_corner[size_t(c)]).transpose()), R.inner_corners[size_t(c)]);
    }
  }
}

TEST(RotateLayout, FourQuarterTurnsAreTheIdentity) {
  const SliceLayout L = grid_layout({4, 2, 1});
  SliceLayout R = L;
  for (int k = 0; k < 4; ++k) R = rotate_layout(R, 1);
  EXPECT_EQ(R.resolution, L.resolution);
  EXPECT_EQ((R.V - L.V).cwiseAbs().maxCoeff(), 0.0);
  const std::vector<int> ids = rotated_vertex_ids({4, 2, 1}, 2);
  const SliceLayout R2 = rotate_layout(L, 2);
  for (size_t v = 0; v < ids.size(); ++v) EXPECT_EQ(R2.V(Eigen::Index(v), 0), L.V(ids[v], 0));
}

}  // namespace
}  // namespace hexsweep
