// Round trips through every IGA format: write -> read gives the same degrees,
// knots, control points and weights (bit-for-bit for HDF5, <= 1e-15 relative
// for text), the same interfaces and boundary, and same bytes on a rewrite.
// Each interface read back is checked geometrically (both sides evaluate to
// the same points, 1e-12).
#include <gtest/gtest.h>

#include <cmath>

#include "iga_export/multipatch_io.h"
#include "spline/spline_eval.h"
#include "iga_test_shapes.h"
#include "mesh/error.h"

using namespace hexsweep;

namespace {

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::max(std::abs(a), std::abs(b))); }

void expect_same_patches(const Multipatch& a, const Multipatch& b, bool exact) {
  ASSERT_EQ(a.patches.size(), b.patches.size());
  double worst = 0;
  for (size_t p = 0; p < a.patches.size(); ++p) {
    const SplineVolume& x = a.patches[p];
    const SplineVolume& y = b.patches[p];
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(x.basis[size_t(d)].degree, y.basis[size_t(d)].degree);
      ASSERT_EQ(x.basis[size_t(d)].knots.size(), y.basis[size_t(d)].knots.size());
      for (size_t i = 0; i < x.basis[size_t(d)].knots.size(); ++i)
        worst = std::max(worst, rel(x.basis[size_t(d)].knots[i], y.basis[size_t(d)].knots[i]));
    }
    ASSERT_EQ(x.control_points.rows(), y.control_points.rows());
    ASSERT_EQ(x.rational(), y.rational());
    for (Eigen::Index i = 0; i < x.control_points.rows(); ++i) {
      for (int c = 0; c < 3; ++c) worst = std::max(worst, rel(x.control_points(i, c), y.control_points(i, c)));
      if (x.rational()) worst = std::max(worst, rel(x.weights[i], y.weights[i]));
    }
    if (exact) {
      EXPECT_TRUE(x.control_points == y.control_points);
      EXPECT_TRUE(x.weights == y.weights);
      for (int d = 0; d < 3; ++d) EXPECT_TRUE(x.basis[size_t(d)].knots == y.basis[size_t(d)].knots);
    }
  }
  EXPECT_LE(worst, exact ? 0.0 : 1e-15);
}

std::vector<std::pair<int, int>> boundary_set(const Multipatch& m) {
  std::vector<std::pair<int, int>> b;
  for (const auto& f : m.boundary) b.push_back({f.patch, f.side});
  std::sort(b.begin(), b.end());
  return b;
}

class RoundTrip : public ::testing::TestWithParam<std::tuple<std::string, bool>> {};

TEST_P(RoundTrip, SameSplinesTopologyAndBytes) {
  const auto [ext, reorient] = GetParam();
  const Multipatch mp = test::ogrid_cylinder(reorient);
  ASSERT_EQ(mp.patches.size(), 5u);
  ASSERT_EQ(mp.interfaces.size(), 8u);
  ASSERT_EQ(mp.boundary.size(), 14u);
  for (const auto& f : mp.interfaces) ASSERT_LE(iga::interface_mismatch(mp, f), 1e-12) << test::canonical(f);

  const std::string path = test::temp_path(std::string("rt") + (reorient ? "_re" : "") + ext);
  write_multipatch(path, mp);
  const std::string bytes = test::slurp(path);
  write_multipatch(path, mp);
  EXPECT_EQ(bytes, test::slurp(path)) << "writer is not deterministic";

  const Multipatch back = read_multipatch(path);
  expect_same_patches(mp, back, ext == ".h5");
  EXPECT_EQ(test::canonical_set(mp.interfaces), test::canonical_set(back.interfaces));
  EXPECT_EQ(boundary_set(mp), boundary_set(back));
  for (const auto& f : back.interfaces) EXPECT_LE(iga::interface_mismatch(back, f, 9), 1e-12) << ext << " " << test::canonical(f);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Combine(::testing::Values(".xml", ".mfem", ".txt", ".h5"), ::testing::Bool()));

