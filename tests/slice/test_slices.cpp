// Level-set slices and their flattening on procedural shapes with known topology.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "field/constraints.h"
#include "field/harmonic_field.h"
#include "field/sweep_config.h"
#include "mesh/error.h"
#include "shapes/branching.h"
#include "shapes/procedural.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

struct Sweep {
  TetMesh tet;
  SweepField field;
  std::vector<LevelSet> levels;
};

Sweep sweep(const SurfaceMesh& s, const std::string& config, double tet_size, int n) {
  Sweep r;
  TetrahedralizeConfig tc;
  tc.tet_size = tet_size;
  r.tet = tetrahedralize(s, tc);
  const SweepConstraints c =
      resolve_constraints(parse_sweep_config(nlohmann::json::parse(config), "test.json"), s, r.tet);
  r.field = solve_harmonic(r.tet, c.min_vertices, c.max_vertices);
  r.levels = extract_level_sets(r.tet, r.field.u, n);
  return r;
}

double loop_area(const SliceComponent& c, const std::vector<int>& loop) {
  double a = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2 p = c.uv.row(loop[i]), q = c.uv.row(loop[(i + 1) % loop.size()]);
    a += 0.5 * (p.x() * q.y() - p.y() * q.x());
  }
  return a;
}

// Checks the slice contract on every component: vertices on their tet edges
// at the iso value, triangles inside their tets with normals along grad u,
// boundary vertices on the tet mesh's boundary edges, and (for flattened disks)
// a bijective, counter-clockwise uv map.
void check_contract(const Sweep& r) {
  std::set<std::pair<int, int>> boundary_edges;
  for (int f = 0; f < r.tet.boundary_faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = r.tet.boundary_faces(f, k), b = r.tet.boundary_faces(f, (k + 1) % 3);
      boundary_edges.insert({std::min(a, b), std::max(a, b)});
    }
  for (const LevelSet& ls : r.levels)
    for (const SliceComponent& c : ls.components) {
      for (int i = 0; i < c.V.rows(); ++i) {
        const int a = c.edge(i, 0), b = c.edge(i, 1);
        ASSERT_LT(r.field.u(a), c.value);
        ASSERT_GE(r.field.u(b), c.value);
        EXPECT_NEAR((1 - c.t(i)) * r.field.u(a) + c.t(i) * r.field.u(b), c.value, 1e-12);
        EXPECT_LT((Vec3(c.V.row(i)) - ((1 - c.t(i)) * r.tet.V.row(a) + c.t(i) * r.tet.V.row(b)).transpose()).norm(),
                  1e-12);
      }
      for (int f = 0; f < c.F.rows(); ++f) {
        // grad u of the source tet.
        Eigen::Matrix3d E;
        Eigen::Vector3d du;
        const int t = c.tet(f);
        for (int k = 0; k < 3; ++k) {
          E.row(k) = r.tet.V.row(r.tet.T(t, k + 1)) - r.tet.V.row(r.tet.T(t, 0));
          du(k) = r.field.u(r.tet.T(t, k + 1)) - r.field.u(r.tet.T(t, 0));
        }
        const Vec3 g = E.inverse() * du;
        const Vec3 p0 = c.V.row(c.F(f, 0)), p1 = c.V.row(c.F(f, 1)), p2 = c.V.row(c.F(f, 2));
        EXPECT_GE((p1 - p0).cross(p2 - p0).dot(g), 0.0);
        for (int k = 0; k < 3; ++k) {  // every vertex on an edge of the triangle's tet
          const int a = c.edge(c.F(f, k), 0), b = c.edge(c.F(f, k), 1);
          int hits = 0;
          for (int j = 0; j < 4; ++j) hits += (r.tet.T(t, j) == a) + (r.tet.T(t, j) == b);
          EXPECT_EQ(hits, 2);
        }
      }
      for (const auto& loop : c.boundary_loops)
        for (int v : loop) {
          const int a = c.edge(v, 0), b = c.edge(v, 1);
          EXPECT_TRUE(boundary_edges.count({std::min(a, b), std::max(a, b)})) << "boundary vertex inside";
        }
      if (c.flattening != "none") {
        EXPECT_TRUE(is_bijective(c.uv, c.F, c.boundary_loops[0]));
        EXPECT_GT(loop_area(c, c.boundary_loops[0]), 0.0) << "boundary loop not counter-clockwise";
      }
    }
}

}  // namespace

