// The TetMesh contract of issue 2, checked on procedural shapes and (when
// fetched) real models: positive tets, boundary faces inside the flat faces of
// their input triangles and covering them, input vertices kept, volume preserved,
// vertex_surface_triangle correct, boundary = faces used by one tet only.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>

#include "io/read_surface.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "tetra/coplanar_groups.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

double area(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * (b - a).cross(c - a).norm(); }

// Distance from p to triangle (a,b,c) is tiny and p's barycentric coordinates lie in [0,1] (with tol).
::testing::AssertionResult inside_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double tol) {
  const Vec3 n = (b - a).cross(c - a);
  const double dist = std::abs((p - a).dot(n.normalized()));
  if (dist > tol) return ::testing::AssertionFailure() << "off the plane by " << dist;
  const double w = n.squaredNorm();
  const double la = (c - b).cross(p - b).dot(n) / w, lb = (a - c).cross(p - c).dot(n) / w, lc = 1.0 - la - lb;
  // Barycentric tolerance: tol measured against the triangle's size.
  const double eps = tol / std::sqrt(std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()})) * 4;
  if (la < -eps || lb < -eps || lc < -eps) return ::testing::AssertionFailure() << "outside: " << la << " " << lb << " " << lc;
  return ::testing::AssertionSuccess();
}

