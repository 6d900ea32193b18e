// Smoothing and quality optimisation on hand-built hex meshes with known answers.
#include <gtest/gtest.h>

#include <random>

#include "geometry/feature_curves.h"
#include "optimize/hex_objective.h"
#include "optimize/hex_structure.h"
#include "optimize/optimize_hex_mesh.h"
#include "quality/scaled_jacobian.h"
#include "quality/trilinear_jacobian.h"
#include "shapes/procedural.h"

namespace hexsweep {
namespace {

// Structured n x n x n hex grid of the box [0, size]^3.
HexMesh box_grid(int n, double size = 1.0) {
  HexMesh m;
  auto id = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  m.V.resize((n + 1) * (n + 1) * (n + 1), 3);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.V.row(id(i, j, k)) << size * i / n, size * j / n, size * k / n;
  m.H.resize(n * n * n, 8);
  int h = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.H.row(h++) << id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
            id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1);
  return m;
}

TEST(HexObjective, MatchesVerdictScaledJacobian) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  const HexMesh cube = box_grid(1);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Vec3, 8> p;
    for (int c = 0; c < 8; ++c) p[size_t(c)] = cube.V.row(cube.H(0, c)).transpose() + Vec3(d(rng), d(rng), d(rng));
    EXPECT_NEAR(hex_quality(p.data()), hex_scaled_jacobian(p), 1e-12);
  }
  std::array<Vec3, 8> p;
  for (int c = 0; c < 8; ++c) p[size_t(c)] = cube.V.row(cube.H(0, c)).transpose();
  EXPECT_NEAR(hex_quality(p.data()), 1.0, 1e-15);
  // Shear by 45 degrees in x along z: every frame has determinant sin(45).
  for (int c = 4; c < 8; ++c) p[size_t(c)].x() += 1.0;
  EXPECT_NEAR(hex_quality(p.data()), std::sqrt(0.5), 1e-12);
}

TEST(HexStructure, BoxGridClassification) {
  const int n = 3;
  const HexStructure s = hex_structure(box_grid(n));
  EXPECT_EQ(s.boundary_quads.rows(), 6 * n * n);
  EXPECT_EQ(s.singular_edge_count, 0);
  EXPECT_EQ(s.feature_edge_count, 12 * n);  // the box edges (valence 1)
  int fixed = 0, curve = 0, surface = 0, free = 0;
  for (auto m : s.mobility) {
    fixed += m == VertexMobility::fixed;
    curve += m == VertexMobility::curve;
    surface += m == VertexMobility::surface;
    free += m == VertexMobility::free;
  }
  EXPECT_EQ(fixed, 8);
  EXPECT_EQ(curve, 12 * (n - 1));
  EXPECT_EQ(surface, 6 * (n - 1) * (n - 1));
  EXPECT_EQ(free, (n - 1) * (n - 1) * (n - 1));
}

// The n x n x n box grid with every vertex moved by up to amplitude / n per
// coordinate within its mobility (surface ones stay on their face, edge ones
// on their edge, corners stay).
HexMesh perturbed_box(int n, double amplitude, unsigned seed) {
  HexMesh m = box_grid(n);
  const HexStructure s = hex_structure(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-amplitude / n, amplitude / n);
  for (int v = 0; v < m.V.rows(); ++v) {
    if (s.mobility[size_t(v)] == VertexMobility::fixed) continue;
    for (int a = 0; a < 3; ++a) {
      const double x = m.V(v, a);
      if (x > 1e-9 && x < 1 - 1e-9) m.V(v, a) = x + d(rng);
    }
  }
  return m;
}

TEST(OptimizeHexMesh, RestoresPerturbedBoxAndKeepsItsShape) {
  HexMesh m = perturbed_box(6, 0.35, 3);
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3::Ones(), 6);
  const SurfaceProjector projector(box);
  const HexStructure s = hex_structure(box_grid(6));  // the unperturbed grid's classification
  const double before = scaled_jacobians(m).minCoeff();
  const OptimizeResult r = optimize_hex_mesh(m, &projector);
  const Eigen::VectorXd sj = scaled_jacobians(m);
  EXPECT_EQ(r.inverted, 0);
  EXPECT_NEAR(r.min_quality, sj.minCoeff(), 1e-12);
  EXPECT_GT(sj.minCoeff(), std::max(0.9, before));
  EXPECT_LT(r.max_boundary_distance, 1e-9);
  // Box corners stay, edge vertices stay on their edges.
  for (int v = 0; v < m.V.rows(); ++v) {
    int on_side = 0;
    for (int a = 0; a < 3; ++a) on_side += std::abs(m.V(v, a)) < 1e-9 || std::abs(m.V(v, a) - 1) < 1e-9;
    const int expected = s.mobility[size_t(v)] == VertexMobility::fixed   ? 3
                         : s.mobility[size_t(v)] == VertexMobility::curve ? 2
                         : s.mobility[size_t(v)] == VertexMobility::surface ? 1 : 0;
    EXPECT_GE(on_side, expected) << "vertex " << v;
  }
}

