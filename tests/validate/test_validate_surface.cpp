// One test per class of bad surface the issue lists, each built in code, plus
// positive checks on the procedural shapes and a real model.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/read_surface.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "validate/validate_surface.h"

using namespace hexsweep;

namespace {

const std::string kFile = "input.off";

void expect_invalid(const SurfaceMesh& m, const std::string& problem, ValidationOptions opt = {}) {
  try {
    validate_surface(m, kFile, opt);
    ADD_FAILURE() << "no error, expected '" << problem << "'";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(kFile + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << "'" << what << "' lacks '" << problem << "'";
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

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

// Concatenates two meshes; `shared` lists (vertex of b, vertex of a) pairs to glue.
SurfaceMesh join(const SurfaceMesh& a, const SurfaceMesh& b, const std::vector<std::pair<int, int>>& shared = {}) {
  SurfaceMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  Eigen::MatrixX3i Fb = b.F.array() + int(a.V.rows());
  for (const auto& [vb, va] : shared)
    for (Eigen::Index f = 0; f < Fb.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        if (Fb(f, k) == vb + int(a.V.rows())) Fb(f, k) = va;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, Fb;
  return m;
}

}  // namespace

TEST(ValidateSurface, ProceduralShapesPassWithTheRightGenus) {
  struct Case {
    const char* name;
    SurfaceMesh mesh;
    int genus;
  };
  const Case cases[] = {{"box", shapes::box(Vec3(0, 0, 0), Vec3(1, 2, 3), 3), 0},
                        {"cylinder", shapes::cylinder(), 0},
                        {"bent_tube", shapes::bent_tube(), 0},
                        {"twisted_u_tube", shapes::twisted_u_tube(), 0},
                        {"torus", shapes::torus(), 1}};
  for (const Case& c : cases) {
    const ValidatedSurface v = validate_surface(c.mesh, c.name);
    EXPECT_TRUE(v.warnings.empty()) << c.name << ": " << (v.warnings.empty() ? "" : v.warnings[0]);
    EXPECT_EQ(v.genus, c.genus) << c.name;
    EXPECT_EQ(v.components, 1) << c.name;
    EXPECT_EQ(v.mesh.F, c.mesh.F) << c.name;
    EXPECT_NEAR(v.volume, enclosed_volume(c.mesh), 1e-12 * v.volume) << c.name;
  }
  const ValidatedSurface b = validate_surface(cases[0].mesh, "box");
  EXPECT_NEAR(b.volume, 6.0, 1e-12);
  EXPECT_NEAR(b.area, 22.0, 1e-12);
}

TEST(ValidateSurface, InwardOrientationIsFlippedWithAWarning) {
  SurfaceMesh m = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  m.F.col(0).swap(m.F.col(1));
  const ValidatedSurface v = validate_surface(m, kFile);
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_NE(v.warnings[0].find("inward"), std::string::npos) << v.warnings[0];
  EXPECT_NEAR(enclosed_volume(v.mesh), 1.0, 1e-12);
}

TEST(ValidateSurface, UnreferencedVerticesAreRemovedWithAWarning) {
  SurfaceMesh m = tet(Vec3(0, 0, 0), 1.0);
  m.V.conservativeResize(6, 3);
  m.V.row(4) << 5, 5, 5;
  m.V.row(5) << 6, 6, 6;
  m.V.row(0).swap(m.V.row(4));  // unreferenced vertex first: indices shift
  m.F = (m.F.array() == 0).select(4, m.F);
  const ValidatedSurface v = validate_surface(m, kFile);
  ASSERT_EQ(v.mesh.V.rows(), 4);
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_NE(v.warnings[0].find("2 unreferenced vertices"), std::string::npos) << v.warnings[0];
  for (Eigen::Index i = 0; i < 4; ++i) EXPECT_EQ(v.mesh.V.row(i), m.V.row(v.input_vertex[i]));
  EXPECT_NEAR(v.volume, 1.0 / 6.0, 1e-15);
}

TEST(ValidateSurfaceErrors, OpenBoundaryCountsLoops) {
  SurfaceMesh m = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 3);
  // Drop two faces far apart (first of the first box side and last of the last): two holes.
  Eigen::MatrixX3i F(m.F.rows() - 2, 3);
  F = m.F.block(1, 0, m.F.rows() - 2, 3);
  m.F = F;
  expect_invalid(m, "open boundary: 2 boundary loops");
  SurfaceMesh one = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 3);
  one.F = Eigen::MatrixX3i(one.F.bottomRows(one.F.rows() - 1));
  expect_invalid(one, "open boundary: 1 boundary loop (3 boundary edges)");
}

TEST(ValidateSurfaceErrors, NonManifoldEdge) {
  // Two tets glued along one edge: that edge has four faces.
  SurfaceMesh a = tet(Vec3(0, 0, 0), 1.0);
  SurfaceMesh b = tet(Vec3(0, 0, 0), 1.0);
  b.V.col(1) *= -1.0;  // mirror in y; swap orientation back to outward
  b.V.col(2) *= -1.0;
  expect_invalid(join(a, b, {{0, 0}, {1, 1}}), "non-manifold edge");
}

TEST(ValidateSurfaceErrors, NonManifoldVertex) {
  // Two tets touching in one vertex: every edge is fine, the vertex has two fans.
  SurfaceMesh a = tet(Vec3(0, 0, 0), 1.0);
  SurfaceMesh b = tet(Vec3(0, 0, 0), -1.0);  // point-mirrored: still outward
  b.F.col(1).swap(b.F.col(2));
  expect_invalid(join(a, b, {{0, 0}}), "1 non-manifold vertex");
}

TEST(ValidateSurfaceErrors, InconsistentOrientation) {
  SurfaceMesh m = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  m.F.row(5) = Eigen::RowVector3i(m.F(5, 0), m.F(5, 2), m.F(5, 1));
  expect_invalid(m, "inconsistent orientation: 3 edges");
}

TEST(ValidateSurfaceErrors, SeveralComponentsUnlessLargestComponent) {
  const SurfaceMesh m = join(tet(Vec3(5, 0, 0), 1.0), shapes::box(Vec3(0, 0, 0), Vec3(2, 2, 2), 2));
  expect_invalid(m, "2 separate components (use --largest-component");
  ValidationOptions opt;
  opt.largest_component = true;
  const ValidatedSurface v = validate_surface(m, kFile, opt);
  EXPECT_EQ(v.components, 2);
  EXPECT_NEAR(v.volume, 8.0, 1e-12);  // the box, not the tet
  EXPECT_EQ(v.mesh.V.rows(), m.V.rows() - 4);
  for (Eigen::Index i = 0; i < v.mesh.V.rows(); ++i) EXPECT_EQ(v.mesh.V.row(i), m.V.row(v.input_vertex[i]));
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_NE(v.warnings[0].find("kept the largest of 2 components"), std::string::npos) << v.warnings[0];
}

TEST(ValidateSurfaceErrors, DegenerateFaces) {
  SurfaceMesh rep = tet(Vec3(0, 0, 0), 1.0);
  rep.F(2, 2) = rep.F(2, 0);
  expect_invalid(rep, "1 degenerate face (1 repeating a vertex, 0 of zero area)");
  // A flat (collinear) triangle: vertex 3 moved onto the segment 0-1.
  SurfaceMesh flat = tet(Vec3(0, 0, 0), 1.0);
  flat.V.row(3) << 0.25, 0, 0;
  expect_invalid(flat, "of zero area");
}

TEST(ValidateSurfaceErrors, DuplicateVertices) {
  SurfaceMesh m = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  m.V.conservativeResize(m.V.rows() + 1, 3);
  m.V.row(m.V.rows() - 1) = m.V.row(m.F(0, 0));
  m.F(0, 0) = int(m.V.rows()) - 1;  // one face uses the copy: a split seam
  expect_invalid(m, "1 duplicate vertex");
}

TEST(ValidateSurfaceErrors, SelfIntersection) {
  // The top face's centre vertex pushed through the bottom face.
  SurfaceMesh m = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  Eigen::Index top = -1;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    if ((m.V.row(i) - Eigen::RowVector3d(0.5, 0.5, 1.0)).norm() < 1e-12) top = i;
  ASSERT_GE(top, 0);
  m.V(top, 2) = -0.5;
  expect_invalid(m, "intersects itself");
}

TEST(ValidateSurfaceErrors, ReportsIndicesOfTheInputFile) {
  SurfaceMesh m = tet(Vec3(0, 0, 0), 1.0);
  m.F(1, 1) = 9;
  expect_invalid(m, "refers to vertex 9");
}

TEST(ValidateSurface, CgalElephantIsValid) {
  const std::string p = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/elephant.off";
  if (!std::filesystem::exists(p)) GTEST_SKIP() << "fetched data missing";
  const ValidatedSurface v = validate_surface(read_surface(p), p);
  // 2775 vertices, 5558 faces, 8337 edges: V - E + F = -4 = 2 - 2g.
  EXPECT_EQ(v.genus, 3);
  EXPECT_GT(v.volume, 0.0);
}
