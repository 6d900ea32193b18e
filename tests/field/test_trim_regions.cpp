// Trimming min/max regions that take in part of the wall (field/trim_regions.h)
// and keeping slices clear of saddles (slice/extract_slices.h).
#include <gtest/gtest.h>

#include <algorithm>

#include "field/trim_regions.h"
#include "shapes/branching.h"
#include "shapes/procedural.h"
#include "slice/extract_slices.h"

namespace hexsweep {
namespace {

// The trimming reads only the boundary surface of the tet mesh.
TetMesh boundary_only(const SurfaceMesh& s) {
  TetMesh t;
  t.V = s.V;
  t.boundary_faces = s.F;
  return t;
}

std::vector<int> vertices_where(const TetMesh& t, const std::function<bool(const Vec3&)>& in) {
  std::vector<int> out;
  for (int v = 0; v < t.V.rows(); ++v)
    if (in(t.V.row(v).transpose())) out.push_back(v);
  return out;
}

TEST(TrimRegions, ABallThatSwallowsARoundTipAndSomeWallKeepsAShallowCap) {
  // Capsule of radius 0.5 along z, tip at z = 2.5; the region is the
  // hemisphere plus a 0.25 band of the wall (bulge about 2 + 2 * 0.25 / 0.5 = 3).
  const TetMesh t = boundary_only(shapes::capsule_union({{Vec3(0, 0, 0), Vec3(0, 0, 2), 0.5}}, 0.05, 0.05));
  const std::vector<int> region = vertices_where(t, [](const Vec3& x) { return x.z() >= 1.75; });
  std::vector<RegionTrim> trims;
  const std::vector<int> kept = trim_bulging_regions(t, region, 1.5, 1.1, &trims);
  ASSERT_EQ(trims.size(), 1u);
  EXPECT_GT(trims[0].bulge_before, 2.5);
  EXPECT_LE(trims[0].bulge_after, 1.1);
  EXPECT_EQ(trims[0].vertices_after, int(kept.size()));
  EXPECT_TRUE(std::includes(region.begin(), region.end(), kept.begin(), kept.end()));
  double top = -1e9, lowest = 1e9;
  for (int v : region) top = std::max(top, t.V(v, 2));
  for (int v : kept) lowest = std::min(lowest, t.V(v, 2));
  EXPECT_NEAR(top, 2.5, 0.02);
  // A cap of bulge 1.1 on a sphere of radius R is 2R (1 - 1/1.1) ~ 0.18 R deep.
  EXPECT_GT(lowest, 2.5 - 0.3 * 0.5);
  EXPECT_LT(lowest, 2.5 - 0.05 * 0.5);
}

TEST(TrimRegions, AFlatEndFaceIsKeptAndAFaceWithABandOfWallIsCutBackToIt) {
  const TetMesh t = boundary_only(shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 4), 8));
  // The top face alone: a flat disk-like patch, bulge about 1.
  const std::vector<int> face = vertices_where(t, [](const Vec3& x) { return x.z() > 4 - 1e-9; });
  std::vector<RegionTrim> trims;
  EXPECT_EQ(trim_bulging_regions(t, face, 1.5, 1.1, &trims), face);
  EXPECT_TRUE(trims.empty());
  // Top face and the upper 0.5 of the four walls: trimmed back to the face.
  const std::vector<int> hood = vertices_where(t, [](const Vec3& x) { return x.z() >= 3.5 - 1e-9; });
  const std::vector<int> kept = trim_bulging_regions(t, hood, 1.5, 1.1, &trims);
  ASSERT_EQ(trims.size(), 1u);
  EXPECT_GT(trims[0].bulge_before, 1.5);
  for (int v : kept) EXPECT_GT(t.V(v, 2), 3.5 + 1e-9) << "a wall vertex kept";
  // Every face vertex except (at most) its rim stays.
  int inner_face = 0, kept_inner = 0;
  for (int v : face) {
    const bool rim = t.V(v, 0) < 1e-9 || t.V(v, 0) > 1 - 1e-9 || t.V(v, 1) < 1e-9 || t.V(v, 1) > 1 - 1e-9;
    if (rim) continue;
    ++inner_face;
    kept_inner += std::binary_search(kept.begin(), kept.end(), v);
  }
  EXPECT_EQ(kept_inner, inner_face);
}

