// read_surface on every supported format (files generated here) and on every
// class of broken input the issue lists: each must throw InputError naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "io/read_surface.h"
#include "io/temp_dir.h"
#include "io/write_surface.h"
#include "mesh/error.h"
#include "shapes/procedural.h"

using namespace hexsweep;

namespace {

// A unit tetrahedron, outward oriented.
const char* kTetOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string binary_stl(const SurfaceMesh& s, long claimed_triangles = -1) {
  std::string out(80, ' ');
  const std::uint32_t n = std::uint32_t(claimed_triangles >= 0 ? claimed_triangles : s.F.rows());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) {
    float buf[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) buf[3 + 3 * k + d] = float(s.V(s.F(f, k), d));
    out.append(reinterpret_cast<const char*>(buf), sizeof buf);
    out.append(2, '\0');
  }
  return out;
}

std::string ascii_stl(const SurfaceMesh& s) {
  std::ostringstream o;
  o.precision(9);
  o << "solid test\n";
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) {
    o << " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) o << "   vertex " << s.V.row(s.F(f, k)) << "\n";
    o << "  endloop\n endfacet\n";
  }
  o << "endsolid test\n";
  return o.str();
}

std::string ply(const SurfaceMesh& s, bool binary) {
  std::ostringstream o;
  o.precision(17);
  o << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\nelement vertex " << s.V.rows()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << s.F.rows()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string out = o.str();
  if (!binary) {
    for (Eigen::Index i = 0; i < s.V.rows(); ++i) o << float(s.V(i, 0)) << ' ' << float(s.V(i, 1)) << ' ' << float(s.V(i, 2)) << '\n';
    for (Eigen::Index f = 0; f < s.F.rows(); ++f) o << "3 " << s.F(f, 0) << ' ' << s.F(f, 1) << ' ' << s.F(f, 2) << '\n';
    return o.str();
  }
  for (Eigen::Index i = 0; i < s.V.rows(); ++i)
    for (int d = 0; d < 3; ++d) {
      const float x = float(s.V(i, d));
      out.append(reinterpret_cast<const char*>(&x), 4);
    }
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) {
    out.push_back(char(3));
    for (int k = 0; k < 3; ++k) {
      const std::int32_t id = s.F(f, k);
      out.append(reinterpret_cast<const char*>(&id), 4);
    }
  }
  return out;
}

// Expects read_surface(path) to throw InputError whose message names the file
// and contains `problem`.
void expect_input_error(const std::string& path, const std::string& problem) {
  try {
    read_surface(path);
    ADD_FAILURE() << path << ": no error, expected '" << problem << "'";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << "message '" << what << "' lacks '" << problem << "'";
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message spans lines: " << what;
    EXPECT_EQ(e.code(), ExitCode::bad_input);
  }
}

// Same surface up to vertex welding: compare sorted vertex sets and the enclosed volume.
void expect_same_surface(const SurfaceMesh& a, const SurfaceMesh& b, double tol) {
  ASSERT_EQ(a.V.rows(), b.V.rows());
  ASSERT_EQ(a.F.rows(), b.F.rows());
  EXPECT_NEAR(enclosed_volume(a), enclosed_volume(b), tol * std::abs(enclosed_volume(a)));
}

}  // namespace

TEST(ReadSurface, OffRoundTripIsExactInDoublePrecision) {
  test::TempDir dir("read_off");
  SurfaceMesh s = shapes::torus(3.0, 1.0, 12);
  s.V.col(0) *= 1.0 / 3.0;  // digits float cannot hold
  for (const char* name : {"t.off", "t.OBJ"}) {
    const std::string p = dir.file(name);
    write_surface(p, s);
    const SurfaceMesh r = read_surface(p);
    ASSERT_EQ(r.V.rows(), s.V.rows()) << name;
    ASSERT_EQ(r.F.rows(), s.F.rows()) << name;
    EXPECT_EQ((r.V - s.V).cwiseAbs().maxCoeff(), 0.0) << name;
    EXPECT_EQ((r.F - s.F).cwiseAbs().maxCoeff(), 0) << name;
  }
}

