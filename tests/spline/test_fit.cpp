// Multipatch fitting on analytic hex meshes: linear precision on a box, exact
// C0 interfaces and conforming knots on an O-grid cylinder, certification,
// surface deviation, and the remedies.
#include <gtest/gtest.h>

#include "mesh/error.h"
#include "quality/compute_base_complex.h"
#include "shapes/procedural.h"
#include "spline/block_topology.h"
#include "spline/certify_multipatch.h"
#include "spline/fit_multipatch.h"
#include "spline/knot_vector.h"
#include "spline/spline_eval.h"
#include "spline_fixtures.h"

using namespace hexsweep;
using namespace hexsweep::testing;

TEST(Fit, StructuredBoxIsReproducedExactly) {
  // Non-uniform tensor grid: chord-length parameters are affine in x, y, z, so a
  // linear-precision fit must reproduce every vertex (and the box) exactly.
  const MeshWithBlocks m = structured_box({0, 0.3, 0.5, 1.1, 1.4, 2.0, 2.2, 3.0}, {-1, -0.2, 0.1, 0.9, 1.0, 2.0},
                                          {0, 0.25, 0.5, 0.6, 1.5, 1.8, 2.0, 2.3, 3.0});
  FitConfig cfg;
  FitReport rep;
  const SurfaceMesh box = shapes::box(Vec3(0, -1, 0), Vec3(3, 2, 3), 4);
  const Multipatch mp = fit_multipatch(m.mesh, m.complex, cfg, &box, &rep);
  ASSERT_EQ(mp.patches.size(), 1u);
  EXPECT_EQ(mp.interfaces.size(), 0u);
  EXPECT_EQ(mp.boundary.size(), 6u);
  EXPECT_EQ(mp.quality[0].status, "certified");
  EXPECT_EQ(mp.quality[0].remedy, "none");
  EXPECT_EQ(rep.certified, 1);
  const auto& bl = m.complex.blocks[0];
  const BlockTopology topo = block_topology(m.mesh, m.complex);
  const std::vector<double> pu = block_params(topo, 0, 0), pv = block_params(topo, 0, 1), pw = block_params(topo, 0, 2);
  double err = 0;
  for (int k = 0; k <= bl.c; ++k)
    for (int j = 0; j <= bl.b; ++j)
      for (int i = 0; i <= bl.a; ++i) {
        const Vec3 x = evaluate(mp.patches[0], Vec3(pu[size_t(i)], pv[size_t(j)], pw[size_t(k)]));
        err = std::max(err, (x - m.mesh.V.row(bl.vertex(i, j, k)).transpose()).norm());
      }
  EXPECT_LT(err, 1e-12);
  EXPECT_NEAR(mp.quality[0].scaled_jacobian_min, 1.0, 1e-9);
  EXPECT_LT(rep.deviation_max_rel, 1e-12);
  EXPECT_EQ(mp.patches[0].basis[0].degree, 3);
}

TEST(Fit, OgridCylinderIsConformingCertifiedAndClose) {
  const MeshWithBlocks m = ogrid_cylinder(1.0, 4.0, 8, 4, 16);
  const SurfaceMesh surface = shapes::cylinder(1.0, 4.0, 128);
  FitConfig cfg;
  FitReport rep;
  const Multipatch mp = fit_multipatch(m.mesh, m.complex, cfg, &surface, &rep);
  ASSERT_EQ(mp.patches.size(), 5u);
  // Q shares one face with each ring block, ring blocks share radial faces: 8 interfaces.
  EXPECT_EQ(mp.interfaces.size(), 8u);
  EXPECT_EQ(mp.boundary.size(), 5u * 2 + 4);  // two caps each + the 4 outer ring faces
  EXPECT_EQ(rep.certified, 5);
  for (const PatchQuality& q : mp.quality) {
    EXPECT_EQ(q.status, "certified");
    EXPECT_GT(q.min_det_bound, 0);
    EXPECT_GT(q.scaled_jacobian_min, 0.3);
  }
  const double diag = bounding_box_diagonal(m.mesh.V);
  EXPECT_LE(interface_gap(mp, 6), 1e-12 * diag);
  EXPECT_LE(rep.deviation_max_rel, 0.005);
  EXPECT_LE(rep.deviation_rms_rel, 0.001);
  // Conforming: each interface's tangential knot vectors agree (reversed where the
  // directions run opposite) bit for bit up to the exact reversal 1 - t.
  for (const PatchInterface& pi : mp.interfaces)
    for (int d = 0; d < 3; ++d) {
      if (d == pi.side_a / 2) continue;
      const KnotVector& ka = mp.patches[size_t(pi.patch_a)].basis[size_t(d)];
      const KnotVector& kb = mp.patches[size_t(pi.patch_b)].basis[size_t(pi.direction_map[size_t(d)])];
      const KnotVector kr = pi.direction_same[size_t(d)] ? ka : reversed(ka);
      EXPECT_EQ(kr.degree, kb.degree);
      ASSERT_EQ(kr.knots.size(), kb.knots.size());
      for (size_t i = 0; i < kr.knots.size(); ++i) EXPECT_NEAR(kr.knots[i], kb.knots[i], 1e-15);
    }
}

