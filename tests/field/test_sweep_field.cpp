// Harmonic sweep field and critical points on procedural shapes with known answers.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "field/constraints.h"
#include "field/critical_points.h"
#include "field/harmonic_field.h"
#include "field/sweep_config.h"
#include "shapes/branching.h"
#include "shapes/procedural.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

struct Solved {
  SurfaceMesh surface;
  TetMesh tet;
  SweepConstraints constraints;
  SweepField field;
  CriticalPoints critical;
};

Solved solve(const SurfaceMesh& s, const std::string& config_json, double tet_size) {
  Solved r;
  r.surface = s;
  TetrahedralizeConfig tc;
  tc.tet_size = tet_size;
  r.tet = tetrahedralize(s, tc);
  const SweepConfig cfg = parse_sweep_config(nlohmann::json::parse(config_json), "test.json");
  r.constraints = resolve_constraints(cfg, r.surface, r.tet);
  r.field = solve_harmonic(r.tet, r.constraints.min_vertices, r.constraints.max_vertices);
  std::vector<char> fixed(r.tet.V.rows(), 0);
  for (int v : r.constraints.min_vertices) fixed[v] = 1;
  for (int v : r.constraints.max_vertices) fixed[v] = 1;
  r.critical = classify_critical_points(r.tet, r.field.u, fixed);
  return r;
}

}  // namespace

TEST(SweepField, CylinderCapsGiveLinearField) {
  // Caps at z = 0 and z = 4 (boundary vertices within 1e-9 of the cap planes).
  const Solved r = solve(shapes::cylinder(1.0, 4.0, 24),
                         R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": 1e-9}}],
                             "max": [{"halfspace": {"normal": [0, 0, -1], "offset": -3.999999999}}]})",
                         0.06);
  double err = 0;
  for (int v = 0; v < r.tet.V.rows(); ++v) err = std::max(err, std::abs(r.field.u(v) - r.tet.V(v, 2) / 4.0));
  EXPECT_LT(err, 1e-3);
  EXPECT_LT(r.field.residual, 1e-8);
  EXPECT_LE(r.field.max_principle_violation, 1e-9);
  EXPECT_TRUE(r.critical.saddles.empty());
  EXPECT_TRUE(r.critical.unintended_extrema.empty());
}

TEST(SweepField, CholmodAndEigenAgree) {
  const Solved r = solve(shapes::bent_tube(3.0, 1.0, 16), R"({"min": [{"nearest": [3, 0, 0]}],
                             "max": [{"nearest": [0, 3, 0]}]})", 0.08);
  const SweepField ldlt = solve_harmonic(r.tet, r.constraints.min_vertices, r.constraints.max_vertices,
                                         SparseSolver::eigen_ldlt);
  EXPECT_EQ(ldlt.solver, "eigen-simplicial-ldlt");
  EXPECT_EQ(r.field.solver, "cholmod-supernodal-llt");
  EXPECT_LT((ldlt.u - r.field.u).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(SweepField, UTubeAutomaticDefaultSweepsLegToLeg) {
  const SurfaceMesh s = shapes::u_tube(2.0, 0.8, 3.0, 0.0, 1.0, 20);
  const Solved r = solve(s, "{}", 0.05);
  // The geodesic diameter ends are on the two leg caps (y = 0, x ~ -2 and x ~ +2).
  ASSERT_EQ(r.constraints.diameter_ends.size(), 2u);
  const Vec3 a = r.tet.V.row(r.constraints.diameter_ends[0]), b = r.tet.V.row(r.constraints.diameter_ends[1]);
  EXPECT_LT(a.y(), 0.3);
  EXPECT_LT(b.y(), 0.3);
  EXPECT_GT(std::abs(a.x() - b.x()), 2.4);
  EXPECT_LE(r.field.max_principle_violation, 1e-9);
  EXPECT_TRUE(r.critical.saddles.empty()) << r.critical.saddles.size() << " saddles";
  EXPECT_TRUE(r.critical.unintended_extrema.empty());
  // The top of the bend (highest y, on the symmetry plane) is at mid sweep.
  int top = 0;
  for (int v = 0; v < r.tet.V.rows(); ++v)
    if (r.tet.V(v, 1) > r.tet.V(top, 1)) top = v;
  EXPECT_NEAR(r.field.u(top), 0.5, 0.05);
}

TEST(SweepField, YShapeHasOneSplitSaddleAtTheCrotch) {
  const Solved r = solve(shapes::y_shape(0.1),
                         R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": -1.75}}],
                             "max": [{"ball": {"center": [1.3, 0, 1.5], "radius": 0.5}},
                                     {"ball": {"center": [-1.3, 0, 1.5], "radius": 0.5}}]})",
                         0.04);
  EXPECT_LE(r.field.max_principle_violation, 1e-9);
  EXPECT_TRUE(r.critical.unintended_extrema.empty());
  ASSERT_EQ(r.critical.saddles.size(), 1u);
  const CriticalPoint& s = r.critical.saddles[0];
  EXPECT_EQ(s.split_multiplicity, 1);
  EXPECT_EQ(s.merge_multiplicity, 0);
  EXPECT_NEAR(s.position.x(), 0.0, 0.3);
  EXPECT_GT(s.position.z(), 0.2);
  EXPECT_LT(s.position.z(), 1.2);
}

