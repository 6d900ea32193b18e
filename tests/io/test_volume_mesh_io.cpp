// Hex/tet mesh files: hand-made MEDIT and legacy VTK files (tests/data), VTU
// files written by VTK itself in all its encodings, round trips, bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "io/temp_dir.h"
#include "io/volume_mesh_io.h"
#include "io/vtk_readback.h"
#include "mesh/error.h"
#include "shapes/procedural.h"

using namespace hexsweep;

namespace {

const std::string kData = HEXSWEEP_TEST_DATA_DIR;

// The corner-frame Jacobian of every corner of every hex (VTK order), minimum.
double min_corner_jacobian(const HexMesh& m) {
  double lo = INFINITY;
  for (Eigen::Index h = 0; h < m.H.rows(); ++h)
    for (int c = 0; c < 8; ++c) {
      const Vec3 p = m.V.row(m.H(h, c));
      const auto& f = hex_topology::corner_frames[c];
      const Vec3 a = Vec3(m.V.row(m.H(h, f[0]))) - p, b = Vec3(m.V.row(m.H(h, f[1]))) - p,
                 d = Vec3(m.V.row(m.H(h, f[2]))) - p;
      lo = std::min(lo, a.cross(b).dot(d));
    }
  return lo;
}

// The two unit cubes of tests/data/two_hexes.*, as [0,2]x[0,1]x[0,1].
void expect_two_unit_cubes(const HexMesh& m, const std::string& what) {
  ASSERT_EQ(m.H.rows(), 2) << what;
  ASSERT_EQ(m.V.rows(), 12) << what;
  EXPECT_DOUBLE_EQ(min_corner_jacobian(m), 1.0) << what;  // unit cubes: every corner frame is orthonormal
  for (Eigen::Index h = 0; h < 2; ++h) {
    const Vec3 p0 = m.V.row(m.H(h, 0));
    EXPECT_EQ((Vec3(m.V.row(m.H(h, 6))) - p0), Vec3(1, 1, 1)) << what;  // node 6 opposite node 0
    EXPECT_EQ(p0.z(), 0.0) << what;                                      // nodes 0-3 at the bottom
  }
}

HexMesh grid_hexes(int n) {
  // n^3 hexes of a slightly sheared grid (non-trivial coordinates).
  HexMesh m;
  const int k = n + 1;
  m.V.resize(k * k * k, 3);
  auto id = [k](int i, int j, int l) { return i + k * (j + k * l); };
  for (int l = 0; l < k; ++l)
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i) m.V.row(id(i, j, l)) << i / 3.0 + 0.1 * j, j / 7.0, l * 1.1 + 0.01 * i * i;
  m.H.resize(n * n * n, 8);
  int h = 0;
  for (int l = 0; l < n; ++l)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.H.row(h++) << id(i, j, l), id(i + 1, j, l), id(i + 1, j + 1, l), id(i, j + 1, l), id(i, j, l + 1),
            id(i + 1, j, l + 1), id(i + 1, j + 1, l + 1), id(i, j + 1, l + 1);
  return m;
}

