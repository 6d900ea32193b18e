// Fold-free layouts on the bunny body: min at the base (lowest 2% of the
// height), max the top 30% (head top and ears), the slices used are the
// longest run of single-disk levels (body and head below the ears).
// Uses build-data/cgal/meshes/bunny00.off (closed); skipped when not fetched.
#include <gtest/gtest.h>

#include <filesystem>

#include "field/harmonic_field.h"
#include "io/read_surface.h"
#include "skeleton2d/build_layouts.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

TEST(BunnyLayouts, BodySlicesAreFoldFree) {
  const std::string path = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/bunny00.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "bunny00.off not fetched";
  SurfaceMesh s = read_surface(path);
  if (enclosed_volume(s) < 0) s.F.col(1).swap(s.F.col(2));
  TetrahedralizeConfig tc;
  tc.tet_size = 0.06;
  const TetMesh tet = tetrahedralize(s, tc);
  const double y0 = s.V.col(1).minCoeff(), y1 = s.V.col(1).maxCoeff(), h = y1 - y0;
  std::vector<int> mn, mx;
  for (int v = 0; v < tet.V.rows(); ++v) {
    if (tet.vertex_surface_triangle(v) < 0) continue;
    if (tet.V(v, 1) <= y0 + 0.02 * h) mn.push_back(v);
    else if (tet.V(v, 1) >= y1 - 0.30 * h) mx.push_back(v);
  }
  const SweepField f = solve_harmonic(tet, mn, mx);
  std::vector<LevelSet> levels = extract_level_sets(tet, f.u, 60);
  flatten_level_sets(levels);
  // Longest run of consecutive single-disk levels.
  size_t best_a = 0, best_n = 0, a = 0, n = 0;
  for (size_t i = 0; i < levels.size(); ++i) {
    const bool disk = levels[i].components.size() == 1 && levels[i].components[0].is_disk;
    if (!disk) {
      n = 0;
      continue;
    }
    if (n++ == 0) a = i;
    if (n > best_n) best_n = n, best_a = a;
  }
  ASSERT_GE(best_n, 30u) << "the bunny body should give a long run of disk slices";
  std::vector<SliceComponent> sweep;
  for (size_t i = best_a; i < best_a + best_n; ++i) sweep.push_back(levels[i].components[0]);
  LayoutStats st;
  LayoutConfig cfg;
  cfg.target_edge = 0;  // automatic
  const auto L = build_layouts(sweep, cfg, &st);
  ASSERT_EQ(L.size(), sweep.size());
  EXPECT_EQ(st.folded_quads, 0);
  EXPECT_EQ(st.degenerate_quads_3d, 0);
  EXPECT_GT(st.min_quad_area_uv, 0);
  EXPECT_EQ(st.flipped_map_triangles, 0);
  EXPECT_LT(st.chains.roughness_after, st.chains.roughness_before);
  // Finer resolution as the hex stage would ask for it: still fold-free.
  cfg.resolution = {12, 8, 4};
  LayoutStats st2;
  build_layouts(sweep, cfg, &st2);
  EXPECT_EQ(st2.folded_quads, 0);
  EXPECT_EQ(st2.degenerate_quads_3d, 0);
  RecordProperty("slices", int(L.size()));
  RecordProperty("two_ends", st.two_ends);
}