TEST(Slices, CylinderSlicesAreFlatDisks) {
  Sweep r = sweep(shapes::cylinder(1.0, 4.0, 20),
                  R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": 1e-9}}],
                      "max": [{"halfspace": {"normal": [0, 0, -1], "offset": -3.999999999}}]})",
                  0.07, 20);
  ASSERT_EQ(r.levels.size(), 20u);
  flatten_level_sets(r.levels);
  for (const LevelSet& ls : r.levels) {
    EXPECT_NEAR(ls.value, (ls.level + 0.5) / 20, 5e-5);
    ASSERT_EQ(ls.components.size(), 1u) << "level " << ls.level;
    const SliceComponent& c = ls.components[0];
    EXPECT_TRUE(c.is_disk);
    EXPECT_EQ(euler_characteristic(c), 1);
    EXPECT_NEAR(c.V.col(2).mean(), 4 * ls.value, 4e-3);
    EXPECT_EQ(c.flattening, "lscm");
    EXPECT_LT(c.angle_distortion, 1.01);  // a planar slice flattens almost isometrically
  }
  EXPECT_NO_THROW(require_disk_slices(r.levels));
  check_contract(r);
}

TEST(Slices, TwistedUTubeAutomaticDefaultGivesDisksOnly) {
  Sweep r = sweep(shapes::twisted_u_tube(16), "{}", 0.05, 30);
  flatten_level_sets(r.levels);
  for (const LevelSet& ls : r.levels) {
    ASSERT_EQ(ls.components.size(), 1u) << "level " << ls.level;
    EXPECT_TRUE(ls.components[0].is_disk);
  }
  check_contract(r);
}

TEST(Slices, YShapeSplitsFromOneComponentToTwo) {
  Sweep r = sweep(shapes::y_shape(0.12),
                  R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": -1.75}}],
                      "max": [{"ball": {"center": [1.3, 0, 1.5], "radius": 0.5}},
                              {"ball": {"center": [-1.3, 0, 1.5], "radius": 0.5}}]})",
                  0.05, 40);
  flatten_level_sets(r.levels);
  // Component counts are non-decreasing 1 ... 1, 2 ... 2: exactly one change.
  int changes = 0;
  for (size_t k = 0; k < r.levels.size(); ++k) {
    const size_t n = r.levels[k].components.size();
    ASSERT_TRUE(n == 1 || n == 2) << "level " << k << ": " << n;
    if (k > 0 && n != r.levels[k - 1].components.size()) {
      ++changes;
      EXPECT_EQ(n, 2u);
    }
    for (const auto& c : r.levels[k].components) EXPECT_TRUE(c.is_disk);
  }
  EXPECT_EQ(changes, 1);
  EXPECT_EQ(r.levels.front().components.size(), 1u);
  EXPECT_EQ(r.levels.back().components.size(), 2u);
  check_contract(r);
}

TEST(Slices, FlatTorusBottomToTopGivesAnnuliAndATopologyError) {
  Sweep r = sweep(shapes::torus(3.0, 1.0, 12),
                  R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": -0.8}}],
                      "max": [{"halfspace": {"normal": [0, 0, -1], "offset": -0.8}}]})",
                  0.07, 10);
  for (const LevelSet& ls : r.levels) {
    ASSERT_EQ(ls.components.size(), 1u);
    EXPECT_FALSE(ls.components[0].is_disk);
    EXPECT_EQ(ls.components[0].boundary_loops.size(), 2u);
    EXPECT_EQ(euler_characteristic(ls.components[0]), 0);  // annulus
  }
  try {
    require_disk_slices(r.levels);
    FAIL() << "no error";
  } catch (const TopologyError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("slice 0 (u = 0.05)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2 boundary loops"), std::string::npos) << msg;
    EXPECT_NE(msg.find("other min/max constraints"), std::string::npos) << msg;
  }
  flatten_level_sets(r.levels);  // non-disks are skipped, not an error
  EXPECT_EQ(r.levels[0].components[0].flattening, "none");
}