TEST(Fit, TwistedUTubeWithComputedBaseComplex) {
  // The U-tube of shapes::u_tube with its section and O-grid turning by pi/2 (an
  // elliptic section); blocks from compute_base_complex (not the hand-made ones).
  const MeshWithBlocks m = ogrid_u_tube(2.0, 0.8, 3.0, 0.5 * M_PI, 0.6, 6, 3, 40);
  const BaseComplex cx = compute_base_complex(m.mesh);
  ASSERT_EQ(cx.blocks.size(), 5u);
  const SurfaceMesh surface = shapes::u_tube(2.0, 0.8, 3.0, 0.5 * M_PI, 0.6, 128);
  FitReport rep;
  const Multipatch mp = fit_multipatch(m.mesh, cx, FitConfig{}, &surface, &rep);
  ASSERT_EQ(mp.patches.size(), 5u);
  EXPECT_EQ(rep.certified, 5);
  for (const PatchQuality& q : mp.quality) {
    EXPECT_EQ(q.status, "certified");
    EXPECT_EQ(q.remedy, "none");
  }
  EXPECT_EQ(mp.interfaces.size(), 8u);
  EXPECT_LE(rep.interface_gap, 1e-12 * rep.diagonal);
  EXPECT_LE(rep.deviation_max_rel, 0.005);
  EXPECT_LE(rep.deviation_rms_rel, 0.001);
  // Re-certifying the result from scratch gives the same verdicts.
  Multipatch again = mp;
  CertifySummary sum;
  certify_multipatch(again, nullptr, CertifyConfig{}, &sum);
  EXPECT_EQ(sum.certified, 5);
  for (size_t p = 0; p < mp.patches.size(); ++p) EXPECT_EQ(again.quality[p].min_det_bound, mp.quality[p].min_det_bound);
}

TEST(Fit, InterfaceDirectionMapsMatchTheGeometry) {
  // For every interface, points of patch a's face must coincide with the points of
  // patch b at the mapped parameters: the contract the exporters rely on.
  const MeshWithBlocks m = ogrid_cylinder(1.0, 2.0, 6, 3, 8);
  const BlockTopology topo = block_topology(m.mesh, m.complex);
  const Multipatch mp = fit_multipatch(m.mesh, m.complex, FitConfig{});
  int reversed_dirs = 0;
  for (const PatchInterface& pi : topo.interfaces) {
    EXPECT_EQ(pi.direction_map[size_t(pi.side_a / 2)], pi.side_b / 2);
    for (int d = 0; d < 3; ++d) reversed_dirs += !pi.direction_same[size_t(d)];
  }
  EXPECT_GT(reversed_dirs, 0);  // the O-grid has reversed neighbours
  EXPECT_LT(interface_gap(mp, 5), 1e-13);
  // Edge classes: 3 directions of Q; rings' radial class; the loop direction of the
  // ring blocks is Q's u or v class; all k directions are one class.
  EXPECT_EQ(topo.class_cells.size(), 4u);
}

