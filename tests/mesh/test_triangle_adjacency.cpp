// Per-triangle neighbours, unit normals and areas (mesh/triangle_adjacency.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh/triangle_adjacency.h"

using namespace hexsweep;

namespace {

// The corner tetrahedron (0,0,0), e_x, e_y, e_z, outward oriented.
SurfaceMesh corner_tetrahedron() {
  SurfaceMesh s;
  s.V.resize(4, 3);
  s.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  s.F.resize(4, 3);
  s.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return s;
}

bool shares_edge(const SurfaceMesh& s, int f, int k, int g) {
  const int a = s.F(f, k), b = s.F(f, (k + 1) % 3);
  int hits = 0;
  for (int j = 0; j < 3; ++j) hits += s.F(g, j) == a || s.F(g, j) == b;
  return hits == 2;
}

}  // namespace

TEST(TriangleAdjacency, ClosedSurfaceHasOneNeighbourPerEdgeInEdgeOrder) {
  const SurfaceMesh s = corner_tetrahedron();
  const auto n = triangle_neighbours(s);
  ASSERT_EQ(n.size(), 4u);
  for (int f = 0; f < 4; ++f) {
    ASSERT_EQ(n[size_t(f)].size(), 3u) << "triangle " << f;
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(shares_edge(s, f, k, n[size_t(f)][size_t(k)])) << f << " edge " << k;
  }
}

TEST(TriangleAdjacency, BoundaryEdgesHaveNoneAndNonManifoldEdgesAll) {
  // Three triangles on the edge (0, 1) (a book of three pages), one more on
  // the free edge (1, 2) of the first.
  SurfaceMesh s;
  s.V.resize(6, 3);
  s.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1, 1.5, 1, 0;
  s.F.resize(4, 3);
  s.F << 0, 1, 2, 1, 0, 3, 0, 1, 4, 2, 1, 5;
  const auto n = triangle_neighbours(s);
  std::vector<int> first = n[0];
  std::sort(first.begin(), first.end());
  EXPECT_EQ(first, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(n[1].size(), 2u);  // both other pages, its other edges are free
  EXPECT_EQ(n[3], (std::vector<int>{0}));
}

TEST(TriangleAdjacency, NormalsAreUnitAndOutwardAreasExact) {
  const SurfaceMesh s = corner_tetrahedron();
  const auto normal = unit_triangle_normals(s);
  const Vec3 centre(0.25, 0.25, 0.25);
  for (int f = 0; f < 4; ++f) {
    EXPECT_NEAR(normal[size_t(f)].norm(), 1.0, 1e-15);
    const Vec3 on_face = s.V.row(s.F(f, 0));
    EXPECT_GT(normal[size_t(f)].dot(on_face - centre), 0) << "triangle " << f << " points inwards";
  }
  EXPECT_NEAR(triangle_area(s, 3), std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(triangles_area(s, {0, 1}), 1.0, 1e-15);
  EXPECT_NEAR(surface_area(s), 1.5 + std::sqrt(3.0) / 2, 1e-14);

  SurfaceMesh flat = s;
  flat.V.row(2) = Vec3(2, 0, 0);  // triangle 0 = (0,0,0), (2,0,0), (1,0,0): on a line
  EXPECT_TRUE(unit_triangle_normals(flat)[0].isZero());
  EXPECT_EQ(triangle_area(flat, 0), 0.0);
}