void expect_input_error(const std::string& path, const std::string& problem) {
  try {
    read_hex_mesh(path);
    ADD_FAILURE() << path << ": no error, expected '" << problem << "'";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << "'" << what << "' lacks '" << problem << "'";
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(HexMeshRead, HandMadeMeditFileHasVtkNodeOrder) {
  expect_two_unit_cubes(read_hex_mesh(kData + "/two_hexes.mesh"), "two_hexes.mesh");
}

TEST(HexMeshRead, HandMadeLegacyVtkFile) {
  expect_two_unit_cubes(read_hex_mesh(kData + "/two_hexes.vtk"), "two_hexes.vtk");
}

TEST(HexMeshIo, RoundTripMeditAndVtuExactly) {
  test::TempDir dir("hexio_rt");
  const HexMesh m = grid_hexes(3);
  ASSERT_GT(min_corner_jacobian(m), 0.0);
  Eigen::MatrixXd block(m.H.rows(), 1);
  for (Eigen::Index h = 0; h < m.H.rows(); ++h) block(h, 0) = double(h % 5);
  const std::vector<VtkArray> cells{{"block_id", block, true}};
  for (const char* name : {"g.mesh", "g.vtu", "g.MESH"}) {
    const std::string p = dir.file(name);
    write_hex_mesh(p, m, {}, cells);
    const HexMesh r = read_hex_mesh(p);
    ASSERT_EQ(r.V.rows(), m.V.rows()) << name;
    EXPECT_EQ(r.V, m.V) << name;  // 17 digits: exact
    EXPECT_EQ(r.H, m.H) << name;
  }
  // MEDIT reference ids carry the block ids.
  const std::string text = slurp(dir.file("g.mesh"));
  const size_t at = text.find("Hexahedra\n27\n");
  ASSERT_NE(at, std::string::npos);
  std::istringstream rows(text.substr(at + 13));
  int v, ref;
  for (int h = 0; h < 3; ++h) {
    for (int k = 0; k < 8; ++k) rows >> v;
    rows >> ref;
    EXPECT_EQ(ref, h % 5);
  }
}

// VTU files written by VTK itself (python3-vtk9) in every encoding it offers.
TEST(HexMeshRead, VtuWrittenByVtkInAllEncodings) {
  const std::string py = test::vtk_python();
  if (py.empty()) GTEST_SKIP() << "python3-vtk9 not available";
  test::TempDir dir("hexio_vtk");
  const HexMesh m = grid_hexes(2);
  const std::string src = dir.file("src.vtu");
  write_hex_mesh(src, m);
  std::ostringstream script;
  script << py << " -c \"import vtk\nr = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName('" << src
         << "'); r.Update()\n"
            "for name, mode, comp, h64 in (('ascii', 0, 0, 0), ('binary', 1, 0, 0), ('binz', 1, 1, 1), "
            "('raw', 2, 0, 1), ('rawz', 2, 1, 0), ('app64', 3, 0, 0)):\n"
            "    w = vtk.vtkXMLUnstructuredGridWriter(); w.SetInputData(r.GetOutput())\n"
            "    w.SetFileName('"
         << dir.path.string()
         << "/' + name + '.vtu')\n"
            "    w.SetDataModeToAscii() if mode == 0 else (w.SetDataModeToBinary() if mode == 1 else w.SetDataModeToAppended())\n"
            "    w.SetEncodeAppendedData(mode == 3)\n"
            "    w.SetCompressorTypeToZLib() if comp else w.SetCompressorTypeToNone()\n"
            "    w.SetHeaderTypeToUInt64() if h64 else w.SetHeaderTypeToUInt32()\n"
            "    w.Write()\n"
            "\" 2>&1";
  ASSERT_EQ(test::run_capture(script.str()), "");
  for (const char* name : {"ascii", "binary", "binz", "raw", "rawz", "app64"}) {
    const HexMesh r = read_hex_mesh(dir.file(std::string(name) + ".vtu"));
    EXPECT_EQ(r.H, m.H) << name;
    EXPECT_LT((r.V - m.V).cwiseAbs().maxCoeff(), 1e-15) << name;
  }
}

TEST(HexMeshRead, LegacyVtkBinaryAndVersion51) {
  test::TempDir dir("hexio_legacy");
  const HexMesh m = grid_hexes(2);
  // Version 5.1 ASCII: OFFSETS + CONNECTIVITY.
  {
    std::ostringstream o;
    o.precision(17);
    o << "# vtk DataFile Version 5.1\nv51\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << m.V.rows() << " double\n";
    for (Eigen::Index i = 0; i < m.V.rows(); ++i) o << m.V.row(i) << "\n";
    o << "CELLS " << m.H.rows() + 1 << ' ' << 8 * m.H.rows() << "\nOFFSETS vtktypeint64\n";
    for (Eigen::Index h = 0; h <= m.H.rows(); ++h) o << 8 * h << ' ';
    o << "\nCONNECTIVITY vtktypeint64\n" << m.H << "\nCELL_TYPES " << m.H.rows() << "\n";
    for (Eigen::Index h = 0; h < m.H.rows(); ++h) o << "12\n";
    const HexMesh r = read_hex_mesh(dir.write("v51.vtk", o.str()));
    EXPECT_EQ(r.V, m.V);
    EXPECT_EQ(r.H, m.H);
  }
  // Classic BINARY (big-endian doubles and ints).
  {
    auto be = [](auto v) {
      std::string s(sizeof v, '\0');
      std::memcpy(&s[0], &v, sizeof v);
      std::reverse(s.begin(), s.end());
      return s;
    };
    std::string o = "# vtk DataFile Version 3.0\nbin\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS " +
                    std::to_string(m.V.rows()) + " double\n";
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      for (int d = 0; d < 3; ++d) o += be(m.V(i, d));
    o += "\nCELLS " + std::to_string(m.H.rows()) + " " + std::to_string(9 * m.H.rows()) + "\n";
    for (Eigen::Index h = 0; h < m.H.rows(); ++h) {
      o += be(std::int32_t(8));
      for (int k = 0; k < 8; ++k) o += be(std::int32_t(m.H(h, k)));
    }
    o += "\nCELL_TYPES " + std::to_string(m.H.rows()) + "\n";
    for (Eigen::Index h = 0; h < m.H.rows(); ++h) o += be(std::int32_t(12));
    o += "\n";
    const HexMesh r = read_hex_mesh(dir.write("bin.vtk", o));
    EXPECT_EQ(r.V, m.V);
    EXPECT_EQ(r.H, m.H);
    expect_input_error(dir.write("bin_trunc.vtk", o.substr(0, o.size() / 2)), "truncated");
  }
}

TEST(HexMeshReadErrors, EveryClass) {
  test::TempDir dir("hexio_err");
  const std::string good = slurp(kData + "/two_hexes.mesh");
  expect_input_error(dir.file("missing.mesh"), "file not found");
  expect_input_error(dir.write("a.msh", good), "unknown hex mesh extension '.msh'");
  expect_input_error(dir.write("e.mesh", ""), "empty file");
  expect_input_error(dir.write("m.mesh", "OFF\n" + good), "not a MEDIT ASCII file");
  expect_input_error(dir.write("m.vtk", good), "not a legacy VTK file");
  expect_input_error(dir.write("m.vtu", good), "not a valid VTK XML file");
  expect_input_error(dir.write("t.mesh", good.substr(0, good.find("2 3 6 5"))), "truncated");
  std::string bad_index = good;
  bad_index.replace(bad_index.find("2 3 6 5 8"), 9, "2 3 6 5 80");
  expect_input_error(dir.write("i.mesh", bad_index), "refers to vertex 79");
  std::string nan = good;
  nan.replace(nan.find("2 1 1 2"), 7, "2 nan 1 2");
  expect_input_error(dir.write("n.mesh", nan), "non-finite");
  std::string tets = good;
  tets.replace(tets.find("End"), 3, "Tetrahedra\n1\n1 2 4 7 0\nEnd");
  expect_input_error(dir.write("tet.mesh", tets), "only all-hex");
  std::string no_hex = good.substr(0, good.find("Hexahedra"));
  expect_input_error(dir.write("nohex.mesh", no_hex), "no Hexahedra");
  expect_input_error(dir.write("kw.mesh", "MeshVersionFormatted 2\nDimension 3\nBananas 3\n"), "unknown MEDIT keyword");
  const std::string vtk = slurp(kData + "/two_hexes.vtk");
  expect_input_error(dir.write("t.vtk", vtk.substr(0, vtk.find("CELL_TYPES"))), "CELL_TYPES");
  expect_input_error(dir.write("tt.vtk", vtk.substr(0, vtk.find("8 1 2 5"))), "truncated");
  // VTU written by us, then truncated or with tets.
  write_hex_mesh(dir.file("g.vtu"), grid_hexes(1));
  const std::string vtu = slurp(dir.file("g.vtu"));
  expect_input_error(dir.write("t.vtu", vtu.substr(0, vtu.size() / 2)), "not a valid VTK XML file");
  TetMesh tm;
  tm.V = Eigen::MatrixX3d::Identity(4, 3);
  tm.T.resize(1, 4);
  tm.T << 0, 1, 2, 3;
  write_tet_mesh(dir.file("tet.vtu"), tm);
  expect_input_error(dir.file("tet.vtu"), "only all-hex");
}

TEST(TetMeshWrite, VtuReadByVtkAndMeditSections) {
  test::TempDir dir("tetio");
  // A hand-made tet mesh: the unit cube split into 6 tets around the diagonal 0-6.
  TetMesh m;
  m.V.resize(8, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  m.T.resize(6, 4);
  m.T << 0, 1, 2, 6, 0, 2, 3, 6, 0, 3, 7, 6, 0, 7, 4, 6, 0, 4, 5, 6, 0, 5, 1, 6;
  for (Eigen::Index t = 0; t < 6; ++t)
    if (tet_volume(m.V.row(m.T(t, 0)), m.V.row(m.T(t, 1)), m.V.row(m.T(t, 2)), m.V.row(m.T(t, 3))) < 0)
      m.T.row(t) = Eigen::RowVector4i(m.T(t, 0), m.T(t, 2), m.T(t, 1), m.T(t, 3));
  m.boundary_faces.resize(1, 3);
  m.boundary_faces << 0, 2, 1;
  m.boundary_face_triangle.resize(1);
  m.boundary_face_triangle << 41;
  Eigen::MatrixXd region = Eigen::MatrixXd::Constant(6, 1, 3.0);
  write_tet_mesh(dir.file("c.vtu"), m, {{"x", m.V.col(0), false}}, {{"region", region, true}});
  write_tet_mesh(dir.file("c.mesh"), m, {}, {{"region", region, true}});
  EXPECT_THROW(write_tet_mesh(dir.file("c.obj"), m), OutputError);
  const std::string py = test::vtk_python();
  if (!py.empty()) {
    const std::string s = test::vtk_summary(py, dir.file("c.vtu"));
    EXPECT_EQ(test::summary_line(s, "cells"), "6") << s;
    EXPECT_EQ(test::summary_line(s, "types"), "10") << s;
    EXPECT_NEAR(std::stod(test::summary_line(s, "volume")), 1.0, 1e-15) << s;
    EXPECT_EQ(test::summary_line(s, "cellarray region"), "1 int 3 3") << s;
  }
  const std::string text = slurp(dir.file("c.mesh"));
  EXPECT_NE(text.find("Vertices\n8\n0 0 0 1\n"), std::string::npos) << text;  // ref 1: on the boundary
  EXPECT_NE(text.find("Triangles\n1\n1 3 2 42\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Tetrahedra\n6\n"), std::string::npos) << text;
  EXPECT_NE(text.find(" 3\n\nEnd\n"), std::string::npos) << text;
}