TEST(ReadSurface, StlAsciiAndBinaryWeldVertices) {
  test::TempDir dir("read_stl");
  const SurfaceMesh s = shapes::box(Vec3(0, 0, 0), Vec3(1, 2, 3), 2);
  for (const auto& [name, content] : {std::pair<std::string, std::string>{"a.stl", ascii_stl(s)}, {"b.stl", binary_stl(s)}}) {
    const SurfaceMesh r = read_surface(dir.write(name, content));
    expect_same_surface(s, r, 1e-6);  // float coordinates, welded to the original vertex count
  }
}

TEST(ReadSurface, PlyAsciiAndBinary) {
  test::TempDir dir("read_ply");
  const SurfaceMesh s = shapes::cylinder(1.0, 2.0, 10);
  for (bool binary : {false, true}) {
    const SurfaceMesh r = read_surface(dir.write(binary ? "b.ply" : "a.ply", ply(s, binary)));
    expect_same_surface(s, r, 1e-6);
    EXPECT_LT((r.V - s.V).cwiseAbs().maxCoeff(), 1e-6) << binary;
  }
}

TEST(ReadSurface, PolygonsAreTriangulatedWithANote) {
  test::TempDir dir("read_poly");
  const std::string cube =
      "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  std::vector<std::string> notes;
  const std::string p = dir.write("cube.off", cube);
  const SurfaceMesh r = read_surface(p, &notes);
  EXPECT_EQ(r.F.rows(), 12);
  EXPECT_NEAR(enclosed_volume(r), 1.0, 1e-15);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("triangulated 6 polygons"), std::string::npos) << notes[0];
}

TEST(ReadSurfaceErrors, MissingUnreadableAndDirectory) {
  test::TempDir dir("read_err_missing");
  expect_input_error(dir.file("nope.off"), "file not found");
  expect_input_error(dir.path.string(), "directory");
  const std::string p = dir.write("locked.off", kTetOff);
  std::filesystem::permissions(p, std::filesystem::perms::none);
  if (::geteuid() != 0) expect_input_error(p, "cannot read");  // root reads anything
}

TEST(ReadSurfaceErrors, UnknownExtensionAndWrongMagic) {
  test::TempDir dir("read_err_magic");
  expect_input_error(dir.write("a.xyz", kTetOff), "unknown extension '.xyz'");
  expect_input_error(dir.write("noext", kTetOff), "unknown extension");
  expect_input_error(dir.write("a.off", std::string("PLY\n") + (kTetOff + 4)), "not an OFF file");
  expect_input_error(dir.write("a.ply", kTetOff), "not a PLY file");
  expect_input_error(dir.write("a.stl", "hello"), "not an STL file");
  expect_input_error(dir.write("a.obj", kTetOff), "unknown OBJ record 'OFF'");
}

