// Base complex on hand-built meshes whose answers are known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "hex_test_meshes.h"
#include "mesh/error.h"
#include "quality/base_complex_edges.h"
#include "quality/block_conflicts.h"
#include "quality/compute_base_complex.h"
#include "quality/hex_faces.h"

using namespace hexsweep;

namespace {

struct Counts {
  int interior_edges = 0, boundary_edges = 0;
  std::map<int, int> interior_by_valence, boundary_by_valence;
  std::set<int> interior_curves, boundary_curves;
};

Counts count(const BaseComplex& bc) {
  Counts c;
  for (size_t s = 0; s < bc.singular_edges.size(); ++s) {
    if (bc.singular_edge_boundary[s]) {
      ++c.boundary_edges;
      ++c.boundary_by_valence[bc.singular_edge_valence[s]];
      c.boundary_curves.insert(bc.singular_edge_curve[s]);
    } else {
      ++c.interior_edges;
      ++c.interior_by_valence[bc.singular_edge_valence[s]];
      c.interior_curves.insert(bc.singular_edge_curve[s]);
    }
  }
  return c;
}

// The blocks tile the mesh, and every grid cell is a mesh hex of its block, with
// the grid's (i, j, k) order giving a positively oriented hex.
void expect_tiling(const HexMesh& mesh, const BaseComplex& bc) {
  ASSERT_EQ(bc.hex_block.size(), mesh.H.rows());
  std::map<std::vector<int>, int> hex_of;  // sorted vertex set -> hex
  for (int h = 0; h < mesh.H.rows(); ++h) {
    std::vector<int> key(8);
    for (int k = 0; k < 8; ++k) key[size_t(k)] = mesh.H(h, k);
    std::sort(key.begin(), key.end());
    hex_of[key] = h;
  }
  std::vector<int> covered(size_t(mesh.H.rows()), 0);
  for (size_t b = 0; b < bc.blocks.size(); ++b) {
    const BaseComplexBlock& B = bc.blocks[b];
    ASSERT_EQ(size_t(B.a * B.b * B.c), B.hexes.size()) << "block " << b;
    ASSERT_EQ(B.grid.size(), size_t((B.a + 1) * (B.b + 1) * (B.c + 1)));
    for (int h : B.hexes) EXPECT_EQ(bc.hex_block[h], int(b));
    for (int k = 0; k < B.c; ++k)
      for (int j = 0; j < B.b; ++j)
        for (int i = 0; i < B.a; ++i) {
          const int ids[8] = {B.vertex(i, j, k),         B.vertex(i + 1, j, k),     B.vertex(i + 1, j + 1, k),
                              B.vertex(i, j + 1, k),     B.vertex(i, j, k + 1),     B.vertex(i + 1, j, k + 1),
                              B.vertex(i + 1, j + 1, k + 1), B.vertex(i, j + 1, k + 1)};
          std::vector<int> key(ids, ids + 8);
          std::sort(key.begin(), key.end());
          auto it = hex_of.find(key);
          ASSERT_NE(it, hex_of.end()) << "block " << b << " cell " << i << " " << j << " " << k;
          EXPECT_EQ(bc.hex_block[it->second], int(b));
          ++covered[size_t(it->second)];
          const Vec3 p0 = mesh.V.row(ids[0]), p1 = mesh.V.row(ids[1]), p3 = mesh.V.row(ids[3]),
                     p4 = mesh.V.row(ids[4]);
          EXPECT_GT((p1 - p0).cross(p3 - p0).dot(p4 - p0), 0.0) << "grid of block " << b << " is left-handed";
        }
  }
  for (int h = 0; h < mesh.H.rows(); ++h) EXPECT_EQ(covered[size_t(h)], 1) << "hex " << h;
}

std::multiset<std::array<int, 3>> block_shapes(const BaseComplex& bc) {
  std::multiset<std::array<int, 3>> s;
  for (const auto& b : bc.blocks) {
    std::array<int, 3> d{b.a, b.b, b.c};
    std::sort(d.begin(), d.end());
    s.insert(d);
  }
  return s;
}

// Renumbers vertices and hexes at random and re-labels every hex's nodes by a
// random rotation of the cube (orientation preserving), so block extraction
// cannot lean on a tidy numbering.
HexMesh scramble(const HexMesh& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<int> vp(size_t(m.V.rows())), hp(size_t(m.H.rows()));
  std::iota(vp.begin(), vp.end(), 0);
  std::iota(hp.begin(), hp.end(), 0);
  std::shuffle(vp.begin(), vp.end(), rng);
  std::shuffle(hp.begin(), hp.end(), rng);
  // Generators of the rotation group of the cube, as node permutations
  // new_node[k] = old_node[perm[k]]: quarter turn about z and about x.
  const int rz[8] = {1, 2, 3, 0, 5, 6, 7, 4};
  const int rx[8] = {3, 2, 6, 7, 0, 1, 5, 4};
  HexMesh out;
  out.V.resize(m.V.rows(), 3);
  for (int v = 0; v < m.V.rows(); ++v) out.V.row(vp[size_t(v)]) = m.V.row(v);
  out.H.resize(m.H.rows(), 8);
  for (int h = 0; h < m.H.rows(); ++h) {
    std::array<int, 8> n;
    for (int k = 0; k < 8; ++k) n[size_t(k)] = vp[size_t(m.H(h, k))];
    const int turns = int(rng() % 7);
    for (int t = 0; t < turns; ++t) {
      const int* perm = (rng() % 2) ? rz : rx;
      std::array<int, 8> r;
      for (int k = 0; k < 8; ++k) r[size_t(k)] = n[size_t(perm[k])];
      n = r;
    }
    for (int k = 0; k < 8; ++k) out.H(hp[size_t(h)], k) = n[size_t(k)];
  }
  return out;
}

double corner0_volume(const HexMesh& m, int h) {
  const Vec3 p0 = m.V.row(m.H(h, 0)), p1 = m.V.row(m.H(h, 1)), p3 = m.V.row(m.H(h, 3)), p4 = m.V.row(m.H(h, 4));
  return (p1 - p0).cross(p3 - p0).dot(p4 - p0);
}

}  // namespace

