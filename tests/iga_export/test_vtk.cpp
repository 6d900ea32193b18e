// The Bezier .vtu read back by VTK itself (Debian python3-vtk9): cell count,
// cell type 79, bounds of the Bezier nets, and VTK's own evaluation of every
// rational Bezier hexahedron at interior parametric points equals our spline
// evaluation at the matching parameters (this pins down the node ordering,
// the degrees and the weights).
#include <gtest/gtest.h>

#include <sstream>

#include "iga_export/multipatch_io.h"
#include "iga_export/vtk_bezier.h"
#include "iga_test_shapes.h"
#include "spline/bezier_extraction.h"
#include "spline/spline_eval.h"

using namespace hexsweep;

namespace {

std::string python_with_vtk() {
  for (const char* py : {"/usr/bin/python3", "python3"})
    if (test::run_command(std::string(py) + " -c 'import vtk' >/dev/null 2>&1") == 0) return py;
  return {};
}

TEST(VtkBezier, PointIndexIsAPermutation) {
  for (const auto& d : std::vector<std::array<int, 3>>{{1, 1, 1}, {2, 2, 2}, {3, 1, 2}, {2, 4, 3}}) {
    const int n = (d[0] + 1) * (d[1] + 1) * (d[2] + 1);
    std::vector<int> seen(size_t(n), 0);
    for (int k = 0; k <= d[2]; ++k)
      for (int j = 0; j <= d[1]; ++j)
        for (int i = 0; i <= d[0]; ++i) {
          const int m = vtk_hex_point_index(i, j, k, d[0], d[1], d[2]);
          ASSERT_GE(m, 0);
          ASSERT_LT(m, n);
          ++seen[size_t(m)];
        }
    for (int s : seen) EXPECT_EQ(s, 1);
  }
  // Corners in VTK hexahedron order, first edge node after them.
  EXPECT_EQ(vtk_hex_point_index(2, 2, 0, 2, 2, 2), 2);
  EXPECT_EQ(vtk_hex_point_index(0, 2, 2, 2, 2, 2), 7);
  EXPECT_EQ(vtk_hex_point_index(1, 0, 0, 2, 2, 2), 8);
}

TEST(VtkBezier, SameBytesEveryTime) {
  const Multipatch mp = test::ogrid_cylinder(true);
  const std::string a = test::temp_path("det_a.vtu"), b = test::temp_path("det_b.vtu");
  write_multipatch(a, mp);
  write_multipatch(b, mp);
  EXPECT_EQ(test::slurp(a), test::slurp(b));
  EXPECT_NE(test::slurp(a).find("<CellData HigherOrderDegrees=\"HigherOrderDegrees\">"), std::string::npos);
}

TEST(VtkBezier, VtkEvaluatesOurCellsLikeOurSplines) {
  const std::string py = python_with_vtk();
  if (py.empty()) GTEST_SKIP() << "python3 with vtk not installed";
  const Multipatch mp = test::ogrid_cylinder(true);
  const std::string path = test::temp_path("bezier.vtu");
  write_multipatch(path, mp);
  const std::vector<Vec3> pc = {{0.5, 0.5, 0.5}, {0.1, 0.7, 0.3}, {1.0, 0.0, 0.25}, {0.9, 0.95, 0.05}};
  std::string args;
  for (const Vec3& p : pc) args += " " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
  std::string out;
  ASSERT_EQ(test::run_command(py + " " + HEXSWEEP_SOURCE_DIR + "/tests/iga_export/vtk_check.py '" + path + "'" + args + " 2>&1", &out), 0)
      << out;
  // Our expectation: cells per patch (e0 fastest), the Bezier net bounds.
  struct Cell {
    int patch;
    Vec3 lo, hi;
  };
  std::vector<Cell> cells;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  long long points = 0;
  for (size_t p = 0; p < mp.patches.size(); ++p) {
    const SplineVolume net = bezier_refinement(mp.patches[p]);  // shared Bezier points
    points += net.control_points.rows();
    lo = lo.cwiseMin(net.control_points.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(net.control_points.colwise().maxCoeff().transpose());
    for (const BezierElement& el : extract_bezier_elements(mp.patches[p]))  // e0 fastest, as the writer
      cells.push_back({int(p), Vec3(el.lo[0], el.lo[1], el.lo[2]), Vec3(el.hi[0], el.hi[1], el.hi[2])});
  }
  std::istringstream in(out);
  std::string tag;
  int checked = 0;
  double worst = 0;
  std::vector<int> types;
  while (in >> tag) {
    if (tag == "N") {
      long long nc, np;
      in >> nc >> np;
      EXPECT_EQ(nc, (long long)cells.size());
      EXPECT_EQ(np, points);
    } else if (tag == "T") {
      int t;
      in >> t;
      types.push_back(t);
    } else if (tag == "X") {
      double b[6];
      for (double& x : b) in >> x;
      for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(b[2 * d], lo[d], 1e-14);
        EXPECT_NEAR(b[2 * d + 1], hi[d], 1e-14);
      }
    } else if (tag == "C") {
      int i, patch;
      Vec3 x;
      in >> i >> patch >> x[0] >> x[1] >> x[2];
      ASSERT_LT(i, int(cells.size()));
      EXPECT_EQ(patch, cells[size_t(i)].patch);
      const Vec3& r = pc[size_t(checked % int(pc.size()))];
      const Cell& c = cells[size_t(i)];
      const Vec3 uvw = c.lo + r.cwiseProduct(c.hi - c.lo);
      const Vec3 ours = evaluate(mp.patches[size_t(c.patch)], uvw);
      worst = std::max(worst, (ours - x).norm());
      ++checked;
    } else {
      FAIL() << "unexpected output from VTK: " << out.substr(0, 2000);
    }
  }
  EXPECT_EQ(types, std::vector<int>{79});
  EXPECT_EQ(checked, int(cells.size() * pc.size()));
  EXPECT_LE(worst, 1e-12);
}

}  // namespace