double mesh_volume(const HexMesh& m) {
  static constexpr int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                     {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  double v = 0;
  for (int h = 0; h < m.H.rows(); ++h)
    for (const auto& t : tets)
      v += tet_volume(m.V.row(m.H(h, t[0])), m.V.row(m.H(h, t[1])), m.V.row(m.H(h, t[2])), m.V.row(m.H(h, t[3])));
  return v;
}

// The unit-box grid with its 12 edges chamfered: every vertex on a box edge
// moved inwards by a third of a cell along the edge's bisector, so the hex
// boundary cuts the creases as a sweep mesh does on CAD parts.
HexMesh chamfered_box(int n, std::vector<int>& edge_vertices) {
  HexMesh m = box_grid(n);
  const double d = 1.0 / (3.0 * n);
  for (int v = 0; v < m.V.rows(); ++v) {
    int on_sides = 0;
    for (int a = 0; a < 3; ++a) on_sides += m.V(v, a) == 0 || m.V(v, a) == 1;
    if (on_sides < 2) continue;
    edge_vertices.push_back(v);
    for (int a = 0; a < 3; ++a) {
      if (m.V(v, a) == 0) m.V(v, a) = d;
      else if (m.V(v, a) == 1) m.V(v, a) = 1 - d;
    }
  }
  return m;
}

TEST(OptimizeHexMesh, SnapsAChamferedBoxBackOntoItsEdgesAndCorners) {
  const int n = 8;
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3::Ones(), 6);
  const SurfaceProjector projector(box);
  const FeatureCurves features = detect_feature_curves(box);
  ASSERT_EQ(features.chains.size(), 12u);

  // Without the features the projection leaves the creases cut.
  std::vector<int> edge_vertices;
  HexMesh plain = chamfered_box(n, edge_vertices);
  optimize_hex_mesh(plain, &projector);
  EXPECT_LT(mesh_volume(plain), 1 - 1e-3);

  edge_vertices.clear();
  HexMesh m = chamfered_box(n, edge_vertices);
  const OptimizeResult r = optimize_hex_mesh(m, &projector, {}, nullptr, &features);
  EXPECT_EQ(r.feature_corners_snapped, 8);
  EXPECT_EQ(r.feature_chains_snapped, 12);
  EXPECT_EQ(r.feature_chains_missed + r.feature_corners_missed, 0);
  EXPECT_EQ(r.feature_curve_vertices, 12 * (n - 1));
  EXPECT_EQ(r.inverted, 0);
  EXPECT_GT(r.min_quality, 0.9);
  EXPECT_NEAR(mesh_volume(m), 1.0, 1e-9);
  // Every vertex that started on a box edge is back on one (two coordinates at 0 or 1).
  for (int v : edge_vertices) {
    int on_sides = 0;
    for (int a = 0; a < 3; ++a) on_sides += std::abs(m.V(v, a)) < 1e-12 || std::abs(m.V(v, a) - 1) < 1e-12;
    EXPECT_GE(on_sides, 2) << "vertex " << v << ": " << m.V.row(v);
  }
}

TEST(OptimizeHexMesh, UntanglesAnInvertedHex) {
  const int n = 4;
  HexMesh m = box_grid(n);
  // Push one interior vertex through the opposite face of its cell: 2+ hexes invert.
  const int v = 2 + (n + 1) * (2 + (n + 1) * 2);
  m.V.row(v) += Vec3(0.4, 0.35, 0.3) / n * 3.0;
  EXPECT_GT((scaled_jacobians(m).array() <= 0).count(), 0);
  const OptimizeResult r = optimize_hex_mesh(m, nullptr);
  EXPECT_GT(r.initial_inverted, 0);
  EXPECT_EQ(r.inverted, 0);
  EXPECT_TRUE(r.inverted_hexes.empty());
  EXPECT_GT(scaled_jacobians(m).minCoeff(), 0.8);
}

TEST(OptimizeHexMesh, ReportsWhatItCannotFix) {
  // A hex whose corners are all fixed (a single cube turned inside out) stays
  // inverted, and the result names it.
  HexMesh m = box_grid(1);
  Eigen::MatrixX4i low = m.H.leftCols(4);
  m.H.leftCols(4) = m.H.rightCols(4);
  m.H.rightCols(4) = low;
  const OptimizeResult r = optimize_hex_mesh(m, nullptr);
  EXPECT_EQ(r.inverted, 1);
  ASSERT_EQ(r.inverted_hexes.size(), 1u);
  EXPECT_EQ(r.inverted_hexes[0], 0);
}

