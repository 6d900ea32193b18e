// The tet stage around TetGen: CGAL Mesh_3 as the last fallback, CGAL's pipe
// (TetGen asserts on it) meshed through the fallbacks, and a very fine input
// tetrahedralised from a simplified copy. The links to the input surface are
// re-derived by closest points there; check them against the input.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "field/crease_faces.h"
#include "geometry/surface_projector.h"
#include "io/read_surface.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "tetra/isolated.h"
#include "tetra/mesh3_tetrahedralize.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

// Positive tets filling about the enclosed volume; boundary faces are exactly
// the faces of one tet, outward; every link to the input is near: face
// centroids and boundary vertices within `near` of their (named) input triangle,
// input vertices within `near` of their tet vertex.
void check_relinked(const SurfaceMesh& s, const TetMesh& m, double near, double volume_tol, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_GT(m.T.rows(), 0);
  ASSERT_EQ(m.boundary_face_triangle.size(), m.boundary_faces.rows());
  ASSERT_EQ(m.vertex_surface_triangle.size(), m.V.rows());
  ASSERT_EQ(m.input_vertex.size(), s.V.rows());
  double vol = 0;
  long bad = 0;
  std::map<std::array<int, 3>, int> faces;
  for (Eigen::Index t = 0; t < m.T.rows(); ++t) {
    const double v = tet_volume(m.V.row(m.T(t, 0)), m.V.row(m.T(t, 1)), m.V.row(m.T(t, 2)), m.V.row(m.T(t, 3)));
    if (!(v > 0)) ++bad;
    vol += v;
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> f{m.T(t, (k + 1) % 4), m.T(t, (k + 2) % 4), m.T(t, (k + 3) % 4)};
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  EXPECT_EQ(bad, 0);
  const double enclosed = enclosed_volume(s);
  EXPECT_NEAR(vol, enclosed, volume_tol * enclosed);
  long once = 0;
  for (const auto& [f, n] : faces) once += n == 1;
  EXPECT_EQ(once, m.boundary_faces.rows());
  const SurfaceMesh boundary{m.V, m.boundary_faces};
  EXPECT_NEAR(enclosed_volume(boundary), vol, 1e-9 * vol);  // outward and closed
  const SurfaceProjector on_input(s);
  std::vector<char> on_boundary(size_t(m.V.rows()), 0);
  for (Eigen::Index b = 0; b < m.boundary_faces.rows(); ++b) {
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 3; ++k) c += m.V.row(m.boundary_faces(b, k)).transpose() / 3, on_boundary[size_t(m.boundary_faces(b, k))] = 1;
    const int t = m.boundary_face_triangle[b];
    ASSERT_GE(t, 0);
    ASSERT_LT(t, s.F.rows());
    EXPECT_LE(on_input.closest(c).distance, near);
    // The named triangle holds the centroid (to `near`): with the flat faces
    // merged a centroid may lie on the edge between two coplanar triangles,
    // and the closest-point query may name the other one.
    EXPECT_LE(distance_to_triangle(s, t, c), near);
  }
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) EXPECT_EQ(m.vertex_surface_triangle[v] >= 0, bool(on_boundary[size_t(v)]));
  for (Eigen::Index i = 0; i < s.V.rows(); ++i) {
    ASSERT_GE(m.input_vertex[i], 0);
    EXPECT_TRUE(on_boundary[size_t(m.input_vertex[i])]);
    EXPECT_LE((m.V.row(m.input_vertex[i]) - s.V.row(i)).norm(), near);
  }
}

}  // namespace

TEST(TetFallback, Mesh3MeshesACylinderWithItsEdgesProtected) {
  const SurfaceMesh s = shapes::cylinder(1.0, 2.0, 24);
  const double h = 0.1 * bounding_box_diagonal(s.V);
  TetMesh m = tetrahedralize_mesh3(s, h);
  link_to_input_surface(m, s);
  check_relinked(s, m, h, 0.03, "cylinder, CGAL Mesh_3");
}

TEST(TetFallback, PipeMeshesThroughTheFallbacks) {
  const std::string path = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/pipe.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not fetched";
  const SurfaceMesh s = read_surface(path);
  TetrahedralizeConfig off;
  off.fallback = false;
  try {
    tetrahedralize_input(s, off, path);
    FAIL() << "TetGen accepted pipe.off: pick another input for this test";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::bad_input);
    EXPECT_EQ(std::string(e.what()).rfind(path + ": TetGen failed", 0), 0u) << e.what();
  }
  TetStageInfo info;
  const TetMesh m = tetrahedralize_input(s, {}, path, &info);
  EXPECT_NE(info.mesher, "TetGen");
  ASSERT_FALSE(info.notes.empty());
  EXPECT_EQ(info.notes.front().rfind("TetGen failed", 0), 0u) << info.notes.front();
  const double h = TetrahedralizeConfig{}.tet_size * bounding_box_diagonal(s.V);
  check_relinked(s, m, h, info.mesher == "CGAL Mesh_3" ? 0.05 : 1e-9, "pipe.off, " + info.mesher);
}

TEST(TetFallback, VeryFineInputIsTetrahedralisedFromASimplifiedCopy) {
  const SurfaceMesh s = shapes::torus(3.0, 1.0, 64);  // 24576 triangles, edges ~ 0.14 x the tet size
  TetrahedralizeConfig c;
  c.tet_size = 0.06;
  TetStageInfo info;
  const TetMesh m = tetrahedralize(s, c, &info);
  EXPECT_EQ(info.mesher, "TetGen");
  ASSERT_EQ(info.notes.size(), 1u);
  EXPECT_NE(info.notes[0].find("simplified copy"), std::string::npos) << info.notes[0];
  const double h = c.tet_size * bounding_box_diagonal(s.V);
  // Chords of the copy cut into the curved tube (the minor radius is only
  // 1.4 tet edges here); the hex stage projects onto the input itself.
  check_relinked(s, m, h, 0.03, "fine torus, simplified");
  // Fewer tet vertices than input vertices: impossible for TetGen on the
  // input itself, which keeps every input vertex.
  EXPECT_LT(m.V.rows(), s.V.rows());
}

// A mesher still running at the deadline is killed: a TimeLimitError after
// about the deadline, not after the mesher's own time.
TEST(TetIsolation, ChildRunningPastTheDeadlineIsKilled) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_isolated(
        [] {
          std::this_thread::sleep_for(std::chrono::seconds(20));
          return TetMesh{};
        },
        "TetGen", Deadline::in_seconds(0.3));
    FAIL() << "no TimeLimitError";
  } catch (const TimeLimitError& e) {
    EXPECT_EQ(e.code(), ExitCode::time_limit);
    EXPECT_NE(std::string(e.what()).find("TetGen was stopped after"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.3 s time limit"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

// With time to spare, the deadline changes nothing; the tet stage rethrows a
// limit without trying the fallbacks.
TEST(TetIsolation, DeadlineWithTimeToSpareAndExpiredDeadline) {
  const SurfaceMesh cube = shapes::box(Vec3::Zero(), Vec3::Ones(), 3);
  TetrahedralizeConfig config;
  config.tet_size = 0.2;
  config.deadline = Deadline::in_seconds(60);
  TetStageInfo info;
  const TetMesh m = tetrahedralize(cube, config, &info);
  EXPECT_GT(m.T.rows(), 0);
  EXPECT_EQ(info.mesher, "TetGen");
  config.deadline = Deadline::in_seconds(1e-9);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_THROW(tetrahedralize(cube, config), TimeLimitError);
}