TEST(Slices, TorusLeftToRightGivesOnlyDisks) {
  Sweep r = sweep(shapes::torus(3.0, 1.0, 12),
                  R"({"min": [{"halfspace": {"normal": [1, 0, 0], "offset": -3.8}}],
                      "max": [{"halfspace": {"normal": [-1, 0, 0], "offset": -3.8}}]})",
                  0.06, 30);
  EXPECT_NO_THROW(require_disk_slices(r.levels));
  flatten_level_sets(r.levels);
  std::vector<size_t> counts;
  for (const LevelSet& ls : r.levels) counts.push_back(ls.components.size());
  EXPECT_EQ(counts.front(), 1u);
  EXPECT_EQ(counts.back(), 1u);
  EXPECT_EQ(*std::max_element(counts.begin(), counts.end()), 2u);
  check_contract(r);
}

TEST(Flatten, TutteFallbackIsBijectiveAndLocateInverts) {
  Sweep r = sweep(shapes::twisted_u_tube(16), "{}", 0.06, 5);
  for (LevelSet& ls : r.levels)
    for (SliceComponent& c : ls.components) {
      flatten_component(c, FlattenMethod::tutte);
      EXPECT_EQ(c.flattening, "tutte");
      EXPECT_TRUE(is_bijective(c.uv, c.F, c.boundary_loops[0]));
      // uv -> triangle + barycentrics -> 3D recovers a vertex-weighted interior point.
      const int f = int(c.F.rows()) / 2;
      const Vec2 p = (c.uv.row(c.F(f, 0)) + c.uv.row(c.F(f, 1)) + c.uv.row(c.F(f, 2))) / 3.0;
      const UvLocation loc = locate_uv(c, p);
      ASSERT_EQ(loc.triangle, f);
      const Vec3 x = (c.V.row(c.F(f, 0)) + c.V.row(c.F(f, 1)) + c.V.row(c.F(f, 2))) / 3.0;
      EXPECT_LT((uv_to_3d(c, loc) - x).norm(), 1e-9);
    }
  // A folded map is rejected.
  SliceComponent& c = r.levels[2].components[0];
  flatten_component(c);
  Eigen::MatrixX2d bad = c.uv;
  bad.row(c.F(0, 0)).swap(bad.row(c.F(0, 1)));
  EXPECT_FALSE(is_bijective(bad, c.F, c.boundary_loops[0]));
}

// TetGen keeps zero-volume tets where four surface points are coplanar (the
// quads of a tessellated torus). Their own geometry cannot orient the level-set
// triangles in them; the slice must still come out as one consistently
// oriented disk. Here two pyramids over one square, split along different
// diagonals, are glued by the flat tet between the diagonals.
TEST(Slices, AFlatTetLeavesTheSliceAnOrientedDisk) {
  TetMesh tet;
  tet.V.resize(6, 3);
  tet.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 1, 0.5, 0.5, -1;
  tet.T.resize(5, 4);
  tet.T << 0, 1, 2, 4, 0, 2, 3, 4, 0, 3, 1, 5, 1, 3, 2, 5, 0, 1, 2, 3;
  for (const double sign : {1.0, -1.0}) {
    Eigen::VectorXd u(6);
    for (int v = 0; v < 6; ++v) u(v) = 0.5 + sign * (tet.V(v, 0) + 0.37 * tet.V(v, 1) + 0.01 * tet.V(v, 2) - 0.7);
    const std::vector<LevelSet> levels = extract_level_sets(tet, u, std::vector<double>{0.5});
    ASSERT_EQ(levels.size(), 1u);
    ASSERT_EQ(levels[0].components.size(), 1u);
    const SliceComponent& c = levels[0].components[0];
    EXPECT_TRUE(c.is_disk) << c.boundary_loops.size() << " boundary loops";
    std::map<std::pair<int, int>, int> used;
    for (int f = 0; f < c.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) ++used[{c.F(f, k), c.F(f, (k + 1) % 3)}];
    for (const auto& [e, n] : used) EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " used " << n << " times";
    // The triangles that do have area face along grad u.
    const Vec3 g = sign * Vec3(1, 0.37, 0.01);
    for (int f = 0; f < c.F.rows(); ++f) {
      const Vec3 p0 = c.V.row(c.F(f, 0)), p1 = c.V.row(c.F(f, 1)), p2 = c.V.row(c.F(f, 2));
      EXPECT_GE((p1 - p0).cross(p2 - p0).dot(g), -1e-12);
    }
  }
}