TEST(BaseComplex, StructuredBoxIsOneBlockWithoutInteriorSingularity) {
  const HexMesh m = test::structured_box(3, 4, 5);
  const BaseComplex bc = compute_base_complex(m);
  const Counts c = count(bc);
  EXPECT_EQ(c.interior_edges, 0);
  // Boundary edges of valence != 2 are the box's 12 convex edges (valence 1).
  EXPECT_EQ(c.boundary_edges, 4 * (3 + 4 + 5));
  EXPECT_EQ(c.boundary_by_valence.size(), 1u);
  EXPECT_EQ(c.boundary_by_valence.at(1), 48);
  EXPECT_EQ(bc.singular_curves, 12);
  EXPECT_EQ(bc.singular_nodes.size(), 8u);
  EXPECT_EQ(bc.sheet_faces.rows(), 0);
  EXPECT_EQ(bc.seam_sheets, 0);
  ASSERT_EQ(bc.blocks.size(), 1u);
  EXPECT_EQ(bc.blocks[0].a, 3);  // hex 0's node 0->1 is +x, 0->3 is +y, 0->4 is +z
  EXPECT_EQ(bc.blocks[0].b, 4);
  EXPECT_EQ(bc.blocks[0].c, 5);
  EXPECT_EQ(bc.blocks[0].vertex(0, 0, 0), m.H(0, 0));
  expect_tiling(m, bc);
}

TEST(BaseComplex, OGridCylinderHasFiveBlocksAndFourValence3Curves) {
  const HexMesh m = test::ogrid_cylinder(4, 2, 3);
  for (int h = 0; h < m.H.rows(); ++h) ASSERT_GT(corner0_volume(m, h), 0.0) << "builder made hex " << h;
  const BaseComplex bc = compute_base_complex(m);
  const Counts c = count(bc);
  EXPECT_EQ(c.interior_edges, 4 * 3);
  EXPECT_EQ(c.interior_by_valence.at(3), 12);
  EXPECT_EQ(c.interior_curves.size(), 4u);
  // The two rim circles (valence 1) are closed curves without nodes.
  EXPECT_EQ(c.boundary_edges, 2 * 16);
  EXPECT_EQ(c.boundary_by_valence.at(1), 32);
  EXPECT_EQ(c.boundary_curves.size(), 2u);
  EXPECT_EQ(bc.singular_curves, 6);
  EXPECT_EQ(bc.singular_nodes.size(), 8u);
  ASSERT_EQ(bc.blocks.size(), 5u);
  EXPECT_EQ(block_shapes(bc), (std::multiset<std::array<int, 3>>{
                                  {3, 4, 4}, {2, 3, 4}, {2, 3, 4}, {2, 3, 4}, {2, 3, 4}}));
  expect_tiling(m, bc);
}

