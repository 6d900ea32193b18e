// The global barrier untangler (optimize/untangle_hex_mesh.h) on deliberately
// tangled hex meshes: interior folds with a fixed boundary, and folds at a
// boundary that must slide on a curved surface to open them.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "../quality/hex_test_meshes.h"
#include "geometry/surface_projector.h"
#include "optimize/hex_objective.h"
#include "optimize/hex_structure.h"
#include "optimize/optimize_hex_mesh.h"
#include "optimize/untangle_hex_mesh.h"
#include "shapes/procedural.h"

namespace hexsweep {
namespace {

int inverted(const HexMesh& m) {
  int n = 0;
  for (int h = 0; h < m.H.rows(); ++h) n += hex_quality(m, h) <= 0;
  return n;
}

double min_quality(const HexMesh& m) {
  double q = 1;
  for (int h = 0; h < m.H.rows(); ++h) q = std::min(q, hex_quality(m, h));
  return q;
}

// Random displacements of up to `amount` (in edge lengths) for the vertices
// `pick` selects; seeded, so the tangle is the same every run.
template <class Pick>
void tangle(HexMesh& m, double edge, double amount, unsigned seed, Pick pick) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-amount * edge, amount * edge);
  for (int v = 0; v < m.V.rows(); ++v)
    if (pick(v)) m.V.row(v) += Vec3(d(rng), d(rng), d(rng)).transpose();
}

TEST(UntangleHexMesh, InteriorFoldsWithFixedBoundary) {
  HexMesh m = test::structured_box(8, 8, 8);  // unit cube, edge 1/8
  const HexStructure s0 = hex_structure(m);
  tangle(m, 1.0 / 8, 0.9, 11, [&](int v) { return s0.mobility[size_t(v)] == VertexMobility::free; });
  const int before = inverted(m);
  ASSERT_GT(before, 20) << "the test must start tangled";
  const Eigen::MatrixX3d start = m.V;
  HexStructure s = hex_structure(m);
  for (auto& mob : s.mobility)
    if (mob != VertexMobility::free) mob = VertexMobility::fixed;
  const VertexMotion motion(m, s, nullptr);
  const UntangleResult r = untangle_hex_mesh(m, s.vertex_hexes, motion);
  std::cout << "fixed boundary: " << before << " inverted -> " << r.inverted << " in " << r.steps
            << " steps, " << r.lbfgs_iterations << " L-BFGS iterations, min SJ " << r.min_quality << "\n";
  EXPECT_EQ(r.initial_inverted, before);
  EXPECT_EQ(r.inverted, 0);
  EXPECT_EQ(inverted(m), 0);
  EXPECT_GT(min_quality(m), 0.0);
  for (int v = 0; v < m.V.rows(); ++v) {
    if (s.mobility[size_t(v)] == VertexMobility::fixed) {
      EXPECT_EQ((m.V.row(v) - start.row(v)).norm(), 0.0) << v;
    }
  }
}

TEST(UntangleHexMesh, BoundaryFoldsSlideOnACurvedSurface) {
  // O-grid cylinder of radius 1, height 2; its boundary must stay on the
  // cylinder surface while the folded boundary layer opens up.
  HexMesh m = test::ogrid_cylinder(4, 3, 8);
  m.V.col(2) *= 2.0;
  const SurfaceMesh surface = shapes::cylinder(1.0, 2.0, 256);
  const SurfaceProjector projector(surface);
  const HexStructure s0 = hex_structure(m);
  // Fold the layer next to the wall: wall vertices slide along the surface
  // (tangential moves projected back), the first interior ring moves outward
  // past them.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.25, 0.25);
  for (int v = 0; v < m.V.rows(); ++v) {
    const Vec3 p = m.V.row(v).transpose();
    const double r = std::hypot(p.x(), p.y());
    if (s0.mobility[size_t(v)] == VertexMobility::surface && r > 0.99) {
      const Vec3 t(-p.y() / r, p.x() / r, 0);
      m.V.row(v) = projector.closest(p + d(rng) * t + d(rng) * Vec3::UnitZ()).point.transpose();
    } else if (s0.mobility[size_t(v)] == VertexMobility::free && r > 0.6) {
      m.V.row(v) =
          (p + Vec3(p.x(), p.y(), 0) * (0.97 / r - 1) + Vec3(d(rng), d(rng), d(rng)) * 0.3).transpose();
    }
  }
  const int before = inverted(m);
  ASSERT_GT(before, 5) << "the test must start tangled";
  const HexStructure s = hex_structure(m);
  const VertexMotion motion(m, s, &projector);
  const UntangleResult r = untangle_hex_mesh(m, s.vertex_hexes, motion);
  std::cout << "sliding boundary: " << before << " inverted -> " << r.inverted << " in " << r.steps
            << " steps, min SJ " << r.min_quality << "\n";
  EXPECT_EQ(r.inverted, 0) << "from " << before;
  EXPECT_EQ(inverted(m), 0);
  // Every boundary vertex is still on the surface.
  for (int v = 0; v < m.V.rows(); ++v) {
    if (!s.boundary_neighbours[size_t(v)].empty()) {
      EXPECT_LT(std::sqrt(projector.squared_distance(m.V.row(v).transpose())), 1e-9) << v;
    }
  }
}

TEST(UntangleHexMesh, OptimiserCallsItWhenTheLocalSearchLeavesInversions) {
  HexMesh m = test::structured_box(6, 6, 6);
  const HexStructure s0 = hex_structure(m);
  tangle(m, 1.0 / 6, 1.2, 3, [&](int v) { return s0.mobility[size_t(v)] == VertexMobility::free; });
  ASSERT_GT(inverted(m), 10);
  OptimizeConfig cfg;
  cfg.smoothing_iterations = 0;  // leave the folds to the optimiser and untangler
  const OptimizeResult r = optimize_hex_mesh(m, nullptr, cfg);
  EXPECT_EQ(r.inverted, 0);
  EXPECT_EQ(inverted(m), 0);
  if (r.untangle_ran) {
    EXPECT_GT(r.untangle_inverted_before, 0);
    EXPECT_EQ(r.untangle_inverted_after, 0);
  }
}