// Shortest edge of the mesh over its length in `start` (same connectivity).
double min_edge_shrink(const HexMesh& m, const Eigen::MatrixX3d& start) {
  double r = 1e300;
  for (int h = 0; h < m.H.rows(); ++h)
    for (const auto& e : hex_topology::edges) {
      const int a = m.H(h, e[0]), b = m.H(h, e[1]);
      r = std::min(r, (m.V.row(a) - m.V.row(b)).norm() / (start.row(a) - start.row(b)).norm());
    }
  return r;
}

// A strongly perturbed box grid (vertices moved up to 0.45 / 0.6 of a cell):
// without the edge guard the max-min search raises the minimum by sliding
// neighbours together (measured: an edge at 5e-4 of its start on seed 4 at
// 0.6), which the scaled Jacobian cannot see; with it no edge ends below a
// twentieth of its start, and where both untangle the grid the guard costs no
// quality.
TEST(OptimizeHexMesh, NoEdgeCollapsesBelowTheGuard) {
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3::Ones(), 6);
  const SurfaceProjector projector(box);
  OptimizeConfig guarded;
  guarded.untangle = false;  // the local search alone (the untangler's energy sees size itself)
  guarded.target = 0.95;     // every vertex of the grid searches
  ASSERT_DOUBLE_EQ(guarded.min_edge_fraction, 0.05);
  OptimizeConfig unguarded = guarded;
  unguarded.min_edge_fraction = 0;
  for (const auto& [amplitude, expect_clean] : {std::pair{0.45, true}, std::pair{0.6, false}}) {
    const HexMesh start = perturbed_box(6, amplitude, 4);
    HexMesh a = start, b = start;
    const OptimizeResult ra = optimize_hex_mesh(a, &projector, guarded);
    const OptimizeResult rb = optimize_hex_mesh(b, &projector, unguarded);
    EXPECT_GE(min_edge_shrink(a, start.V), guarded.min_edge_fraction - 1e-12) << amplitude;
    if (expect_clean) {
      EXPECT_EQ(ra.inverted, 0);
      EXPECT_GE(ra.min_quality, rb.min_quality - 0.01) << "the guard should not cost quality here";
    } else {
      EXPECT_LT(min_edge_shrink(b, start.V), 0.01) << "without the guard an edge collapses";
    }
  }
}

int folded_inside(const HexMesh& m) {
  int n = 0;
  for (int h = 0; h < m.H.rows(); ++h) {
    Vec3 p[8];
    for (int c = 0; c < 8; ++c) p[c] = m.V.row(m.H(h, c)).transpose();
    n += hex_quality(p) > 0 && !trilinear_jacobian_certified(p);
  }
  return n;
}

// The centre hex of a 3 x 3 x 3 grid (its 8 corners are the grid's interior
// vertices) moved into a hex that is valid at every corner (corner scaled
// Jacobian 0.33; every hex of the grid above 0.14) but folds inside (det J
// -8e-4 of a unit cell; found by a random search). The corner measure sees
// nothing wrong; the last phase (OptimizeConfig::inside_rounds) unfolds it,
// alone (no smoothing, passes or untangler) and within the whole optimiser.
TEST(OptimizeHexMesh, UnfoldsAHexThatIsValidAtItsCorners) {
  const Vec3 offset[8] = {Vec3(0.377, -0.308, 0.45),    Vec3(0.231, 0.02, -0.472),
                          Vec3(-0.059, 0.084, -0.458),  Vec3(-0.177, -0.083, 0.257),
                          Vec3(0.413, -0.289, -0.469),  Vec3(0.029, -0.215, 0.162),
                          Vec3(-0.036, -0.071, -0.297), Vec3(0.451, -0.306, -0.385)};
  HexMesh start = box_grid(3, 3.0);
  const int centre = 1 + 3 * (1 + 3 * 1);
  for (int c = 0; c < 8; ++c) start.V.row(start.H(centre, c)) += offset[c].transpose();
  ASSERT_EQ((scaled_jacobians(start).array() <= 0).count(), 0);
  ASSERT_EQ(folded_inside(start), 1);
  OptimizeConfig last_phase_only;
  last_phase_only.smoothing_iterations = 0;
  last_phase_only.optimization_passes = 0;
  last_phase_only.untangle = false;
  for (const OptimizeConfig& config : {last_phase_only, OptimizeConfig{}}) {
    HexMesh m = start;
    const OptimizeResult r = optimize_hex_mesh(m, nullptr, config);
    EXPECT_EQ(r.inverted, 0);
    EXPECT_EQ(r.folded_inside, 0);
    EXPECT_EQ(folded_inside(m), 0);
  }
  OptimizeConfig none = last_phase_only;
  none.inside_rounds = 0;
  HexMesh m = start;
  const OptimizeResult r = optimize_hex_mesh(m, nullptr, none);
  EXPECT_EQ(r.folded_inside, 1) << "without the phase the fold stays, and the result says so";
}
}  // namespace
}  // namespace hexsweep

