// Scaled Jacobian: closed-form cases, histogram summary, and a cross-check
// against VTK's vtkMeshQuality (Verdict) through python3-vtk9.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "hex_test_meshes.h"
#include "mesh/error.h"
#include "quality/scaled_jacobian.h"

using namespace hexsweep;

namespace {

std::array<Vec3, 8> unit_cube() {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
          Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
}

void write_legacy_vtk(const std::string& path, const HexMesh& m) {
  std::ofstream out(path);
  out.precision(17);
  out << "# vtk DataFile Version 3.0\nhexsweep test\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << m.V.rows() << " double\n";
  for (int v = 0; v < m.V.rows(); ++v) out << m.V(v, 0) << " " << m.V(v, 1) << " " << m.V(v, 2) << "\n";
  out << "CELLS " << m.H.rows() << " " << 9 * m.H.rows() << "\n";
  for (int h = 0; h < m.H.rows(); ++h) {
    out << 8;
    for (int k = 0; k < 8; ++k) out << " " << m.H(h, k);
    out << "\n";
  }
  out << "CELL_TYPES " << m.H.rows() << "\n";
  for (int h = 0; h < m.H.rows(); ++h) out << "12\n";
}

// Runs vtkMeshQuality (hex scaled Jacobian) on legacy .vtk files in one python
// process (importing vtk takes seconds). Returns one vector per file, or nothing
// when no python3 can import vtk (the Debian package lives in /usr/bin's python).
std::vector<std::vector<double>> vtk_scaled_jacobians(const std::vector<std::string>& paths,
                                                      const std::string& script) {
  {
    std::ofstream py(script);
    py << "import sys\n"
          "try:\n    import vtk\nexcept ImportError:\n    print('NOVTK'); sys.exit(0)\n"
          "for k, path in enumerate(sys.argv[1:]):\n"
          "    r = vtk.vtkUnstructuredGridReader(); r.SetFileName(path); r.Update()\n"
          "    q = vtk.vtkMeshQuality(); q.SetInputData(r.GetOutput())\n"
          "    q.SetHexQualityMeasureToScaledJacobian(); q.Update()\n"
          "    a = q.GetOutput().GetCellData().GetArray('Quality')\n"
          "    for i in range(a.GetNumberOfTuples()): print(k, repr(a.GetValue(i)))\n";
  }
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    std::string cmd = std::string(python) + " " + script;
    for (const auto& p : paths) cmd += " " + p;
    cmd += " 2>/dev/null";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) continue;
    std::vector<std::vector<double>> values(paths.size());
    bool novtk = false, any = false;
    char line[256];
    while (std::fgets(line, sizeof line, pipe)) {
      any = true;
      if (std::string(line).rfind("NOVTK", 0) == 0) {
        novtk = true;
        break;
      }
      char* end = nullptr;
      const long k = std::strtol(line, &end, 10);
      if (k >= 0 && size_t(k) < paths.size()) values[size_t(k)].push_back(std::strtod(end, nullptr));
    }
    pclose(pipe);
    if (any && !novtk) return values;
  }
  return {};
}

HexMesh perturbed_grid(int n, double amplitude, unsigned seed) {
  HexMesh m = test::structured_box(n, n, n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude / n, amplitude / n);
  for (int v = 0; v < m.V.rows(); ++v)
    for (int c = 0; c < 3; ++c) m.V(v, c) += u(rng);
  return m;
}

}  // namespace

TEST(ScaledJacobian, ClosedFormCases) {
  auto p = unit_cube();
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(p), 1.0);
  // Scaling and translating do not change it.
  for (auto& q : p) q = 3.0 * q + Vec3(1, -2, 5);
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(p), 1.0);
  // A parallelepiped sheared by t: every frame has det / lengths = 1 / sqrt(1 + t^2).
  p = unit_cube();
  const double t = 0.7;
  for (auto& q : p) q.x() += t * q.y();
  EXPECT_NEAR(hex_scaled_jacobian(p), 1.0 / std::sqrt(1 + t * t), 1e-15);
  // The mirror image is fully inverted.
  p = unit_cube();
  for (auto& q : p) q.z() = -q.z();
  EXPECT_DOUBLE_EQ(hex_scaled_jacobian(p), -1.0);
  // A collapsed edge is degenerate: 0 (Verdict would say 1e30).
  p = unit_cube();
  p[1] = p[0];
  EXPECT_EQ(hex_scaled_jacobian(p), 0.0);
  // A flat hex: all frames have zero determinant.
  p = unit_cube();
  for (auto& q : p) q.z() = 0;
  EXPECT_EQ(hex_scaled_jacobian(p), 0.0);
  // One corner pushed through the opposite face inverts that corner's frame.
  p = unit_cube();
  p[6] = Vec3(0.2, 0.2, 0.2);
  EXPECT_LT(hex_scaled_jacobian(p), 0.0);
}