TEST(RoundTripHdf5, QualityIsKept) {
  Multipatch mp = test::ogrid_cylinder(true);
  mp.quality.resize(mp.patches.size());
  mp.quality[1].status = "negative";
  mp.quality[1].min_det_bound = -0.25;
  mp.quality[1].negative_point = Vec3(0.1, 0.2, 0.3);
  mp.quality[2].remedy = "refined twice";
  mp.quality[3].deviation_max_rel = 1.0 / 3.0;
  const std::string path = test::temp_path("quality.h5");
  write_multipatch(path, mp);
  const Multipatch back = read_multipatch(path);
  ASSERT_EQ(back.quality.size(), mp.quality.size());
  for (size_t p = 0; p < mp.quality.size(); ++p) {
    EXPECT_EQ(back.quality[p].status, mp.quality[p].status);
    EXPECT_EQ(back.quality[p].remedy, mp.quality[p].remedy);
    EXPECT_EQ(back.quality[p].min_det_bound, mp.quality[p].min_det_bound);
    EXPECT_EQ(back.quality[p].deviation_max_rel, mp.quality[p].deviation_max_rel);
    EXPECT_TRUE(back.quality[p].negative_point == mp.quality[p].negative_point);
  }
}

TEST(RoundTripGeometry, CylinderIsExact) {
  // The test shape itself: points on the outer ring faces lie on the unit circle.
  const Multipatch mp = test::ogrid_cylinder(false);
  for (int q = 1; q <= 4; ++q)
    for (double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      const Vec3 x = evaluate(mp.patches[size_t(q)], domain_point(mp.patches[size_t(q)], Vec3(1.0, t, 0.4)));
      EXPECT_NEAR(std::hypot(x[0], x[1]), 1.0, 1e-14);
    }
}

TEST(RoundTripHdf5, H5dumpReadsIt) {
  if (test::run_command("command -v h5dump >/dev/null 2>&1") != 0) GTEST_SKIP() << "h5dump not installed";
  const std::string path = test::temp_path("dump.h5");
  write_multipatch(path, test::ogrid_cylinder(true));
  std::string out;
  ASSERT_EQ(test::run_command("h5dump -d /patches/3/degrees '" + path + "' 2>&1", &out), 0) << out;
  EXPECT_NE(out.find("(0): 2, 2, 2"), std::string::npos) << out;
  ASSERT_EQ(test::run_command("h5dump '" + path + "' 2>&1", &out), 0) << out;
  for (const char* s : {"ATTRIBUTE \"format_version\"", "GROUP \"4\"", "DATASET \"interfaces\"", "DATASET \"weights\"",
                        "\"hexsweep-multipatch\""})
    EXPECT_NE(out.find(s), std::string::npos) << s;
}

TEST(WriteErrors, UnknownExtensionAndBadData) {
  const Multipatch mp = test::ogrid_cylinder(false);
  EXPECT_THROW(write_multipatch(test::temp_path("x.stl"), mp), OutputError);
  Multipatch bad = mp;
  bad.patches[0].control_points(0, 0) = std::nan("");
  EXPECT_THROW(write_multipatch(test::temp_path("nan.xml"), bad), OutputError);
  EXPECT_THROW(write_multipatch("/nonexistent-dir/x.xml", mp), OutputError);
  EXPECT_THROW(write_multipatch("/nonexistent-dir/x.h5", mp), OutputError);
}

}  // namespace

namespace {

// MFEM's global form (knotvectors + weights + FiniteElementSpace): a hand-made
// single quadratic patch with bumps on edge 0, on the u=1 face and in the
// interior; the control net must come out in lattice order with the bumps
// where they belong.
TEST(MfemGlobalForm, ControlPointsLandOnTheLattice) {
  const Multipatch mp = read_multipatch(std::string(HEXSWEEP_TEST_DATA_DIR) + "/iga/mfem_global_cube.mfem");
  ASSERT_EQ(mp.patches.size(), 1u);
  const SplineVolume& v = mp.patches[0];
  ASSERT_EQ(v.control_points.rows(), 27);
  EXPECT_FALSE(v.rational());
  EXPECT_EQ(mp.boundary.size(), 6u);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        Vec3 want(0.5 * i, 0.5 * j, 0.5 * k);
        if (j == 0 && k == 0 && i == 1) want[1] -= 0.1;  // edge 0 = (v0, v1)
        if (i == 2 && j == 1 && k == 1) want[0] += 0.1;  // face {1,2,6,5} = u=1
        if (i == 1 && j == 1 && k == 1) want[2] += 0.1;  // interior
        EXPECT_TRUE(v.control_points.row(v.index(i, j, k)).transpose().isApprox(want, 1e-15) || want.isZero())
            << i << j << k << ": " << v.control_points.row(v.index(i, j, k));
      }
  EXPECT_TRUE(v.control_points.row(0).isZero());
}

}  // namespace