namespace hexsweep {
namespace {

// A second round of the optimiser (OptimizeConfig::max_rounds) runs only when
// the first leaves inverted or folded hexes, is kept only if it improves on
// it (fewest inverted, then folded, then the minimum), and keeps the edge
// guard counted from the very start. Strongly perturbed box grids with the
// local search alone (no untangler), so that inversions remain.
TEST(OptimizeHexMesh, SecondRoundOnlyImprovesAndKeepsTheGuards) {
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3::Ones(), 6);
  const SurfaceProjector projector(box);
  OptimizeConfig one;
  one.untangle = false;
  one.max_rounds = 1;
  OptimizeConfig two = one;
  two.max_rounds = 2;
  int improved = 0, with_defects = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const HexMesh start = perturbed_box(6, 0.9, seed);
    HexMesh a = start, b = start;
    const OptimizeResult ra = optimize_hex_mesh(a, &projector, one);
    const OptimizeResult rb = optimize_hex_mesh(b, &projector, two);
    EXPECT_EQ(ra.rounds, 1);
    const bool defects = ra.inverted > 0 || ra.folded_inside > 0;
    with_defects += defects;
    EXPECT_EQ(rb.rounds, defects ? 2 : 1) << seed;
    EXPECT_LE(rb.inverted, ra.inverted) << seed;
    if (rb.inverted == ra.inverted) {
      EXPECT_LE(rb.folded_inside, ra.folded_inside) << seed;
    }
    if (rb.inverted == ra.inverted && rb.folded_inside == ra.folded_inside) {
      EXPECT_GE(rb.min_quality, ra.min_quality - 1e-12) << seed;
    }
    improved +=
        rb.inverted < ra.inverted || (rb.inverted == ra.inverted && rb.folded_inside < ra.folded_inside);
    EXPECT_EQ(rb.initial_inverted, ra.initial_inverted);
    EXPECT_GE(min_edge_shrink(b, start.V), two.min_edge_fraction - 1e-12) << seed;
    std::cout << "seed " << seed << ": " << ra.inverted << " inverted, " << ra.folded_inside
              << " folded, min " << ra.min_quality << " -> " << rb.inverted << ", " << rb.folded_inside
              << ", " << rb.min_quality << "\n";
  }
  EXPECT_GT(with_defects, 0) << "no grid kept a defect after one round: perturb more";
  std::cout << improved << " of " << with_defects << " improved by the second round\n";
  // Measured: 3 of 6 (seeds 4-6 lose inverted hexes, seed 1 only raises its minimum).
  EXPECT_GT(improved, 0) << "the second round removed no inverted or folded hex on any grid";
}

// Hex-boundary creases are released (slide on the surface) only where no
// input feature chain holds them, and a chain too short to be matched holds
// none: the box grid's 12 edges (60 crease vertices between its corners)
// against the box's own 12 chains, then against only a one-segment piece of
// each (noise-sized, as on a coarse organic surface).
TEST(OptimizeHexMesh, ChainsTooShortToSnapHoldNoCrease) {
  const int n = 6;
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3::Ones(), n);
  const SurfaceProjector projector(box);
  const FeatureCurves full = detect_feature_curves(box);
  ASSERT_EQ(full.chains.size(), 12u);
  HexMesh a = box_grid(n);
  const OptimizeResult ra = optimize_hex_mesh(a, &projector, {}, nullptr, &full);
  EXPECT_EQ(ra.feature_chains_snapped, 12);
  EXPECT_EQ(ra.released_crease_vertices, 0);

  FeatureCurves pieces = full;
  for (std::vector<int>& chain : pieces.chains) chain.resize(2);  // one box segment of 1/6
  HexMesh b = box_grid(n);
  const OptimizeResult rb = optimize_hex_mesh(b, &projector, {}, nullptr, &pieces);
  EXPECT_EQ(rb.feature_chains_short, 12);
  EXPECT_EQ(rb.feature_chains_snapped, 0);
  // Each piece lies at a corner; counted as creases, the pieces held 33 of
  // the 60 on their curves (measured before the rule).
  EXPECT_EQ(rb.released_crease_vertices, 12 * (n - 1));
  EXPECT_EQ(rb.inverted, 0);
}

}  // namespace
}  // namespace hexsweep
