// Crease-bounded faces (field/crease_faces.h) and the `face` selector that
// resolves one at tet resolution (field/constraints.h), on procedural shapes
// whose faces are known exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "field/constraints.h"
#include "field/crease_faces.h"
#include "field/sweep_config.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

// Triangles of `s` whose three vertices have coordinate `axis` equal to `value`.
std::vector<int> triangles_on_plane(const SurfaceMesh& s, int axis, double value) {
  std::vector<int> out;
  for (int f = 0; f < s.F.rows(); ++f) {
    bool on = true;
    for (int k = 0; k < 3; ++k) on = on && std::abs(s.V(s.F(f, k), axis) - value) < 1e-12;
    if (on) out.push_back(f);
  }
  return out;
}

TEST(CreaseFaces, BoxSidesAreItsFaces) {
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  const std::vector<int> end = triangles_on_plane(box, 0, 3.0);
  ASSERT_FALSE(end.empty());
  EXPECT_EQ(crease_face(box, end.front(), 45), end);
  EXPECT_NEAR(triangles_area(box, end), 1.0, 1e-12);
  // Just below the box's 90 degree edges the whole side is still one face;
  // above them, everything is (no crease left).
  EXPECT_EQ(crease_face(box, end.front(), 89), end);
  EXPECT_EQ(crease_face(box, end.front(), 91).size(), size_t(box.F.rows()));
  // A corner has three faces: the end and two long sides.
  int corner = -1;
  for (int v = 0; v < box.V.rows(); ++v)
    if ((box.V.row(v) - Eigen::RowVector3d(3, 1, 1)).norm() < 1e-12) corner = v;
  ASSERT_GE(corner, 0);
  const auto faces = crease_faces_at(box, corner, 45);
  ASSERT_EQ(faces.size(), 3u);
  std::vector<double> areas;
  for (const auto& f : faces) areas.push_back(triangles_area(box, f));
  std::sort(areas.begin(), areas.end());
  EXPECT_NEAR(areas[0], 1.0, 1e-12);
  EXPECT_NEAR(areas[1], 3.0, 1e-12);
  EXPECT_NEAR(areas[2], 3.0, 1e-12);
  // The nearest triangle to a point on the end face lies on it.
  const int t = nearest_triangle(box, Vec3(3.0, 0.37, 0.61));
  EXPECT_TRUE(std::binary_search(end.begin(), end.end(), t));
}

TEST(CreaseFaces, SmoothSurfaceIsOneFace) {
  const SurfaceMesh torus = shapes::torus(3.0, 1.0, 24);
  EXPECT_EQ(crease_face(torus, 0, 45).size(), size_t(torus.F.rows()));
  EXPECT_EQ(crease_faces_at(torus, 0, 45).size(), 1u);
}

TEST(FaceSelector, SelectsTheFaceAtTetResolution) {
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  TetrahedralizeConfig tc;
  tc.tet_size = 0.08;
  const TetMesh tet = tetrahedralize(box, tc);
  const SweepConfig c = parse_sweep_config(nlohmann::json::parse(R"({
    "min": [{"face": {"point": [0.0, 0.5, 0.5]}}],
    "max": [{"face": {"point": [3.1, 0.2, 0.9], "feature_angle": 30}}]})"),
                                           "faces.json");
  ASSERT_EQ(c.min[0].kind, Selector::Kind::face);
  EXPECT_EQ(c.min[0].feature_angle, 45);
  EXPECT_EQ(c.max[0].feature_angle, 30);
  const SweepConstraints k = resolve_constraints(c, box, tet);
  // Exactly the tet boundary vertices on each end face (Steiner points included).
  std::vector<int> at0, at3;
  for (int v = 0; v < tet.V.rows(); ++v) {
    if (tet.vertex_surface_triangle(v) < 0) continue;  // interior
    if (std::abs(tet.V(v, 0)) < 1e-9) at0.push_back(v);
    if (std::abs(tet.V(v, 0) - 3) < 1e-9) at3.push_back(v);
  }
  EXPECT_EQ(k.min_vertices, at0);
  EXPECT_EQ(k.max_vertices, at3);
  EXPECT_GT(at0.size(), size_t(49));  // more than the input's 7 x 7 grid: Steiner points too
}

TEST(FaceSelector, BadFeatureAngleIsAConfigError) {
  try {
    parse_sweep_config(
        nlohmann::json::parse(R"({"min": [{"face": {"point": [0, 0, 0], "feature_angle": 180}}],
                                                 "max": [{"vertices": [1]}]})"),
        "bad.json");
    ADD_FAILURE() << "accepted feature_angle 180";
  } catch (const ConfigError& e) {
    EXPECT_NE(
        std::string(e.what()).find("min[0].face.feature_angle: the feature angle must be between 0 and 180"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_sweep_config(nlohmann::json::parse(R"({"min": [{"face": {"center": [0, 0, 0]}}],
                                                           "max": [{"vertices": [1]}]})"),
                                  "bad.json"),
               ConfigError);
}

}  // namespace