TEST(BaseComplex, ScrambledNumberingGivesTheSameBlocks) {
  const HexMesh ref = test::ogrid_cylinder(3, 2, 2);
  const auto shapes = block_shapes(compute_base_complex(ref));
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const HexMesh m = scramble(ref, seed);
    for (int h = 0; h < m.H.rows(); ++h) ASSERT_GT(corner0_volume(m, h), 0.0);
    const BaseComplex bc = compute_base_complex(m);
    EXPECT_EQ(bc.blocks.size(), 5u) << "seed " << seed;
    EXPECT_EQ(block_shapes(bc), shapes) << "seed " << seed;
    EXPECT_EQ(bc.singular_curves, 6);
    expect_tiling(m, bc);
  }
}

TEST(BaseComplex, FiveSectorsAroundAValence5Edge) {
  const HexMesh m = test::sector_star(5, 2, 2);
  for (int h = 0; h < m.H.rows(); ++h) ASSERT_GT(corner0_volume(m, h), 0.0) << "builder made hex " << h;
  const BaseComplex bc = compute_base_complex(m);
  const Counts c = count(bc);
  EXPECT_EQ(c.interior_edges, 2);
  EXPECT_EQ(c.interior_by_valence.at(5), 2);
  EXPECT_EQ(c.interior_curves.size(), 1u);
  // Boundary: 5 vertical corner edges and both rims are convex (valence 1); the
  // rim curves are split at the 10 polygon corners.
  EXPECT_EQ(c.boundary_by_valence.size(), 1u);
  EXPECT_EQ(c.boundary_edges, 5 * 2 + 2 * 5 * 4);
  EXPECT_EQ(c.boundary_curves.size(), 5u + 10u);
  EXPECT_EQ(bc.singular_nodes.size(), 10u + 2u);
  ASSERT_EQ(bc.blocks.size(), 5u);
  for (const auto& b : bc.blocks) EXPECT_EQ(b.a * b.b * b.c, 8);
  EXPECT_EQ(block_shapes(bc), (std::multiset<std::array<int, 3>>{
                                  {2, 2, 2}, {2, 2, 2}, {2, 2, 2}, {2, 2, 2}, {2, 2, 2}}));
  expect_tiling(m, bc);
}

TEST(BaseComplex, ThreeSectorsGiveAValence3Edge) {
  const HexMesh m = test::sector_star(3, 1, 3);
  const BaseComplex bc = compute_base_complex(m);
  const Counts c = count(bc);
  EXPECT_EQ(c.interior_by_valence.at(3), 3);
  EXPECT_EQ(c.interior_curves.size(), 1u);
  EXPECT_EQ(bc.blocks.size(), 3u);
  expect_tiling(m, bc);
}

TEST(BaseComplex, ConcaveBoundaryEdgeOfValence3CutsTheLShape) {
  const HexMesh m = test::l_shape(2, 2);
  const BaseComplex bc = compute_base_complex(m);
  const Counts c = count(bc);
  EXPECT_EQ(c.interior_edges, 0);
  EXPECT_EQ(c.boundary_by_valence.at(3), 2);  // the concave edge, 2 layers
  ASSERT_EQ(bc.blocks.size(), 3u);
  EXPECT_EQ(block_shapes(bc), (std::multiset<std::array<int, 3>>{{2, 2, 2}, {2, 2, 2}, {2, 2, 2}}));
  expect_tiling(m, bc);
}