TEST(Fit, RemedyEndsAtTheTrilinearPatchWhenNothingElseIsValid) {
  // One layer of hexes whose bottom row is clustered at x = 0 (x = s^3) and top row
  // at x = 1 (x = 1 - (1-s)^3): valid sheared hexes, but a smooth fit over shared
  // parameters flattens dx/du to 0 at opposite corners, so det J cannot be proved
  // positive. Without fairness the remedies go fewer spans -> lower degree ->
  // trilinear, and the trilinear patch interpolates the hex vertices exactly.
  const int n = 12;
  std::vector<double> xs;
  for (int i = 0; i <= n; ++i) xs.push_back(double(i) / n);
  MeshWithBlocks m = structured_box(xs, {0, 1}, {0, 1});
  for (Eigen::Index v = 0; v < m.mesh.V.rows(); ++v) {
    const double s = m.mesh.V(v, 0);
    m.mesh.V(v, 0) = m.mesh.V(v, 1) < 0.5 ? s * s * s : 1 - (1 - s) * (1 - s) * (1 - s);
  }
  FitConfig cfg;
  cfg.fairness = 0;
  FitReport rep;
  const Multipatch mp = fit_multipatch(m.mesh, m.complex, cfg, nullptr, &rep);
  ASSERT_EQ(mp.quality.size(), 1u);
  EXPECT_EQ(mp.quality[0].status, "certified");
  EXPECT_EQ(mp.quality[0].remedy, "trilinear");
  EXPECT_GT(mp.quality[0].min_det_bound, 0);
  EXPECT_EQ(rep.fixed, (n + 1) * 4);
  const SplineVolume& v = mp.patches[0];
  ASSERT_EQ(v.count(0), n + 1);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(v.basis[size_t(d)].degree, 1);
  const auto& bl = m.complex.blocks[0];
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= n; ++i)
        EXPECT_EQ((v.control_points.row(v.index(i, j, k)) - m.mesh.V.row(bl.vertex(i, j, k))).norm(), 0.0);
  EXPECT_EQ(rep.deviation_max_rel, -1);  // no surface given: nothing measured

  // Without remedies the same fit is reported as not certified, never as valid.
  cfg.remedies = false;
  const Multipatch raw = fit_multipatch(m.mesh, m.complex, cfg);
  EXPECT_NE(raw.quality[0].status, "certified");
  EXPECT_EQ(raw.quality[0].remedy, "none");
}

TEST(Fit, NonConformingBlocksAreRejected) {
  // Two boxes sharing the corners of a face but with 2 vs 3 cells across it.
  MeshWithBlocks a = structured_box({0, 0.5, 1}, {0, 0.5, 1}, {0, 0.5, 1});
  const MeshWithBlocks b = structured_box({1, 1.5, 2}, {0, 1.0 / 3, 2.0 / 3, 1}, {0, 0.5, 1});
  MeshWithBlocks m = a;
  const int na = int(a.mesh.V.rows());
  m.mesh.V.conservativeResize(na + b.mesh.V.rows(), 3);
  m.mesh.V.bottomRows(b.mesh.V.rows()) = b.mesh.V;
  BaseComplexBlock bb = b.complex.blocks[0];
  for (int& v : bb.grid) v += na;
  for (int j : {0, bb.b})
    for (int k : {0, bb.c}) bb.grid[size_t((bb.a + 1) * (j + (bb.b + 1) * k))] = a.complex.blocks[0].vertex(2, j / 3 * 2, k);
  m.complex.blocks.push_back(bb);
  EXPECT_THROW(fit_multipatch(m.mesh, m.complex, FitConfig{}), TopologyError);
  // A block whose grid lines all have zero length is an error, not a crash.
  MeshWithBlocks flat = structured_box({0, 1}, {0, 1}, {0, 1});
  flat.mesh.V.setZero();
  EXPECT_THROW(fit_multipatch(flat.mesh, flat.complex, FitConfig{}), TopologyError);
  MeshWithBlocks holes = structured_box({0, 1}, {0, 1}, {0, 1});
  holes.complex.blocks[0].grid[3] = 99;
  EXPECT_THROW(fit_multipatch(holes.mesh, holes.complex, FitConfig{}), TopologyError);
  FitConfig bad;
  bad.degree = 0;
  EXPECT_THROW(fit_multipatch(m.mesh, m.complex, bad), ConfigError);
}

// The solver path for mid-sized systems: CG first, SimplicialLDLT when CG has
// not converged within cg_iterations_before_direct. Forced here with a cap
// of 2 iterations: the fallback runs and gives the direct solver's patches.
TEST(Fit, StalledConjugateGradientFallsBackToTheDirectSolver) {
  const MeshWithBlocks m = ogrid_u_tube(2.0, 0.8, 3.0, 0.5 * M_PI, 0.6, 6, 3, 40);
  const BaseComplex cx = compute_base_complex(m.mesh);
  FitConfig direct;
  direct.remedies = false;
  direct.direct_solver_limit = 1 << 30;
  FitReport rd;
  const Multipatch a = fit_multipatch(m.mesh, cx, direct, nullptr, &rd);
  EXPECT_FALSE(rd.solver_fallback);
  FitConfig stalled = direct;
  stalled.direct_solver_limit = 0;
  stalled.cg_iterations_before_direct = 2;
  FitReport rs;
  const Multipatch b = fit_multipatch(m.mesh, cx, stalled, nullptr, &rs);
  EXPECT_TRUE(rs.solver_fallback);
  EXPECT_EQ(rs.solver_iterations, 2);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (size_t p = 0; p < a.patches.size(); ++p)
    EXPECT_EQ((a.patches[p].control_points - b.patches[p].control_points).norm(), 0.0) << p;
  // Without the cap CG converges on these well-shaped blocks: no fallback.
  FitConfig cg = direct;
  cg.direct_solver_limit = 0;
  FitReport rc;
  const Multipatch c = fit_multipatch(m.mesh, cx, cg, nullptr, &rc);
  EXPECT_FALSE(rc.solver_fallback);
  EXPECT_GT(rc.solver_iterations, 2);
  EXPECT_LT(rc.solver_iterations, cg.cg_iterations_before_direct);
}