TEST(ScaledJacobian, SummaryHistogramAndWorst) {
  Eigen::VectorXd v(6);
  v << 1.0, -0.5, 0.0, 0.05, 0.95, 0.1;
  const QualitySummary s = summarize_quality(v);
  ASSERT_EQ(s.bin_edges.size(), 12u);
  ASSERT_EQ(s.histogram.size(), 11u);
  EXPECT_DOUBLE_EQ(s.min, -0.5);
  EXPECT_NEAR(s.mean, 1.6 / 6, 1e-15);
  EXPECT_EQ(s.inverted, 2);  // -0.5 and 0
  EXPECT_EQ(s.histogram[0], 2);   // [-1, 0]
  EXPECT_EQ(s.histogram[1], 2);   // (0, 0.1]: 0.05 and 0.1
  EXPECT_EQ(s.histogram[10], 2);  // (0.9, 1]
  int total = 0;
  for (int c : s.histogram) total += c;
  EXPECT_EQ(total, 6);
  EXPECT_EQ(s.worst, (std::vector<int>{1, 2, 3, 5, 4, 0}));
  EXPECT_THROW(summarize_quality(v, {0.0, 0.0, 1.0}), ConfigError);
  const QualitySummary empty = summarize_quality(Eigen::VectorXd());
  EXPECT_EQ(empty.inverted, 0);
  EXPECT_TRUE(empty.worst.empty());
}

TEST(ScaledJacobian, MatchesVtkMeshQuality) {
  struct Case {
    HexMesh mesh;
    const char* name;
  };
  std::vector<Case> cases = {{perturbed_grid(5, 0.2, 1), "mild"},
                             {perturbed_grid(5, 0.6, 2), "strong"},
                             {perturbed_grid(4, 1.2, 3), "tangled"},
                             {test::ogrid_cylinder(3, 2, 2), "ogrid"}};
  // Random hexes: eight arbitrary points each, most of them inverted somewhere.
  {
    HexMesh r;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    r.V.resize(8 * 200, 3);
    r.H.resize(200, 8);
    for (int h = 0; h < 200; ++h)
      for (int k = 0; k < 8; ++k) {
        r.V.row(8 * h + k) << u(rng), u(rng), u(rng);
        r.H(h, k) = 8 * h + k;
      }
    cases.push_back({r, "random"});
  }
  const std::string dir = ::testing::TempDir();
  std::vector<std::string> paths;
  for (const Case& c : cases) {
    paths.push_back(dir + "/hexsweep_sj_" + c.name + ".vtk");
    write_legacy_vtk(paths.back(), c.mesh);
  }
  const std::string script = dir + "/hexsweep_sj.py";
  const auto ref = vtk_scaled_jacobians(paths, script);
  for (const auto& p : paths) std::remove(p.c_str());
  std::remove(script.c_str());
  if (ref.empty()) GTEST_SKIP() << "python3 cannot import vtk (python3-vtk9 not installed)";
  int negative = 0, positive = 0;
  for (size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    ASSERT_EQ(ref[k].size(), size_t(c.mesh.H.rows())) << c.name;
    const Eigen::VectorXd ours = scaled_jacobians(c.mesh);
    for (int h = 0; h < c.mesh.H.rows(); ++h) {
      EXPECT_NEAR(ours[h], ref[k][size_t(h)], 1e-12) << c.name << " hex " << h;
      (ours[h] <= 0 ? negative : positive)++;
    }
  }
  // The cases must exercise both signs, or the comparison proves little.
  EXPECT_GT(negative, 50);
  EXPECT_GT(positive, 100);
}

TEST(ScaledJacobian, RejectsOutOfRangeVertexIds) {
  HexMesh m = test::structured_box(1, 1, 1);
  m.H(0, 3) = 99;
  EXPECT_THROW(scaled_jacobians(m), InputError);
}
