// VTU/VTP files are read back by VTK's own XML readers (python3-vtk9).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/vtk_readback.h"
#include "io/vtk_writer.h"
#include "mesh/error.h"
#include "shapes/procedural.h"

using namespace hexsweep;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("hexsweep_vtk_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string need_python() {
  const std::string py = test::vtk_python();
  return py;
}

}  // namespace

TEST(VtkWriter, UnitCubeHexAndTetReadBackByVtk) {
  const std::string py = need_python();
  if (py.empty()) GTEST_SKIP() << "python3-vtk9 not available";
  const fs::path dir = temp_dir("vtu");
  VtkUnstructuredGrid g;
  g.points.resize(9, 3);
  g.points << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 0.1, 0.2, 2.0 / 3.0;
  g.add_cell(vtk_hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  g.add_cell(vtk_tetra, {4, 5, 7, 8});
  Eigen::MatrixXd ids(2, 1);
  ids << 3, 7;
  Eigen::MatrixXd vec(9, 3);
  for (int i = 0; i < 9; ++i) vec.row(i) = g.points.row(i) * 2.0;
  g.cell_data.push_back({"block_id", ids, true});
  g.point_data.push_back({"twice", vec, false});
  const std::string path = (dir / "cube.vtu").string();
  write_vtu(path, g);

  const std::string s = test::vtk_summary(py, path);
  EXPECT_EQ(test::summary_line(s, "points"), "9") << s;
  EXPECT_EQ(test::summary_line(s, "cells"), "2") << s;
  EXPECT_EQ(test::summary_line(s, "types"), "10 12") << s;
  EXPECT_EQ(test::summary_line(s, "cellarray block_id"), "1 int 3 7") << s;
  EXPECT_EQ(test::summary_line(s, "pointarray twice"), "3 double 0 2") << s;
  const double tet = std::abs(tet_volume(g.points.row(4), g.points.row(5), g.points.row(7), g.points.row(8)));
  EXPECT_NEAR(std::stod(test::summary_line(s, "volume")), 1.0 + tet, 1e-14) << s;
  fs::remove_all(dir);
}

TEST(VtkWriter, CoordinatesRoundTripWith17Digits) {
  const fs::path dir = temp_dir("digits");
  VtkUnstructuredGrid g;
  g.points.resize(1, 3);
  g.points << 1.0 / 3.0, -2.0 / 7.0, 1e-300;
  g.add_cell(vtk_vertex, {0});
  const std::string path = (dir / "p.vtu").string();
  write_vtu(path, g, VtkEncoding::ascii);
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("<Points>");
  ASSERT_NE(at, std::string::npos);
  std::istringstream vals(text.substr(text.find('>', text.find("<DataArray", at)) + 1));
  double x, y, z;
  vals >> x >> y >> z;
  EXPECT_EQ(x, 1.0 / 3.0);
  EXPECT_EQ(y, -2.0 / 7.0);
  EXPECT_EQ(z, 1e-300);
  fs::remove_all(dir);
}

TEST(VtkWriter, SurfaceAsPolyDataReadBackByVtk) {
  const std::string py = need_python();
  if (py.empty()) GTEST_SKIP() << "python3-vtk9 not available";
  const fs::path dir = temp_dir("vtp");
  const SurfaceMesh s = shapes::torus(3.0, 1.0, 12);
  VtkPolyData p;
  p.points = s.V;
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) p.polys.push_back({s.F(f, 0), s.F(f, 1), s.F(f, 2)});
  p.lines.push_back({0, 1, 2});
  p.verts.push_back({5});
  Eigen::MatrixXd cid(Eigen::Index(2 + s.F.rows()), 1);
  for (Eigen::Index i = 0; i < cid.rows(); ++i) cid(i, 0) = double(i);
  p.cell_data.push_back({"cell_index", cid, true});
  const std::string path = (dir / "torus.vtp").string();
  write_vtp(path, p);
  const std::string out = test::vtk_summary(py, path);
  EXPECT_EQ(test::summary_line(out, "points"), std::to_string(s.V.rows())) << out;
  EXPECT_EQ(test::summary_line(out, "cells"), std::to_string(s.F.rows() + 2)) << out;
  EXPECT_EQ(test::summary_line(out, "types"), "1 4 5") << out;  // vertex, polyline, triangle
  EXPECT_EQ(test::summary_line(out, "cellarray cell_index"), "1 int 0 " + std::to_string(s.F.rows() + 1)) << out;
  fs::remove_all(dir);
}

TEST(VtkWriter, BadArrayThrowsAndLeavesNoFileAndKeepsOldOne) {
  const fs::path dir = temp_dir("bad");
  const std::string path = (dir / "x.vtu").string();
  { std::ofstream(path) << "old"; }
  VtkUnstructuredGrid g;
  g.points = Eigen::MatrixX3d::Zero(4, 3);
  g.add_cell(vtk_tetra, {0, 1, 2, 3});
  g.cell_data.push_back({"wrong_rows", Eigen::MatrixXd::Zero(3, 1), false});
  EXPECT_THROW(write_vtu(path, g), Error);
  g.cell_data.clear();
  g.add_cell(vtk_tetra, {0, 1, 2, 9});
  EXPECT_THROW(write_vtu(path, g), Error);
  std::ifstream in(path);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}