namespace {

// Every patch interpolates its block's hex vertices with degree 1.
void expect_trilinear_interpolants(const MeshWithBlocks& m, const BaseComplex& cx, const Multipatch& mp) {
  ASSERT_EQ(mp.patches.size(), cx.blocks.size());
  for (size_t b = 0; b < cx.blocks.size(); ++b) {
    const SplineVolume& V = mp.patches[b];
    const auto& bl = cx.blocks[b];
    EXPECT_EQ(mp.quality[b].remedy, "trilinear") << b;
    ASSERT_EQ(V.count(0), bl.a + 1);
    ASSERT_EQ(V.count(1), bl.b + 1);
    ASSERT_EQ(V.count(2), bl.c + 1);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(V.basis[size_t(d)].degree, 1);
    double err = 0;
    for (int k = 0; k <= bl.c; ++k)
      for (int j = 0; j <= bl.b; ++j)
        for (int i = 0; i <= bl.a; ++i)
          err = std::max(err,
                         (V.control_points.row(V.index(i, j, k)) - m.mesh.V.row(bl.vertex(i, j, k))).norm());
    EXPECT_EQ(err, 0.0) << b;
  }
}

}  // namespace

TEST(Fit, SolveStoppedByTheDeadlineGivesTrilinearPatches) {
  // The deadline has come before the fit starts: CG stops at once, and no
  // least-squares fit exists, so every patch interpolates its hexes (valid
  // wherever the hexes are, and certified here).
  const MeshWithBlocks m = ogrid_u_tube(2.0, 0.8, 3.0, 0.5 * M_PI, 0.6, 6, 3, 40);
  const BaseComplex cx = compute_base_complex(m.mesh);
  FitConfig cfg;
  cfg.direct_solver_limit = 0;
  cfg.deadline = Deadline::in_seconds(1e-9);
  while (!cfg.deadline.expired()) {
  }
  FitReport rep;
  const Multipatch mp = fit_multipatch(m.mesh, cx, cfg, nullptr, &rep);
  EXPECT_TRUE(rep.solve_stopped_at_deadline);
  EXPECT_EQ(rep.unknowns, 0);
  EXPECT_EQ(rep.remedy_rounds, 0);
  EXPECT_EQ(rep.certified, int(cx.blocks.size()));
  expect_trilinear_interpolants(m, cx, mp);
}

TEST(Fit, FactorisationPredictedToEndPastTheDeadlineIsNotStarted) {
  const MeshWithBlocks m = ogrid_u_tube(2.0, 0.8, 3.0, 0.5 * M_PI, 0.6, 6, 3, 40);
  const BaseComplex cx = compute_base_complex(m.mesh);
  FitConfig cfg;
  cfg.remedies = false;
  cfg.direct_solver_limit = 1 << 30;  // the direct solver for the whole system
  cfg.deadline = Deadline::in_seconds(3600);
  FitReport fast;
  const Multipatch a = fit_multipatch(m.mesh, cx, cfg, nullptr, &fast);
  EXPECT_FALSE(fast.solve_stopped_at_deadline);
  EXPECT_GT(fast.unknowns, 0);
  EXPECT_EQ(a.quality[0].remedy, "none");
  // At one multiply-add per second its thousands do not fit an hour.
  cfg.factorization_rate = 1;
  FitReport slow;
  const Multipatch b = fit_multipatch(m.mesh, cx, cfg, nullptr, &slow);
  EXPECT_TRUE(slow.solve_stopped_at_deadline);
  expect_trilinear_interpolants(m, cx, b);
  // Without a deadline nothing is predicted: the same fit as the fast one.
  cfg.deadline = Deadline();
  FitReport none;
  const Multipatch c = fit_multipatch(m.mesh, cx, cfg, nullptr, &none);
  EXPECT_FALSE(none.solve_stopped_at_deadline);
  for (size_t p = 0; p < a.patches.size(); ++p)
    EXPECT_EQ((a.patches[p].control_points - c.patches[p].control_points).norm(), 0.0) << p;
}
