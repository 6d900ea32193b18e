// Padded sweep ends (sweep/padded_end.h): the layout's reference embedding, the
// nested end-block disks, and the topology and validity of padded stacks on
// analytic cylinder layouts.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "mesh/error.h"
#include "optimize/hex_objective.h"
#include "optimize/hex_structure.h"
#include "quality/compute_base_complex.h"
#include "sweep/assemble_hexes.h"
#include "sweep/padded_end.h"
#include "synthetic_layouts.h"

namespace hexsweep {
namespace {

// Reference coordinates of layout vertex v, restated from the LayoutTopology
// numbering: Q vertex (i, j) at (i, j), ring-r vertex at `along` cells from
// corner c on the square [-r, n_u + r] x [-r, n_v + r].
Eigen::Vector2d reference(const LayoutTopology& t, int v) {
  const int patch = t.vertex_label(v, 0), a = t.vertex_label(v, 1), r = t.vertex_label(v, 2);
  const double nu = t.resolution.n_u, nv = t.resolution.n_v;
  if (patch == 0) return {a, r};
  switch (patch - 1) {
    case 0: return {-r + a * (nu + 2 * r) / nu, -r};
    case 1: return {nu + r, -r + a * (nv + 2 * r) / nv};
    case 2: return {nu + r - a * (nu + 2 * r) / nu, nv + r};
    default: return {-r, nv + r - a * (nv + 2 * r) / nv};
  }
}

int count_non_positive(const HexMesh& m) {
  int bad = 0;
  for (int h = 0; h < m.H.rows(); ++h) bad += hex_quality(m, h) <= 0;
  return bad;
}

int single_hex_boundary_edges(const HexMesh& m) {
  const HexStructure s = hex_structure(m);
  int n = 0;
  for (size_t e = 0; e < s.edges.size(); ++e) n += s.edge_on_boundary[e] && s.edge_valence[e] == 1;
  return n;
}

TEST(LayoutPoint, ReproducesEveryLayoutVertex) {
  const LayoutResolution res{5, 3, 2};
  const LayoutTopology topo = layout_topology(res);
  const SliceLayout L = testing::tube_layouts(testing::cylinder_spec(), res, 1, 0.5, 0.5)[0];
  for (int v = 0; v < topo.vertex_count; ++v) {
    const Eigen::Vector2d x = reference(topo, v);
    EXPECT_LT((layout_point(L, topo, x.x(), x.y()) - L.V.row(v).transpose()).norm(), 1e-12) << "vertex " << v;
  }
}

TEST(EndBlockDisk, NestedDisksAreUnfoldedGridsInsideTheirRing) {
  const LayoutResolution res{6, 4, 3};
  const LayoutTopology topo = layout_topology(res);
  // A cylinder section of radius 1 in the plane z = 2 (normal +z).
  const SliceLayout L = testing::tube_layouts(testing::cylinder_spec(1.0, 4.0), res, 1, 0.5, 0.5)[0];
  for (int t = 0; t <= res.n_ring; ++t) {
    SCOPED_TRACE(t);
    const Eigen::MatrixX3d D = end_block_disk(L, topo, t);
    ASSERT_EQ(D.rows(), (res.n_u + 1) * (res.n_v + 1));
    for (int k = 0; k < topo.loop_length(); ++k)
      EXPECT_EQ(D.row(topo.perimeter[size_t(k)]), L.V.row(topo.ring_id(t, k)));
    for (int g = 0; g < D.rows(); ++g) {
      EXPECT_NEAR(D(g, 2), 2.0, 1e-12);
      EXPECT_LE(D.row(g).head<2>().norm(), 1.0 + 1e-12);
      if (t == 0) {
        EXPECT_LT((D.row(g) - L.V.row(g)).norm(), 1e-15);
      }
    }
    for (int b = 0; b < res.n_v; ++b)
      for (int a = 0; a < res.n_u; ++a) {
        const Vec3 p0 = D.row(topo.inner_id(a, b)), p1 = D.row(topo.inner_id(a + 1, b));
        const Vec3 p2 = D.row(topo.inner_id(a + 1, b + 1)), p3 = D.row(topo.inner_id(a, b + 1));
        // Both triangle splits counter-clockwise about +z: the cell is convex and unfolded.
        for (const auto& tri : {std::array<Vec3, 3>{p0, p1, p2}, std::array<Vec3, 3>{p0, p2, p3},
                                std::array<Vec3, 3>{p0, p1, p3}, std::array<Vec3, 3>{p1, p2, p3}})
          EXPECT_GT((tri[1] - tri[0]).cross(tri[2] - tri[0]).z(), 0) << "cell " << a << "," << b;
      }
  }
}

TEST(JoinLayouts, PaddedEndsGiveEveryRimEdgeTwoHexes) {
  const LayoutResolution res{4, 3, 2};
  const LayoutTopology topo = layout_topology(res);
  const auto layers = testing::tube_layouts(testing::cylinder_spec(), res, 14, 0.0, 1.0);
  const int nq = int(topo.quads.rows()), block = res.n_u * res.n_v * res.n_ring;

  const SweepHexes plain = join_layouts(layers);
  EXPECT_EQ(single_hex_boundary_edges(plain.mesh), 2 * topo.loop_length());  // the two rim loops
  EXPECT_EQ(compute_base_complex(plain.mesh).blocks.size(), 5u);

  const SweepHexes both = join_layouts(layers, {true, true});
  EXPECT_EQ(both.n_w, 13);
  EXPECT_EQ(both.body_layers, 13 - 2 * res.n_ring);
  EXPECT_EQ(both.mesh.H.rows(), both.body_layers * nq + 2 * block);
  EXPECT_EQ((both.hex_patch.array() == 5).count(), block);
  EXPECT_EQ((both.hex_patch.array() == 6).count(), block);
  EXPECT_EQ(count_non_positive(both.mesh), 0);
  EXPECT_EQ(single_hex_boundary_edges(both.mesh), 0);
  EXPECT_EQ(compute_base_complex(both.mesh).blocks.size(), 7u);
  ASSERT_EQ(both.corner_vertices.size(), 8u);
  // The end block reaches the end layouts: its far disk is the first / last layout's disk.
  EXPECT_NEAR(both.mesh.V.col(2).minCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(both.mesh.V.col(2).maxCoeff(), 4.0, 1e-12);

  const SweepHexes one = join_layouts(layers, {false, true});
  EXPECT_EQ(count_non_positive(one.mesh), 0);
  EXPECT_EQ(single_hex_boundary_edges(one.mesh), topo.loop_length());  // the min rim only
  EXPECT_EQ(compute_base_complex(one.mesh).blocks.size(), 6u);

  // Against the sweep (clockwise layouts) the padded stack is flipped as a whole.
  auto reversed = layers;
  std::reverse(reversed.begin(), reversed.end());
  const SweepHexes flipped = join_layouts(reversed, {true, true});
  EXPECT_TRUE(flipped.flipped);
  EXPECT_EQ(count_non_positive(flipped.mesh), 0);
}

TEST(JoinLayouts, PaddingNeedsLayers) {
  const LayoutResolution res{4, 4, 3};
  const auto layers = testing::tube_layouts(testing::cylinder_spec(), res, 8, 0.0, 1.0);  // 7 layers
  EXPECT_THROW(join_layouts(layers, {true, true}), ConfigError);
  EXPECT_NO_THROW(join_layouts(layers, {false, true}));
}

}  // namespace
}  // namespace hexsweep