// `merged`: TetGen had the flat faces merged (TetrahedralizeConfig::
// merge_flat_faces), so a face lies in its triangle's flat face; otherwise in
// the triangle itself.
void check_contract(const SurfaceMesh& s, const TetMesh& m, const std::string& what, bool merged = false) {
  SCOPED_TRACE(what);
  const double diag = bounding_box_diagonal(s.V);
  const double tol = 1e-12 * diag;
  ASSERT_GT(m.T.rows(), 0);
  ASSERT_EQ(m.vertex_surface_triangle.size(), m.V.rows());
  ASSERT_EQ(m.boundary_face_triangle.size(), m.boundary_faces.rows());
  ASSERT_EQ(m.input_vertex.size(), s.V.rows());

  // Positive tets, volume.
  double vol = 0;
  long nonpositive = 0;
  for (Eigen::Index t = 0; t < m.T.rows(); ++t) {
    const double v = tet_volume(m.V.row(m.T(t, 0)), m.V.row(m.T(t, 1)), m.V.row(m.T(t, 2)), m.V.row(m.T(t, 3)));
    if (!(v > 0)) ++nonpositive;
    vol += v;
  }
  EXPECT_EQ(nonpositive, 0);
  const double enclosed = enclosed_volume(s);
  EXPECT_NEAR(vol, enclosed, 1e-9 * enclosed);

  // Input vertices are tet vertices, at exactly the same position, on a triangle using them.
  for (Eigen::Index i = 0; i < s.V.rows(); ++i) {
    ASSERT_GE(m.input_vertex[i], 0);
    ASSERT_LT(m.input_vertex[i], m.V.rows());
    EXPECT_EQ(m.V.row(m.input_vertex[i]), s.V.row(i));
  }

  // Boundary faces = tet faces used exactly once, as vertex sets.
  std::map<std::array<int, 3>, int> uses;
  for (Eigen::Index t = 0; t < m.T.rows(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      for (int k = 0, n = 0; k < 4; ++k)
        if (k != skip) f[size_t(n++)] = m.T(t, k);
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  long once = 0, more = 0;
  for (const auto& [f, n] : uses) {
    (void)f;
    if (n == 1) ++once;
    if (n > 2) ++more;
  }
  EXPECT_EQ(more, 0);
  EXPECT_EQ(once, m.boundary_faces.rows());
  for (Eigen::Index b = 0; b < m.boundary_faces.rows(); ++b) {
    std::array<int, 3> f{m.boundary_faces(b, 0), m.boundary_faces(b, 1), m.boundary_faces(b, 2)};
    std::sort(f.begin(), f.end());
    const auto it = uses.find(f);
    ASSERT_TRUE(it != uses.end() && it->second == 1) << "boundary face " << b << " is not a tet face used once";
  }

  // Each boundary face lies in the flat face (coplanar group) of its input
  // triangle, oriented like it, with its centroid in that triangle; the faces
  // of each flat face add up to its area (coverage). TetGen merges the
  // triangles of a flat face, so a face may straddle two of them.
  const Eigen::VectorXi group =
      merged ? coplanar_groups(s) : Eigen::VectorXi::LinSpaced(s.F.rows(), 0, int(s.F.rows()) - 1);
  std::vector<std::vector<int>> group_triangles(size_t(group.maxCoeff() + 1));
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) group_triangles[size_t(group[f])].push_back(int(f));
  // A flat face is flat to coplanar_groups' default tolerance (1e-6 x the
  // diagonal: six-decimal files); a lone triangle is exact.
  auto tol_of = [&](int g) { return group_triangles[size_t(g)].size() > 1 ? 1e-6 * diag : tol; };
  auto in_flat_face = [&](const Vec3& p, int g) {
    for (int t : group_triangles[size_t(g)])
      if (inside_triangle(p, s.V.row(s.F(t, 0)), s.V.row(s.F(t, 1)), s.V.row(s.F(t, 2)), tol_of(g)))
        return true;
    return false;
  };
  Eigen::VectorXd covered = Eigen::VectorXd::Zero(Eigen::Index(group_triangles.size()));
  long outside = 0, flipped = 0;
  for (Eigen::Index b = 0; b < m.boundary_faces.rows(); ++b) {
    const int tri = m.boundary_face_triangle[b];
    ASSERT_GE(tri, 0);
    ASSERT_LT(tri, s.F.rows());
    const Vec3 a = s.V.row(s.F(tri, 0)), bb = s.V.row(s.F(tri, 1)), c = s.V.row(s.F(tri, 2));
    const Vec3 p0 = m.V.row(m.boundary_faces(b, 0)), p1 = m.V.row(m.boundary_faces(b, 1)), p2 = m.V.row(m.boundary_faces(b, 2));
    if (!inside_triangle((p0 + p1 + p2) / 3, a, bb, c, tol_of(group[tri]))) ++outside;
    for (const Vec3& p : {p0, p1, p2})
      if (!in_flat_face(p, group[tri])) ++outside;
    if ((p1 - p0).cross(p2 - p0).dot((bb - a).cross(c - a)) <= 0) ++flipped;
    covered[group[tri]] += area(p0, p1, p2);
  }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(flipped, 0);
  Eigen::VectorXd group_area = Eigen::VectorXd::Zero(covered.size());
  for (Eigen::Index f = 0; f < s.F.rows(); ++f)
    group_area[group[f]] += area(s.V.row(s.F(f, 0)), s.V.row(s.F(f, 1)), s.V.row(s.F(f, 2)));
  double max_rel = 0;
  for (Eigen::Index g = 0; g < covered.size(); ++g)
    max_rel = std::max(max_rel, std::abs(covered[g] - group_area[g]) / group_area[g]);
  EXPECT_LT(max_rel, 1e-9) << "some flat face of the input is not covered exactly by its boundary faces";
  EXPECT_NEAR(covered.sum(), group_area.sum(), 1e-12 * group_area.sum());

  // vertex_surface_triangle: boundary vertices name a triangle containing them; others are -1.
  std::vector<char> on_boundary(size_t(m.V.rows()), 0);
  for (Eigen::Index b = 0; b < m.boundary_faces.rows(); ++b)
    for (int k = 0; k < 3; ++k) on_boundary[size_t(m.boundary_faces(b, k))] = 1;
  long wrong = 0;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const int tri = m.vertex_surface_triangle[v];
    if (!on_boundary[size_t(v)]) {
      if (tri != -1) ++wrong;
      continue;
    }
    if (tri < 0 || tri >= s.F.rows() ||
        !inside_triangle(m.V.row(v), s.V.row(s.F(tri, 0)), s.V.row(s.F(tri, 1)), s.V.row(s.F(tri, 2)),
                         tol_of(group[tri])))
      ++wrong;
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace

TEST(TetContract, ProceduralShapes) {
  const std::pair<const char*, SurfaceMesh> shapes_list[] = {{"cylinder", shapes::cylinder(1.0, 4.0, 24)},
                                                            {"torus", shapes::torus(3.0, 1.0, 16)},
                                                            {"twisted_u_tube", shapes::twisted_u_tube(24)},
                                                            {"box", shapes::box(Vec3(0, 0, 0), Vec3(1, 2, 3), 3)}};
  for (const auto& [name, s] : shapes_list) {
    TetrahedralizeConfig cfg;
    cfg.tet_size = 0.05;
    check_contract(s, tetrahedralize(s, cfg), name);
  }
}

TEST(TetContract, PreserveSurfaceKeepsInputTriangles) {
  const SurfaceMesh s = shapes::bent_tube(3.0, 1.0, 16);
  TetrahedralizeConfig cfg;
  cfg.tet_size = 0.06;
  cfg.preserve_surface = true;
  const TetMesh m = tetrahedralize(s, cfg);
  check_contract(s, m, "bent_tube -Y");
  EXPECT_EQ(m.boundary_faces.rows(), s.F.rows());  // -Y: no Steiner points on the surface
}

TEST(TetContract, CgalModels) {
  const std::string dir = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/";
  int checked = 0;
  for (const char* name : {"elephant.off", "sphere.off"}) {
    if (!std::filesystem::exists(dir + name)) continue;
    // Both are valid closed surfaces (tests/validate checks elephant.off).
    const SurfaceMesh s = read_surface(dir + name);
    check_contract(s, tetrahedralize(s), name);  // default size
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "fetched data missing";
}

namespace hexsweep {
namespace {

// CGAL's pipe.off passes validation, but TetGen 1.5 fails an assert() on it
// (given one facet per triangle, the first try), which used to abort the whole program
// (exit 134). It runs in a child process now: without the fallbacks
// (tests/tetra/test_tet_fallback.cpp) the failure is an input error naming
// TetGen's message.
TEST(TetContract, TetGenAssertionIsAnInputErrorNotACrash) {
  const std::string path = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/pipe.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not fetched";
  const SurfaceMesh s = read_surface(path);
  TetrahedralizeConfig no_fallback;
  no_fallback.fallback = false;
  try {
    tetrahedralize_input(s, no_fallback, path);
    FAIL() << "TetGen accepted pipe.off: pick another input for this test";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::bad_input);
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": TetGen failed", 0), 0u) << what;
    EXPECT_NE(what.find("Assertion"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  // The same process goes on working: a valid surface still meshes.
  const TetMesh m = tetrahedralize(shapes::cylinder(1.0, 2.0, 24));
  EXPECT_GT(m.T.rows(), 100);
}

}  // namespace
}  // namespace hexsweep

namespace {

// A 1 x 2 x 3 box as a CAD exporter writes it: the four faces along x are
// strips of `strips` long, thin triangle pairs (aspect ratio up to 3 x
// strips), the two end faces two triangles each.
SurfaceMesh strip_tessellated_box(int strips) {
  std::vector<Vec3> V;
  std::map<std::array<long, 3>, int> index;
  auto vertex = [&](const Vec3& p) {
    const std::array<long, 3> key{std::lround(p.x() * 1e6), std::lround(p.y() * 1e6),
                                  std::lround(p.z() * 1e6)};
    const auto [it, added] = index.emplace(key, int(V.size()));
    if (added) V.push_back(p);
    return it->second;
  };
  std::vector<Eigen::Vector3i> F;
  // Each quad outward (away from the box's centre), whatever its corner order.
  auto quad = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const bool outward = (b - a).cross(c - a).dot((a + c) / 2 - Vec3(0.5, 1, 1.5)) > 0;
    if (outward) {
      F.emplace_back(vertex(a), vertex(b), vertex(c));
      F.emplace_back(vertex(a), vertex(c), vertex(d));
    } else {
      F.emplace_back(vertex(a), vertex(c), vertex(b));
      F.emplace_back(vertex(a), vertex(d), vertex(c));
    }
  };
  const Vec3 X(1, 0, 0), Y(0, 2, 0), Z(0, 0, 3), O = Vec3::Zero();
  for (const auto& [o, v] :
       {std::pair{O, Y}, std::pair{Vec3(O + Z), Y}, std::pair{O, Z}, std::pair{Vec3(O + Y), Z}})
    for (int i = 0; i < strips; ++i)
      quad(o + X * i / strips, o + X * (i + 1) / strips, o + X * (i + 1) / strips + v,
           o + X * i / strips + v);
  for (const Vec3& o : {O, X}) quad(o, o + Y, o + Y + Z, o + Z);
  return shapes::outward_surface(V, F);
}

}  // namespace

// Each edge between two facets is a segment TetGen keeps and refines; with
// one facet per triangle the strips' edges meet at angles of about a degree,
// and quality refinement adds points along every one of them (CGAL's
// rotor_small ran for more than ten minutes, turbine gave 786k tets instead of
// 133k). The first try reaches its Steiner cap, and the flat faces merged
// mesh the strip box like a plain one.
TEST(TetContract, SliverTessellationOfFlatFacesMeshesLikeAPlainOne) {
  const SurfaceMesh strips = strip_tessellated_box(60);
  const SurfaceMesh plain = shapes::box(Vec3(0, 0, 0), Vec3(1, 2, 3), 1);
  EXPECT_EQ(coplanar_groups(strips).maxCoeff() + 1, 6);
  TetrahedralizeConfig cfg;
  cfg.tet_size = 0.05;
  TetStageInfo info;
  const TetMesh m = tetrahedralize(strips, cfg, &info), reference = tetrahedralize(plain, cfg);
  EXPECT_EQ(info.mesher, "TetGen (flat faces merged)");
  ASSERT_FALSE(info.notes.empty());
  EXPECT_NE(info.notes.front().find("Steiner points"), std::string::npos) << info.notes.front();
  check_contract(strips, m, "strip-tessellated box", true);
  EXPECT_LT(double(m.T.rows()), 1.5 * double(reference.T.rows()))
      << m.T.rows() << " tets against " << reference.T.rows() << " for the plain box";
  // Merged from the start: the same.
  cfg.merge_flat_faces = true;
  check_contract(strips, tetrahedralize(strips, cfg), "strip-tessellated box, merged", true);
}

// The cap bounds TetGen's points, not its time (CGAL's rotor_small looped
// without adding points past 6.9 x the estimate): on a CAD-like input the
// per-triangle try also has a time bound, after which the faces are merged.
TEST(TetContract, PerTriangleTryPastItsTimeBoundMergesTheFlatFaces) {
  const SurfaceMesh strips = strip_tessellated_box(60);
  TetrahedralizeConfig cfg;
  cfg.tet_size = 0.05;
  cfg.steiner_cap = 0;              // no cap: only the time bound can end the first try
  cfg.per_triangle_seconds = 0.05;  // far less than TetGen needs with one facet per triangle (seconds)
  TetStageInfo info;
  const TetMesh m = tetrahedralize(strips, cfg, &info);
  EXPECT_EQ(info.mesher, "TetGen (flat faces merged)");
  ASSERT_FALSE(info.notes.empty());
  EXPECT_NE(info.notes.front().find("it ran for more than 0.05 s"), std::string::npos) << info.notes.front();
  check_contract(strips, m, "strip-tessellated box, time bound", true);
}