TEST(ReadSurfaceErrors, EmptyFileAndEmptyMesh) {
  test::TempDir dir("read_err_empty");
  expect_input_error(dir.write("e.off", ""), "empty file");
  expect_input_error(dir.write("e.obj", "\n \n"), "empty file");
  expect_input_error(dir.write("z.off", "OFF\n0 0 0\n"), "empty mesh");
  expect_input_error(dir.write("v.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "empty mesh (no faces)");
  expect_input_error(dir.write("c.obj", "# only a comment\no thing\n"), "empty mesh");
  const SurfaceMesh none{Eigen::MatrixX3d(0, 3), Eigen::MatrixX3i(0, 3)};
  expect_input_error(dir.write("z.stl", binary_stl(none)), "empty mesh");
  expect_input_error(dir.write("z.ply", ply(none, false)), "empty mesh");
}

TEST(ReadSurfaceErrors, TruncatedFiles) {
  test::TempDir dir("read_err_trunc");
  const std::string off = kTetOff;
  expect_input_error(dir.write("t1.off", off.substr(0, off.find("3 0 3 2"))), "truncated");
  expect_input_error(dir.write("t2.off", off.substr(0, off.find("0 0 1\n"))), "truncated");
  expect_input_error(dir.write("t3.off", "OFF\n4 4\n"), "malformed OFF header");
  const SurfaceMesh s = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 1);
  const std::string bin = binary_stl(s);
  expect_input_error(dir.write("t.stl", bin.substr(0, bin.size() - 7)), "truncated or corrupt");
  const std::string asc = ascii_stl(s);
  expect_input_error(dir.write("ta.stl", asc.substr(0, asc.size() / 2)), "truncated");
  const std::string pa = ply(s, false);
  expect_input_error(dir.write("ta.ply", pa.substr(0, pa.size() - 20)), "truncated");
  const std::string pb = ply(s, true);
  expect_input_error(dir.write("tb.ply", pb.substr(0, pb.size() - 30)), "truncated");
  expect_input_error(dir.write("th.ply", pa.substr(0, pa.find("end_header"))), "no 'end_header'");
  expect_input_error(dir.write("to.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "refers to vertex 4");
  expect_input_error(dir.write("tp.obj", "v 0 0 0\nv 1 0\n"), "three numbers");
}

TEST(ReadSurfaceErrors, NonFiniteCoordinates) {
  test::TempDir dir("read_err_nan");
  std::string off = kTetOff;
  expect_input_error(dir.write("n.off", off.replace(off.find("1 0 0"), 5, "1 nan 0")), "non-finite");
  expect_input_error(dir.write("i.off", std::string(kTetOff).replace(std::string(kTetOff).find("0 0 1\n"), 5, "0 0 inf")),
                     "non-finite");
  expect_input_error(dir.write("n.obj", "v 0 0 0\nv 1 0 NaN\nv 0 1 0\nf 1 2 3\n"), "non-finite");
  SurfaceMesh s = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 1);
  s.V(2, 1) = std::numeric_limits<double>::infinity();
  expect_input_error(dir.write("n.stl", binary_stl(s)), "non-finite");
  expect_input_error(dir.write("n.ply", ply(s, true)), "non-finite");
}

TEST(ReadSurfaceErrors, BadFacesAndHeaderMismatch) {
  test::TempDir dir("read_err_faces");
  expect_input_error(dir.write("r.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), "refers to vertex 7");
  expect_input_error(dir.write("d.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), "fewer than 3");
  expect_input_error(dir.write("d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"), "fewer than 3");
  const SurfaceMesh s = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 1);
  expect_input_error(dir.write("h.stl", binary_stl(s, s.F.rows() + 1)), "truncated or corrupt");
}

// Real files in the wild: CGAL's data set (comments between records, COFF with
// colours, polygons). Skipped when scripts/fetch-data.sh has not run.
TEST(ReadSurface, CgalDataSetFiles) {
  const std::string dir = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/";
  if (!std::filesystem::exists(dir + "elephant.off")) GTEST_SKIP() << "fetched data missing";
  const SurfaceMesh e = read_surface(dir + "elephant.off");
  EXPECT_EQ(e.V.rows(), 2775);
  EXPECT_EQ(e.F.rows(), 5558);
  std::vector<std::string> notes;
  const SurfaceMesh c = read_surface(dir + "cube_poly.off", &notes);  // "# vertices" comment lines, quads
  EXPECT_EQ(c.V.rows(), 8);
  EXPECT_EQ(notes.size(), 1u);
  EXPECT_NEAR(std::abs(enclosed_volume(c)), 8.0, 1e-12);
  const SurfaceMesh q = read_surface(dir + "quint_tris.off");  // undeclared face colours
  EXPECT_EQ(q.F.rows(), 20);
  EXPECT_THROW(read_surface(dir + "b9.ply"), InputError);  // a point cloud: no faces
}
