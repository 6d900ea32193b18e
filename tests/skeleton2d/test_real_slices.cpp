// Layouts on real slices: procedural shape -> TetGen -> harmonic field ->
// marching-tets level sets -> LSCM flattening -> build_layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "field/harmonic_field.h"
#include "shapes/procedural.h"
#include "skeleton2d/build_layouts.h"
#include "skeleton2d/layout_vtp.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

std::vector<SliceComponent> sweep_of(const SurfaceMesh& s, const std::function<bool(const Vec3&)>& is_min,
                                     const std::function<bool(const Vec3&)>& is_max, int levels, double tet_size) {
  TetrahedralizeConfig tc;
  tc.tet_size = tet_size;
  const TetMesh tet = tetrahedralize(s, tc);
  std::vector<int> mn, mx;
  for (int v = 0; v < tet.V.rows(); ++v) {
    if (tet.vertex_surface_triangle(v) < 0) continue;
    const Vec3 x = tet.V.row(v).transpose();
    if (is_min(x)) mn.push_back(v);
    else if (is_max(x)) mx.push_back(v);
  }
  const SweepField f = solve_harmonic(tet, mn, mx);
  std::vector<LevelSet> ls = extract_level_sets(tet, f.u, levels);
  require_disk_slices(ls);
  flatten_level_sets(ls);
  std::vector<SliceComponent> out;
  for (auto& l : ls) {
    EXPECT_EQ(l.components.size(), 1u);
    out.push_back(l.components[0]);
  }
  return out;
}

void expect_fold_free(const std::vector<SliceLayout>& L, const LayoutStats& st) {
  ASSERT_EQ(L.size(), st.slices.size());
  EXPECT_EQ(st.folded_quads, 0);
  EXPECT_EQ(st.degenerate_quads_3d, 0);
  EXPECT_GT(st.min_quad_area_uv, 0);
  for (const auto& si : st.slices) {
    EXPECT_GT(si.min_corner_cross_uv, 0);  // convex quads after smoothing
    EXPECT_GE(si.min_corner_sine_uv, si.min_corner_sine_before);
  }
  for (const auto& p : st.chains.smoothed) {
    int descents = 0;
    for (int j = 0; j < 4; ++j) descents += p[size_t((j + 1) % 4)].s < p[size_t(j)].s;
    EXPECT_EQ(descents, 1);
  }
}

}  // namespace

TEST(RealSlices, CylinderCornersEvenAndStable) {
  const double H = 4;
  const auto sweep = sweep_of(
      shapes::cylinder(1.0, H, 32), [](const Vec3& x) { return x.z() < 1e-9; },
      [H](const Vec3& x) { return x.z() > H - 1e-9; }, 20, 0.07);
  LayoutStats st;
  const auto L = build_layouts(sweep, LayoutConfig{}, &st);
  expect_fold_free(L, st);
  for (size_t i = 0; i < L.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      const Vec3 a = L[i].boundary_corners[size_t(c)], b = L[i].boundary_corners[size_t((c + 1) % 4)];
      double d = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
      while (d < 0) d += 2 * M_PI;
      EXPECT_NEAR(d * 180 / M_PI, 90.0, 10.0) << "slice " << i;
      if (i > 0) {
        const Vec3 p = L[i - 1].boundary_corners[size_t(c)];
        EXPECT_LT(Vec2(a.x() - p.x(), a.y() - p.y()).norm(), 0.15) << "slice " << i;
      }
    }
  }
}

TEST(RealSlices, EllipticCylinderTwoEndsNearLongAxis) {
  const double H = 3;
  const auto sweep = sweep_of(
      shapes::elliptic_cylinder(2.5, 1.0, H, 48), [](const Vec3& x) { return x.z() < 1e-9; },
      [H](const Vec3& x) { return x.z() > H - 1e-9; }, 12, 0.07);
  LayoutStats st;
  const auto L = build_layouts(sweep, LayoutConfig{}, &st);
  expect_fold_free(L, st);
  EXPECT_GE(st.two_ends, 10);
  for (const auto& l : L)
    for (const auto& p : l.boundary_corners) EXPECT_GT(std::abs(p.x()), 0.55 * 2.5) << p.transpose();
}

TEST(RealSlices, TwistedUTubeIsFoldFreeAndWritesVtp) {
  const auto sweep = sweep_of(
      shapes::twisted_u_tube(24), [](const Vec3& x) { return x.y() < 1e-6 && x.x() < 0; },
      [](const Vec3& x) { return x.y() < 1e-6 && x.x() > 0; }, 30, 0.06);
  LayoutStats st;
  const auto L = build_layouts(sweep, LayoutConfig{}, &st);
  expect_fold_free(L, st);
  EXPECT_LE(st.chains.roughness_after, st.chains.roughness_before + 1e-9);
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexsweep_layout_vtp_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_layouts_vtp(dir.string(), L, &st, &sweep);
  EXPECT_TRUE(fs::exists(dir / "corners.vtp"));
  EXPECT_TRUE(fs::exists(dir / ("layout_" + std::to_string(L[0].level) + "_0.vtp")));
  EXPECT_GT(fs::file_size(dir / "corners.vtp"), 100u);
  fs::remove_all(dir);
}