TEST(SweepField, TorusLeftToRightHasOneSplitAndOneMerge) {
  const Solved r = solve(shapes::torus(3.0, 1.0, 16),
                         R"({"min": [{"halfspace": {"normal": [1, 0, 0], "offset": -3.8}}],
                             "max": [{"halfspace": {"normal": [-1, 0, 0], "offset": -3.8}}]})",
                         0.05);
  EXPECT_LE(r.field.max_principle_violation, 1e-9);
  EXPECT_TRUE(r.critical.unintended_extrema.empty());
  ASSERT_EQ(r.critical.saddles.size(), 2u);
  const CriticalPoint& split = r.critical.saddles[0];
  const CriticalPoint& merge = r.critical.saddles[1];
  EXPECT_EQ(split.split_multiplicity, 1);
  EXPECT_EQ(split.merge_multiplicity, 0);
  EXPECT_EQ(merge.merge_multiplicity, 1);
  EXPECT_EQ(merge.split_multiplicity, 0);
  // At the inner equator's left and right ends (x = -/+2 on the hole).
  EXPECT_NEAR(split.position.x(), -2.0, 0.35);
  EXPECT_NEAR(merge.position.x(), 2.0, 0.35);
  EXPECT_TRUE(split.on_boundary);
}

TEST(SweepField, HandShapeHasOneSplitPerBranching) {
  // Wrist (min) to the five finger tips (max): the thumb branches off the palm's
  // side, the four fingers off the palm's top (three crotches between them).
  const Solved r = solve(shapes::hand_shape(0.12),
                         R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": -1.4}}],
                             "max": [{"ball": {"center": [-1.17, 0, 3.6], "radius": 0.3}},
                                     {"ball": {"center": [-0.39, 0, 4.0], "radius": 0.3}},
                                     {"ball": {"center": [0.39, 0, 3.9], "radius": 0.3}},
                                     {"ball": {"center": [1.17, 0, 3.4], "radius": 0.3}},
                                     {"ball": {"center": [-2.2, 0, 2.0], "radius": 0.3}}]})",
                         0.045);
  EXPECT_TRUE(r.critical.unintended_extrema.empty());
  std::string list;
  for (const CriticalPoint& s : r.critical.saddles)
    list += " [u " + std::to_string(s.value) + " at " + std::to_string(s.position.x()) + " " +
            std::to_string(s.position.y()) + " " + std::to_string(s.position.z()) + " L" +
            std::to_string(s.lower_components) + " U" + std::to_string(s.upper_components) + "]";
  // Raw saddles may include a cancelling split/merge pair a few vertices apart
  // at one crotch; grouped, there is exactly one net split per branching.
  EXPECT_EQ(r.critical.splits() - r.critical.merges(), 4) << list;
  const std::vector<SaddleGroup> groups = group_saddles(r.critical, 0.15, 0.01);
  int thumb = 0, fingers = 0, real = 0;
  for (const SaddleGroup& g : groups) {
    EXPECT_EQ(g.net_merges, 0) << list;
    if (g.net_splits == 0) continue;
    ++real;
    EXPECT_EQ(g.net_splits, 1) << list;
    if (g.position.z() > 1.2 && g.position.z() < 2.2 && g.position.x() < -0.8) ++thumb;
    if (g.position.z() > 2.2 && g.position.z() < 2.9 && std::abs(g.position.x()) < 0.9) ++fingers;
  }
  EXPECT_EQ(real, 4) << list;
  EXPECT_EQ(thumb, 1) << list;
  EXPECT_EQ(fingers, 3) << list;
}
