// Binary VTK XML output (appended raw and zlib-compressed, the default) against
// the ASCII form: our reader gets identical values from every encoding, VTK's
// own reader (python3-vtk9) sees the same data set in each, and damaged binary
// files give one-line errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "io/read_vtk_xml.h"
#include "io/temp_dir.h"
#include "io/volume_mesh_io.h"
#include "io/vtk_readback.h"
#include "io/vtk_writer.h"
#include "mesh/error.h"

using namespace hexsweep;

namespace {

const VtkEncoding kAll[] = {VtkEncoding::zlib, VtkEncoding::raw, VtkEncoding::ascii};
const char* name(VtkEncoding e) {
  return e == VtkEncoding::zlib ? "zlib" : e == VtkEncoding::raw ? "raw" : "ascii";
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An n x n x n grid of hexes with irrational coordinates (every bit matters)
// and integer and vector cell/point data; large enough for several zlib blocks.
VtkUnstructuredGrid hex_grid(int n) {
  VtkUnstructuredGrid g;
  const int m = n + 1;
  g.points.resize(m * m * m, 3);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        g.points.row(i + m * (j + m * k)) << i / 3.0 + 1e-9 * j, j / 7.0 - 0.1 * k * k, std::sqrt(2.0) * k;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto v = [&](int a, int b, int c) { return std::int64_t((i + a) + m * ((j + b) + m * (k + c))); };
        g.add_cell(vtk_hexahedron, {v(0, 0, 0), v(1, 0, 0), v(1, 1, 0), v(0, 1, 0), v(0, 0, 1), v(1, 0, 1),
                                    v(1, 1, 1), v(0, 1, 1)});
      }
  const Eigen::Index nc = Eigen::Index(g.types.size());
  Eigen::MatrixXd sj(nc, 1), id(nc, 1), vec(g.points.rows(), 3);
  for (Eigen::Index c = 0; c < nc; ++c) {
    sj(c, 0) = std::cos(double(c)) / 3.0;
    id(c, 0) = double(c % 7) - 3;  // negative ids too
  }
  vec = g.points * 0.5;
  // A Float32 diagnostic next to the Float64 one (hex.vtu stores its scaled Jacobian so).
  g.cell_data = {{"scaled_jacobian", sj, false}, {"block", id, true}, {"sj32", sj, false, true}};
  g.point_data = {{"half", vec, false}};
  return g;
}

void expect_same_values(const VtkXmlArray* a, const std::vector<double>& want, const std::string& what) {
  ASSERT_NE(a, nullptr) << what;
  ASSERT_EQ(a->values.size(), want.size()) << what;
  for (size_t i = 0; i < want.size(); ++i) ASSERT_EQ(a->values[i], want[i]) << what << " value " << i;
}

std::vector<double> tuples(const Eigen::MatrixXd& m) {
  std::vector<double> v;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(m(i, j));
  return v;
}

// The values a Float32 array holds: each rounded to the nearest float.
std::vector<double> float_tuples(const Eigen::MatrixXd& m) {
  std::vector<double> v = tuples(m);
  for (double& x : v) x = double(float(x));
  return v;
}

}  // namespace