TEST(TrimRegions, TwoBallsAreTrimmedEachOnItsOwn) {
  // A U of two capsules: both tips swallowed; each patch keeps its own cap.
  const TetMesh t = boundary_only(shapes::capsule_union(
      {{Vec3(-1, 0, 0), Vec3(-1, 0, 2), 0.4}, {Vec3(1, 0, 0), Vec3(1, 0, 2), 0.4}, {Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.4}},
      0.05, 0.06));
  const std::vector<int> region = vertices_where(t, [](const Vec3& x) { return x.z() >= 1.8; });
  std::vector<RegionTrim> trims;
  const std::vector<int> kept = trim_bulging_regions(t, region, 1.5, 1.1, &trims);
  ASSERT_EQ(trims.size(), 2u);
  int left = 0, right = 0;
  for (int v : kept) (t.V(v, 0) < 0 ? left : right)++;
  EXPECT_GT(left, 3);
  EXPECT_GT(right, 3);
}

TEST(TrimRegions, TwoLobesUnderOneHalfspaceGetACapEach) {
  // A body standing on two legs, the halfspace taking in both feet and the
  // crotch between them (a femur's two condyles under z <= 30): one patch
  // that bulges like a ball swallowing wall, but a trim to one foot's cap
  // would leave the other foot out of the region and of the sweep.
  const TetMesh t = boundary_only(shapes::capsule_union({{Vec3(-0.6, 0, 0), Vec3(-0.6, 0, 1.4), 0.35},
                                                         {Vec3(0.6, 0, 0), Vec3(0.6, 0, 1.4), 0.35},
                                                         {Vec3(0, 0, 1.4), Vec3(0, 0, 3.5), 0.95}},
                                                        0.1, 0.06));
  const std::vector<int> region = vertices_where(t, [](const Vec3& x) { return x.z() <= 1.2; });
  std::vector<RegionTrim> trims;
  const std::vector<int> kept = trim_bulging_regions(t, region, 1.5, 1.1, &trims);
  ASSERT_EQ(trims.size(), 1u);
  EXPECT_EQ(trims[0].caps, 2);
  EXPECT_LE(trims[0].bulge_after, 1.1);
  EXPECT_EQ(trims[0].vertices_after, int(kept.size()));
  EXPECT_TRUE(std::includes(region.begin(), region.end(), kept.begin(), kept.end()));
  // Each foot keeps its sole (the lowest point of each is in), and nothing
  // of the crotch or the legs' walls above the soles is.
  double left = 1e9, right = 1e9, left_kept = 1e9, right_kept = 1e9, highest_kept = -1e9;
  for (int v : region) (t.V(v, 0) < 0 ? left : right) = std::min(t.V(v, 0) < 0 ? left : right, t.V(v, 2));
  for (int v : kept) {
    (t.V(v, 0) < 0 ? left_kept : right_kept) = std::min(t.V(v, 0) < 0 ? left_kept : right_kept, t.V(v, 2));
    highest_kept = std::max(highest_kept, t.V(v, 2));
  }
  EXPECT_EQ(left_kept, left);
  EXPECT_EQ(right_kept, right);
  EXPECT_LT(highest_kept, -0.35 + 0.3 * 0.35);
  // The same legs apart (no crotch in the region): each foot is its own
  // patch, a shallow cap already, and stays.
  const std::vector<int> feet = vertices_where(t, [](const Vec3& x) { return x.z() <= -0.25; });
  trims.clear();
  EXPECT_EQ(trim_bulging_regions(t, feet, 1.5, 1.1, &trims), feet);
  EXPECT_TRUE(trims.empty());
}

TEST(LevelValues, SlicesKeepClearOfSaddles) {
  const std::vector<double> uniform = uniform_level_values(10);  // 0.05, 0.15, ...
  // A saddle 0.002 above the level 0.45 and two close saddles around 0.75.
  const std::vector<double> v = level_values_clear_of(uniform, {0.452, 0.747, 0.752}, 0.03);
  ASSERT_EQ(v.size(), uniform.size());
  EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
  for (double x : v)
    for (double s : {0.452, 0.747, 0.752}) EXPECT_GE(std::abs(x - s), 0.03 - 1e-12) << x;
  EXPECT_NEAR(v[4], 0.452 - 0.03, 1e-9);  // was below its saddle: stays below
  EXPECT_NEAR(v[7], 0.747 - 0.03, 1e-9);  // nearer the upper one, so below it, and on past the lower
  EXPECT_EQ(v[0], uniform[0]);
  // The sweep's own rule: a third of the spacing.
  const std::vector<double> w = sweep_level_values(10, {0.452});
  EXPECT_NEAR(w[4], 0.452 - 1.0 / 30, 1e-9);
}

}  // namespace
}  // namespace hexsweep