TEST(BaseComplex, RingWithoutSingularityIsCutIntoPatchableCuboids) {
  const HexMesh m = test::square_ring(8, 2);
  for (int h = 0; h < m.H.rows(); ++h) ASSERT_GT(corner0_volume(m, h), 0.0);
  const BaseComplex bc = compute_base_complex(m);
  EXPECT_EQ(count(bc).interior_edges, 0);
  // One seam makes the ring a cuboid glued to itself, which no solver takes as
  // a patch (MFEM needs 8 distinct corners, and distinct edges with distinct
  // end points), so it is cut until it is a valid multipatch: at least three
  // blocks around the ring, every cut a 2 x 2 cross-section.
  EXPECT_GE(bc.seam_sheets, 3);
  EXPECT_EQ(bc.blocks.size(), size_t(bc.seam_sheets));
  EXPECT_EQ(bc.sheet_faces.rows(), 4 * bc.seam_sheets);
  int around = 0;
  for (const BaseComplexBlock& b : bc.blocks) {
    std::array<int, 3> d{b.a, b.b, b.c};
    std::sort(d.begin(), d.end());
    EXPECT_EQ(d[0], 2);  // a 2 x 2 cross-section (cuts 2, 3 or more cells long)
    EXPECT_EQ(d[1], 2);
    around += d[2];
    std::set<int> corners;
    for (int n = 0; n < 8; ++n) corners.insert(b.vertex(n & 1 ? b.a : 0, n & 2 ? b.b : 0, n & 4 ? b.c : 0));
    EXPECT_EQ(corners.size(), 8u);
  }
  EXPECT_EQ(around, 8);
  EXPECT_FALSE(multipatch_conflict(bc.blocks).has_value());
  expect_tiling(m, bc);
}

TEST(BlockConflicts, FindsGluedCornersAndEdgesWithTheSameEnds) {
  // A 1 x 1 x 2 block whose top layer is its bottom layer: glued to itself.
  BaseComplexBlock glued;
  glued.a = 1, glued.b = 1, glued.c = 2;
  glued.grid.resize(12);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) glued.grid[size_t(i + 2 * (j + 2 * k))] = i + 2 * j + 4 * (k % 2);
  const auto c = multipatch_conflict({glued});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->block, 0);
  EXPECT_EQ(c->direction, 2);
  // Two blocks whose edges along z run between the same two vertices but
  // through different middle vertices: cut along z.
  BaseComplexBlock p, q;
  p.a = q.a = 1, p.b = q.b = 1, p.c = q.c = 2;
  p.grid = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  q.grid = {0, 1, 2, 3, 14, 15, 16, 17, 8, 9, 10, 11};
  const auto d = multipatch_conflict({p, q});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->direction, 2);
  // Sharing the face at z = 0 only is a valid multipatch.
  q.grid = {0, 1, 2, 3, 14, 15, 16, 17, 18, 19, 20, 21};
  EXPECT_FALSE(multipatch_conflict({p, q}).has_value());
}

TEST(BaseComplex, RejectsNonConformingMeshes) {
  HexMesh m = test::structured_box(1, 1, 2);
  // A third hex on the face between the two: shares 4 vertices with both.
  HexMesh bad = m;
  bad.H.conservativeResize(3, 8);
  bad.V.conservativeResize(m.V.rows() + 4, 3);
  for (int k = 0; k < 4; ++k) bad.V.row(m.V.rows() + k) = m.V.row(m.H(0, 4 + k)) + Eigen::RowVector3d(5, 0, 0);
  for (int k = 0; k < 4; ++k) {
    bad.H(2, k) = m.H(0, 4 + k);
    bad.H(2, 4 + k) = int(m.V.rows()) + k;
  }
  EXPECT_THROW(compute_base_complex(bad), InputError);
  HexMesh repeated = m;
  repeated.H(1, 7) = repeated.H(1, 6);
  EXPECT_THROW(compute_base_complex(repeated), InputError);
  HexMesh range = m;
  range.H(0, 0) = int(m.V.rows());
  EXPECT_THROW(compute_base_complex(range), InputError);
}