// An inversion no vertex can undo (the corner hex of a box whose boundary
// and the corner hex's inner vertex are fixed, that vertex pushed outside
// the corner): the region grows once around it, removes nothing more, and
// stops growing instead of spreading over the mesh.
TEST(UntangleHexMesh, RegionStopsGrowingWhenGrowingRemovesNothing) {
  HexMesh m = test::structured_box(14, 14, 14);
  HexStructure s = hex_structure(m);
  const double h = 1.0 / 14;
  int pinned = -1;
  for (int v = 0; v < m.V.rows(); ++v)
    if ((m.V.row(v) - Eigen::RowVector3d(h, h, h)).norm() < 1e-9) pinned = v;
  ASSERT_GE(pinned, 0);
  m.V.row(pinned) = Eigen::RowVector3d(-0.3 * h, -0.3 * h, -0.3 * h);
  int free_vertices = 0;
  for (int v = 0; v < m.V.rows(); ++v) {
    auto& mob = s.mobility[size_t(v)];
    if (mob != VertexMobility::free || v == pinned) mob = VertexMobility::fixed;
    free_vertices += mob == VertexMobility::free;
  }
  const int before = inverted(m);
  ASSERT_GT(before, 0);
  const VertexMotion motion(m, s, nullptr);
  const UntangleResult r = untangle_hex_mesh(m, s.vertex_hexes, motion);
  ASSERT_FALSE(r.regions.empty());
  std::cout << "unfixable corner: " << before << " inverted -> " << r.inverted << ", regions";
  for (const UntangleRegion& g : r.regions) std::cout << " " << g.movable_vertices;
  std::cout << " of " << free_vertices << " free vertices\n";
  EXPECT_GE(r.inverted, 1);  // the corner hex cannot be opened
  EXPECT_LE(r.inverted, before);
  EXPECT_EQ(r.regions.size(), 2u);
  EXPECT_LT(r.regions.back().movable_vertices, free_vertices / 4);
  EXPECT_EQ(r.movable_vertices, r.regions.back().movable_vertices);
}

// The local search never adds an inverted hex around the vertex it moves,
// even where raising an inverted hex's quality would fold a neighbour. The
// passes after an untangler stopped early (2 short steps, many hexes left
// barely positive) must not end with more inverted than it left: with the
// minimum alone deciding, seed 9 went 1 -> 5.
TEST(OptimizeHexMesh, LocalSearchNeverAddsInvertedHexes) {
  int untangler_ran = 0;
  for (unsigned seed = 1; seed < 30; ++seed) {
    HexMesh m = test::structured_box(6, 6, 6);
    const HexStructure s0 = hex_structure(m);
    tangle(m, 1.0 / 6, 0.7, seed, [&](int v) { return s0.mobility[size_t(v)] == VertexMobility::free; });
    OptimizeConfig cfg;
    cfg.smoothing_iterations = 0;
    cfg.untangle_config.max_steps = 2;
    cfg.untangle_config.iterations_per_step = 5;
    cfg.untangle_config.max_region_growths = 0;
    const OptimizeResult r = optimize_hex_mesh(m, nullptr, cfg);
    EXPECT_EQ(r.inverted, inverted(m));
    if (!r.untangle_ran) continue;
    ++untangler_ran;
    EXPECT_LE(r.inverted, r.untangle_inverted_after) << "seed " << seed;
  }
  EXPECT_GT(untangler_ran, 20) << "the local search alone must leave inversions for this test";
}

// The time limit: no untangler step and no optimiser phase starts after it;
// the mesh is then what they had (here: untouched), and the result says so.
TEST(UntangleHexMesh, StopsAtTheDeadlineWithWhatItHas) {
  HexMesh m = test::structured_box(6, 6, 6);
  const HexStructure s0 = hex_structure(m);
  tangle(m, 1.0 / 6, 0.9, 11, [&](int v) { return s0.mobility[size_t(v)] == VertexMobility::free; });
  const int before = inverted(m);
  ASSERT_GT(before, 0);
  const Eigen::MatrixX3d start = m.V;
  const HexStructure s = hex_structure(m);
  const VertexMotion motion(m, s, nullptr);
  UntangleConfig config;
  config.deadline = Deadline::in_seconds(1e-9);
  const UntangleResult u = untangle_hex_mesh(m, s.vertex_hexes, motion, config);
  EXPECT_TRUE(u.stopped_at_deadline);
  EXPECT_EQ(u.steps, 0);
  EXPECT_EQ(u.inverted, before);
  EXPECT_EQ((m.V - start).norm(), 0.0);

  OptimizeConfig oc;
  oc.deadline = Deadline::in_seconds(1e-9);
  const OptimizeResult r = optimize_hex_mesh(m, nullptr, oc);
  EXPECT_EQ(r.stopped_at_deadline, "smoothing");
  EXPECT_FALSE(r.untangle_ran);
  EXPECT_EQ(r.inverted, before);  // reported as it is
  EXPECT_EQ((m.V - start).norm(), 0.0);
  // Without a limit the same mesh is untangled (the limit made the difference).
  const OptimizeResult full = optimize_hex_mesh(m, nullptr);
  EXPECT_TRUE(full.stopped_at_deadline.empty());
  EXPECT_LT(full.inverted, before);
}

}  // namespace
}  // namespace hexsweep
