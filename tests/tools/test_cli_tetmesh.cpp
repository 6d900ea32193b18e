// `hexsweep tetmesh` end to end: every bad-input class gives its documented
// exit code, exactly one line on stderr naming the file, and no output file;
// fixable inputs succeed with a note or warning.
#include <gtest/gtest.h>
#include <filesystem>
#include <iterator>

#include "cli_sandbox.h"
#include "io/volume_mesh_io.h"
#include "shapes/procedural.h"

using namespace hexsweep;
namespace fs = std::filesystem;

namespace {

using test::CliResult;
using test::slurp;

// Outputs go to out/, so a rejected input can be checked to leave no file.
struct Sandbox : test::CliSandbox {
  explicit Sandbox(const std::string& name) : CliSandbox("tetmesh_" + name) { fs::create_directories(dir / "out"); }
  size_t outputs() const { return size_t(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator())); }
  std::string out(const std::string& name) const { return (dir / "out" / name).string(); }
};

SurfaceMesh tet(const Vec3& o, double s) {
  SurfaceMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.V *= s;
  m.V.rowwise() += o.transpose();
  m.F.resize(4, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

SurfaceMesh join(const SurfaceMesh& a, const SurfaceMesh& b, int glue_b = -1, int glue_a = -1) {
  SurfaceMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  Eigen::MatrixX3i Fb = b.F.array() + int(a.V.rows());
  if (glue_b >= 0) Fb = (Fb.array() == glue_b + int(a.V.rows())).select(glue_a, Fb);
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, Fb;
  return m;
}

// One bad input: exit code 2, one stderr line "hexsweep: <file>: ...<problem>...", no output.
void expect_rejected(const Sandbox& box, const std::string& input, const std::string& problem, int code = 2) {
  SCOPED_TRACE(input);
  const CliResult r = box.run("tetmesh '" + input + "' -o '" + box.out("t.vtu") + "' --tet-size 0.2");
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(r.err.rfind("hexsweep: " + input + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(box.outputs(), 0u);
}

}  // namespace

TEST(CliTetmesh, BuiltInExampleToVtuAndMesh) {
  Sandbox box("ok");
  for (const char* name : {"u.vtu", "u.mesh"}) {
    const CliResult r = box.run("tetmesh -o '" + box.out(name) + "' --tet-size 0.08");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find(" tets "), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(box.out(name)));
  }
  EXPECT_EQ(box.outputs(), 2u);
  const std::string mesh = slurp(box.out("u.mesh"));
  EXPECT_NE(mesh.find("Tetrahedra"), std::string::npos);
}

TEST(CliTetmesh, UsageErrors) {
  Sandbox box("usage");
  EXPECT_EQ(box.run("tetmesh -o '" + box.out("t.obj") + "'").code, 1);
  EXPECT_EQ(box.run("tetmesh -o '" + box.out("t.vtu") + "' --tet-size 0").code, 1);
  EXPECT_EQ(box.run("tetmesh").code, 1);  // -o is required
  EXPECT_EQ(box.outputs(), 0u);
  EXPECT_EQ(box.run("--help").code, 0);
  const CliResult v = box.run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("hexsweep ", 0), 0u) << v.out;
}

TEST(CliTetmesh, UnwritableOutputIsAnOutputError) {
  Sandbox box("unwritable");
  const std::string in = box.surface("box.off", shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2));
  const CliResult r = box.run("tetmesh '" + in + "' -o '" + (box.dir / "no_such_dir" / "t.vtu").string() + "' --tet-size 0.2");
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliTetmesh, FileProblems) {
  Sandbox box("files");
  const std::string off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  expect_rejected(box, (box.dir / "missing.off").string(), "file not found");
  expect_rejected(box, box.write("a.xyz", off), "unknown extension");
  expect_rejected(box, box.write("magic.ply", off), "not a PLY file");
  expect_rejected(box, box.write("empty.off", ""), "empty file");
  expect_rejected(box, box.write("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "empty mesh");
  expect_rejected(box, box.write("trunc.off", off.substr(0, off.size() - 10)), "truncated");
  expect_rejected(box, box.write("nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 nan 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"),
                  "non-finite");
}

TEST(CliTetmesh, GeometryProblems) {
  Sandbox box("geometry");
  SurfaceMesh open = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 3);
  open.F = Eigen::MatrixX3i(open.F.bottomRows(open.F.rows() - 1));
  expect_rejected(box, box.surface("open.off", open), "open boundary: 1 boundary loop");
  SurfaceMesh b = tet(Vec3(0, 0, 0), 1.0);
  b.V.col(1) *= -1.0;
  b.V.col(2) *= -1.0;
  SurfaceMesh nme = join(tet(Vec3(0, 0, 0), 1.0), b, 0, 0);
  nme.F = (nme.F.array() == 5).select(1, nme.F);  // glue vertex 1 too: a shared edge 0-1
  expect_rejected(box, box.surface("nm_edge.off", nme), "non-manifold edge");
  SurfaceMesh c = tet(Vec3(0, 0, 0), -1.0);
  c.F.col(1).swap(c.F.col(2));
  expect_rejected(box, box.surface("nm_vertex.off", join(tet(Vec3(0, 0, 0), 1.0), c, 0, 0)), "non-manifold vertex");
  SurfaceMesh inc = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  inc.F.row(5) = Eigen::RowVector3i(inc.F(5, 0), inc.F(5, 2), inc.F(5, 1));
  expect_rejected(box, box.surface("inconsistent.off", inc), "inconsistent orientation");
  const SurfaceMesh two = join(tet(Vec3(5, 0, 0), 1.0), shapes::box(Vec3(0, 0, 0), Vec3(2, 2, 2), 2));
  expect_rejected(box, box.surface("two.off", two), "2 separate components");
  SurfaceMesh flat = tet(Vec3(0, 0, 0), 1.0);
  flat.V.row(3) << 0.25, 0, 0;
  expect_rejected(box, box.surface("degenerate.off", flat), "degenerate face");
  SurfaceMesh dup = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  dup.V.conservativeResize(dup.V.rows() + 1, 3);
  dup.V.row(dup.V.rows() - 1) = dup.V.row(dup.F(0, 0));
  dup.F(0, 0) = int(dup.V.rows()) - 1;
  expect_rejected(box, box.surface("duplicate.off", dup), "duplicate vertex");
  SurfaceMesh poke = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  for (Eigen::Index i = 0; i < poke.V.rows(); ++i)
    if ((poke.V.row(i) - Eigen::RowVector3d(0.5, 0.5, 1.0)).norm() < 1e-12) poke.V(i, 2) = -0.5;
  expect_rejected(box, box.surface("selfint.off", poke), "intersects itself");
}

TEST(CliTetmesh, FixableInputsSucceedWithANote) {
  Sandbox box("fixable");
  // Quads: triangulated with a note.
  const std::string cube = box.write("cube.off",
                                     "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                     "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  CliResult r = box.run("tetmesh '" + cube + "' -o '" + box.out("cube.vtu") + "' --tet-size 0.2");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("triangulated 6 polygons"), std::string::npos) << r.err;
  // Inward: flipped with a warning; the tets still fill the unit volume.
  SurfaceMesh in = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  in.F.col(1).swap(in.F.col(2));
  r = box.run("tetmesh '" + box.surface("inward.off", in) + "' -o '" + box.out("inward.vtu") + "' --tet-size 0.2");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("inward"), std::string::npos) << r.err;
  // Two components with --largest-component: the box is kept.
  const SurfaceMesh two = join(tet(Vec3(5, 0, 0), 1.0), shapes::box(Vec3(0, 0, 0), Vec3(2, 2, 2), 2));
  r = box.run("tetmesh '" + box.surface("two.off", two) + "' -o '" + box.out("two.vtu") + "' --largest-component --tet-size 0.2");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("kept the largest of 2 components"), std::string::npos) << r.err;
  EXPECT_EQ(box.outputs(), 3u);
  // --quiet silences notes and warnings but not the summary.
  r = box.run("--quiet tetmesh '" + cube + "' -o '" + box.out("cube.vtu") + "' --tet-size 0.2");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
}