TEST(VtkBinary, EveryEncodingReadsBackIdenticalByOurReader) {
  test::TempDir dir("vtkbin");
  const VtkUnstructuredGrid g = hex_grid(24);  // 15625 points: 375 kB of coordinates, two zlib blocks
  std::map<VtkEncoding, size_t> size;
  for (VtkEncoding e : kAll) {
    const std::string path = dir.file(std::string(name(e)) + ".vtu");
    write_vtu(path, g, e);
    const std::string text = slurp(path);
    size[e] = text.size();
    EXPECT_EQ(text.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos, e == VtkEncoding::zlib);
    EXPECT_EQ(text.find("<AppendedData encoding=\"raw\">") != std::string::npos, e != VtkEncoding::ascii);
    const VtkXmlFile f = read_vtk_xml_file(path);
    EXPECT_EQ(f.type, "UnstructuredGrid");
    EXPECT_EQ(f.count("NumberOfPoints"), g.points.rows());
    EXPECT_EQ(f.count("NumberOfCells"), Eigen::Index(g.types.size()));
    expect_same_values(f.find("Points", ""), tuples(g.points), name(e));
    expect_same_values(f.find("CellData", "scaled_jacobian"), tuples(g.cell_data[0].values), name(e));
    expect_same_values(f.find("CellData", "block"), tuples(g.cell_data[1].values), name(e));
    expect_same_values(f.find("CellData", "sj32"), float_tuples(g.cell_data[2].values), name(e));
    EXPECT_NE(text.find("type=\"Float32\" Name=\"sj32\""), std::string::npos) << name(e);
    EXPECT_NE(text.find("type=\"Float64\" Name=\"scaled_jacobian\""), std::string::npos) << name(e);
    expect_same_values(f.find("PointData", "half"), tuples(g.point_data[0].values), name(e));
    EXPECT_EQ(f.find("PointData", "half")->components, 3);
    expect_same_values(f.find("Cells", "connectivity"),
                       std::vector<double>(g.connectivity.begin(), g.connectivity.end()), name(e));
    expect_same_values(f.find("Cells", "offsets"), std::vector<double>(g.offsets.begin(), g.offsets.end()),
                       name(e));
    // The hex reader on top gets the mesh itself.
    const HexMesh m = read_hex_mesh(path);
    ASSERT_EQ(m.V.rows(), g.points.rows());
    EXPECT_EQ(Eigen::MatrixX3d(m.V), g.points);
    ASSERT_EQ(m.H.rows(), Eigen::Index(g.types.size()));
    for (Eigen::Index h = 0; h < m.H.rows(); ++h)
      for (int k = 0; k < 8; ++k) ASSERT_EQ(m.H(h, k), g.connectivity[size_t(8 * h + k)]);
  }
  EXPECT_LT(size[VtkEncoding::zlib], size[VtkEncoding::raw]);
  EXPECT_LT(size[VtkEncoding::raw], size[VtkEncoding::ascii]);
}

TEST(VtkBinary, Float32KeepsTheSignOfTinyValues) {
  // A cell quality of 1e-50 is positive (not degenerate): rounding it to the
  // float 0 would change its verdict, so it becomes the smallest float.
  test::TempDir dir("vtkf32");
  VtkUnstructuredGrid g = hex_grid(1);
  Eigen::MatrixXd q(1, 1);
  for (double x : {1e-50, -1e-50, 0.0, 0.5}) {
    q(0, 0) = x;
    g.cell_data = {{"q", q, false, true}};
    for (VtkEncoding e : kAll) {
      const std::string path = dir.file(std::string(name(e)) + ".vtu");
      write_vtu(path, g, e);
      const VtkXmlFile f = read_vtk_xml_file(path);
      const VtkXmlArray* a = f.find("CellData", "q");
      ASSERT_NE(a, nullptr);
      ASSERT_EQ(a->values.size(), 1u);
      const double got = a->values[0];
      EXPECT_EQ(got > 0, x > 0) << x << " " << name(e);
      EXPECT_EQ(got < 0, x < 0) << x << " " << name(e);
      if (std::abs(x) > 1e-40 || x == 0)
        EXPECT_EQ(got, double(float(x))) << name(e);
      else
        EXPECT_EQ(std::abs(got), double(std::numeric_limits<float>::denorm_min())) << name(e);
    }
  }
}

TEST(VtkBinary, SameBytesForAnyRunAndDeterministic) {
  test::TempDir dir("vtkdet");
  const VtkUnstructuredGrid g = hex_grid(20);
  write_vtu(dir.file("a.vtu"), g);
  write_vtu(dir.file("b.vtu"), g);
  EXPECT_EQ(slurp(dir.file("a.vtu")), slurp(dir.file("b.vtu")));
}

TEST(VtkBinary, MeshWriterWritesTheBytesOfTheGridWriter) {
  // write_vtu from a cell matrix (hex.vtu, tet meshes) encodes the ids block
  // by block from the matrix: the same file as through a grid.
  test::TempDir dir("vtkmat");
  const VtkUnstructuredGrid g = hex_grid(24);  // several zlib blocks of connectivity
  Eigen::MatrixXi H(Eigen::Index(g.types.size()), 8);
  for (Eigen::Index c = 0; c < H.rows(); ++c)
    for (int k = 0; k < 8; ++k) H(c, k) = int(g.connectivity[size_t(8 * c + k)]);
  for (VtkEncoding e : kAll) {
    write_vtu(dir.file("grid.vtu"), g, e);
    write_vtu(dir.file("matrix.vtu"), g.points, H, vtk_hexahedron, g.point_data, g.cell_data, e);
    EXPECT_EQ(slurp(dir.file("grid.vtu")), slurp(dir.file("matrix.vtu"))) << name(e);
  }
  H(3, 2) = int(g.points.rows());
  EXPECT_THROW(write_vtu(dir.file("bad.vtu"), g.points, H, vtk_hexahedron, {}, {}), InternalError);
}