TEST(HexFaces, CountsAndBoundaryOfABox) {
  const HexMesh m = test::structured_box(2, 3, 4);
  const HexFaces F = hex_faces(m);
  // Faces: interior + boundary; edges of a 2 x 3 x 4 grid.
  EXPECT_EQ(F.faces.rows(), 3 * 3 * 4 + 2 * 4 * 4 + 2 * 3 * 5);
  EXPECT_EQ(F.edges.rows(), 2 * 4 * 5 + 3 * 3 * 5 + 4 * 3 * 4);
  const HexBoundary B = hex_boundary(F);
  EXPECT_EQ(B.quads.rows(), 2 * (2 * 3 + 3 * 4 + 2 * 4));
  // Outward: the normal of every boundary quad points away from the box centre.
  const Vec3 centre(0.5, 0.5, 0.5);
  double area = 0;
  for (int q = 0; q < B.quads.rows(); ++q) {
    const Vec3 a = m.V.row(B.quads(q, 0)), b = m.V.row(B.quads(q, 1)), c = m.V.row(B.quads(q, 2)),
               d = m.V.row(B.quads(q, 3));
    const Vec3 n = 0.5 * (c - a).cross(d - b);
    EXPECT_GT(n.dot(0.25 * (a + b + c + d) - centre), 0.0);
    area += n.norm();
    EXPECT_EQ(F.face_hex(B.face[q], 0), B.hex[q]);
  }
  EXPECT_NEAR(area, 6.0, 1e-12);
  // Valences: interior edges 4, boundary face edges 2, box edges 1.
  std::map<std::pair<int, int>, int> by;  // (boundary, valence) -> count
  for (int e = 0; e < F.edges.rows(); ++e) ++by[{F.edge_boundary[e], F.edge_valence[e]}];
  EXPECT_EQ(by[std::make_pair(0, 4)], 2 * (2 * 3) + 3 * (1 * 3) + 4 * (1 * 2));  // x, y, z edges
  EXPECT_EQ(by[std::make_pair(1, 1)], 4 * (2 + 3 + 4));
  EXPECT_EQ(by.size(), 3u);
  // The local face -> edge table matches hex_topology.
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) {
      const int e = hex_face_edges()[f][k];
      const int a = hex_topology::faces[f][k], b = hex_topology::faces[f][(k + 1) % 4];
      const bool same = (hex_topology::edges[e][0] == a && hex_topology::edges[e][1] == b) ||
                        (hex_topology::edges[e][0] == b && hex_topology::edges[e][1] == a);
      EXPECT_TRUE(same) << f << " " << k;
    }
  // Faces around each edge: as many as hexes inside, one more on the boundary.
  for (int e = 0; e < F.edges.rows(); ++e)
    EXPECT_EQ(F.edge_face_offset[size_t(e) + 1] - F.edge_face_offset[size_t(e)],
              F.edge_valence[e] + F.edge_boundary[e]);
}

TEST(BaseComplexEdges, BoxAndOGrid) {
  EXPECT_EQ(base_complex_edges(compute_base_complex(test::structured_box(2, 3, 4))).size(), 12u);
  // O-grid cylinder: per cap 4 inner-square, 4 radial and 4 rim edges; 8 vertical.
  const HexMesh m = test::ogrid_cylinder(4, 2, 3);
  const auto edges = base_complex_edges(compute_base_complex(m));
  EXPECT_EQ(edges.size(), 2u * 12u + 8u);
  int vertical = 0;
  for (const auto& e : edges) {
    const double dz = std::abs(m.V(e.back(), 2) - m.V(e.front(), 2));
    if (dz > 0.5) {
      ++vertical;
      EXPECT_EQ(e.size(), 4u);  // 3 layers
    }
  }
  EXPECT_EQ(vertical, 8);
}

TEST(BaseComplex, TwistedRingIsCutIntoCuboids) {
  const HexMesh m = test::twisted_ring(8, 2);
  const BaseComplex bc = compute_base_complex(m);
  EXPECT_EQ(count(bc).interior_edges, 0);
  // Cross-section seams until the blocks are a valid multipatch (one seam
  // would leave a cuboid glued to itself with a quarter turn).
  EXPECT_GE(bc.seam_sheets, 2);
  EXPECT_EQ(bc.blocks.size(), size_t(bc.seam_sheets));
  EXPECT_FALSE(multipatch_conflict(bc.blocks).has_value());
  // Topology only (the twisted geometry is not a valid embedding): every hex in
  // exactly one block, and block cells are mesh hexes.
  size_t total = 0;
  for (const auto& b : bc.blocks) total += b.hexes.size();
  EXPECT_EQ(total, size_t(m.H.rows()));
}