TEST(VtkBinary, VtkReadsEveryEncodingAsTheAsciiForm) {
  const std::string py = test::vtk_python();
  if (py.empty()) GTEST_SKIP() << "python3-vtk9 not available";
  test::TempDir dir("vtkbinpy");
  const VtkUnstructuredGrid g = hex_grid(24);
  std::string ascii_summary;
  for (VtkEncoding e : {VtkEncoding::ascii, VtkEncoding::raw, VtkEncoding::zlib}) {
    const std::string path = dir.file(std::string(name(e)) + ".vtu");
    write_vtu(path, g, e);
    const std::string s = test::vtk_summary(py, path);
    EXPECT_EQ(s.find("error"), std::string::npos) << s;
    EXPECT_EQ(test::summary_line(s, "points"), std::to_string(g.points.rows())) << s;
    EXPECT_EQ(test::summary_line(s, "cellarray block"), "1 int -3 3") << s;
    EXPECT_EQ(test::summary_line(s, "cellarray sj32").rfind("1 float ", 0), 0u) << s;  // VTK reads it as Float32
    if (e == VtkEncoding::ascii)
      ascii_summary = s;
    else
      EXPECT_EQ(s, ascii_summary) << name(e);  // same bounds, ranges (17 digits) and volume
  }
  // Poly data with lines, polygons and vertices in the compressed form.
  VtkPolyData p;
  p.points = g.points.topRows(10);
  p.lines = {{0, 1, 2}, {3, 4}};
  p.polys = {{5, 6, 7}};
  p.verts = {{9}};
  Eigen::MatrixXd kind(4, 1);
  kind << 4, 0, 1, 2;
  p.cell_data.push_back({"kind", kind, true});
  for (VtkEncoding e : kAll) {
    const std::string path = dir.file(std::string(name(e)) + ".vtp");
    write_vtp(path, p, e);
    const std::string s = test::vtk_summary(py, path);
    EXPECT_EQ(test::summary_line(s, "points"), "10") << s;
    EXPECT_EQ(test::summary_line(s, "cells"), "4") << s;
    EXPECT_EQ(test::summary_line(s, "types"), "1 3 4 5") << s;
    EXPECT_EQ(test::summary_line(s, "cellarray kind"), "1 int 0 4") << s;
    const VtkXmlFile f = read_vtk_xml_file(path);
    expect_same_values(f.find("Lines", "connectivity"), {0, 1, 2, 3, 4}, name(e));
    expect_same_values(f.find("Lines", "offsets"), {3, 5}, name(e));
    expect_same_values(f.find("CellData", "kind"), {4, 0, 1, 2}, name(e));
  }
}

TEST(VtkBinary, DamagedFilesGiveOneLineErrors) {
  test::TempDir dir("vtkbad");
  const VtkUnstructuredGrid g = hex_grid(6);
  write_vtu(dir.file("good.vtu"), g);
  const std::string good = slurp(dir.file("good.vtu"));
  auto expect_error = [&](const std::string& file, const std::string& content, const std::string& problem) {
    const std::string path = dir.write(file, content);
    try {
      read_hex_mesh(path);
      ADD_FAILURE() << file << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(problem), std::string::npos)
          << file << ": '" << what << "' lacks '" << problem << "'";
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  };
  // Cut inside the appended data: the closing tag is gone.
  expect_error("cut.vtu", good.substr(0, good.size() - 200), "truncated");
  // Flip bytes inside the compressed stream of the first array (after its header).
  std::string flipped = good;
  const size_t data = flipped.find('_', flipped.find("<AppendedData")) + 1 + 8 * 4 + 2;
  for (size_t i = data; i < data + 16; ++i) flipped[i] = char(flipped[i] ^ 0x5a);
  expect_error("flip.vtu", flipped, "corrupt zlib");
  // A compressor we do not know.
  std::string lz4 = good;
  lz4.replace(lz4.find("vtkZLibDataCompressor"), 21, "vtkLZ4DataCompressor");
  expect_error("lz4.vtu", lz4, "compressor 'vtkLZ4DataCompressor' is not supported");
}
