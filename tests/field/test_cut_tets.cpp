// Cuts (issue 15): the tet mesh of a procedural torus split along a cut disk
// keeps its volume and orientation, the disk's vertices are duplicated into two
// sides of equal size, the field runs 0 -> 1 around the loop, and each bad cut
// is its own ConfigError naming the JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "field/constraints.h"
#include "field/cut_tets.h"
#include "field/harmonic_field.h"
#include "field/sweep_config.h"
#include "field/cut_fixture.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Torus R = 3, r = 1 around z; the plane y = 0 meets it in two disks, at x = +3 and x = -3.
const TetMesh& torus_tets() {
  static const TetMesh tets = [] {
    TetrahedralizeConfig tc;
    tc.tet_size = 0.06;
    return tetrahedralize(shapes::torus(3.0, 1.0, 32), tc);
  }();
  return tets;
}

using hexsweep::testing::cut_at;

double volume(const TetMesh& m, double* min_volume = nullptr) {
  double v = 0, lo = 1e300;
  for (Eigen::Index t = 0; t < m.T.rows(); ++t) {
    const double x = tet_volume(m.V.row(m.T(t, 0)), m.V.row(m.T(t, 1)), m.V.row(m.T(t, 2)), m.V.row(m.T(t, 3)));
    v += x;
    lo = std::min(lo, x);
  }
  if (min_volume) *min_volume = lo;
  return v;
}

std::string cut_error(const std::vector<Cut>& cuts) {
  try {
    cut_tets(torus_tets(), cuts, "cut.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CutTets, SplitsTheTorusAlongOneDisk) {
  const TetMesh& tets = torus_tets();
  const CutTets c = cut_tets(tets, {cut_at({3, 0, 0}, {0, 1, 0}, 1.5)}, "cut.json");
  ASSERT_EQ(c.cuts.size(), 1u);
  const CutSide& s = c.cuts[0];
  std::cout << "cut: " << s.split_tets << " tets split, " << s.snapped << " vertices snapped, " << s.low.size()
            << " disk vertices, area " << s.area << "\n";
  EXPECT_GT(s.split_tets, 0);
  EXPECT_EQ(s.low.size(), s.high.size());
  EXPECT_EQ(s.where, "cuts[0]");
  // The disk is the torus' cross-section (a polygon inscribed in the circle of radius 1).
  EXPECT_NEAR(s.area, kPi, 0.05 * kPi);
  std::vector<int> both;
  std::set_intersection(s.low.begin(), s.low.end(), s.high.begin(), s.high.end(), std::back_inserter(both));
  EXPECT_TRUE(both.empty());
  // Same volume, every tet positive.
  double min_volume = 0;
  EXPECT_NEAR(volume(c.tets, &min_volume), volume(tets), 1e-9 * volume(tets));
  EXPECT_GT(min_volume, 0);
  // The disk's two sides are open: faces used by one tet are the surface plus
  // both copies of the disk; every other face is shared by exactly two.
  std::map<std::array<int, 3>, int> faces;
  constexpr int local[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (Eigen::Index t = 0; t < c.tets.T.rows(); ++t)
    for (const auto& f : local) {
      std::array<int, 3> k{c.tets.T(t, f[0]), c.tets.T(t, f[1]), c.tets.T(t, f[2])};
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  int once = 0, more = 0;
  for (const auto& [k, n] : faces) {
    once += n == 1;
    more += n > 2;
  }
  EXPECT_EQ(more, 0);
  EXPECT_EQ(once, int(c.tets.boundary_faces.rows() + 2 * s.low_faces.rows()));
  // The field: 0 on one side, 1 on the other, a monotone ramp around the loop.
  const SweepField f = solve_harmonic(c.tets, s.low, s.high);
  EXPECT_LT(f.max_principle_violation, 1e-9);
  // Half way round (x = -3) u is about 1/2; the normal points to +y, so u grows
  // from the -y side: at (0, -3, 0) a quarter, at (0, 3, 0) three quarters.
  auto u_near = [&](const Vec3& p) {
    Eigen::Index best = 0;
    (c.tets.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
    return f.u[best];
  };
  EXPECT_NEAR(u_near({-3, 0, 0}), 0.5, 0.05);
  EXPECT_NEAR(u_near({0, -3, 0}), 0.25, 0.05);
  EXPECT_NEAR(u_near({0, 3, 0}), 0.75, 0.05);
}

TEST(CutTets, TwoCutsOnOneLoop) {
  const TetMesh& tets = torus_tets();
  Cut second = cut_at({-3, 0, 0}, {0, -1, 0}, 1.5);
  second.where = "cuts[1]";
  const CutTets c = cut_tets(tets, {cut_at({3, 0, 0}, {0, 1, 0}, 1.5), second}, "cut.json");
  ASSERT_EQ(c.cuts.size(), 2u);
  EXPECT_EQ(c.cuts[1].where, "cuts[1]");
  double min_volume = 0;
  EXPECT_NEAR(volume(c.tets, &min_volume), volume(tets), 1e-9 * volume(tets));
  EXPECT_GT(min_volume, 0);
}

TEST(CutTets, TouchesNoSurface) {
  const std::string e = cut_error({cut_at({0, 0, 0}, {0, 1, 0}, 1.0)});  // the torus' hole
  EXPECT_NE(e.find("cut.json: cuts[0]: the cut touches no surface"), std::string::npos) << e;
}

TEST(CutTets, NotOneDiskSeveralPieces) {
  const std::string e = cut_error({cut_at({0, 0, 0}, {0, 1, 0}, 5.0)});  // both cross-sections
  EXPECT_NE(e.find("cut.json: cuts[0]: the section is not one disk"), std::string::npos) << e;
  EXPECT_NE(e.find("2 separate pieces"), std::string::npos) << e;
}

TEST(CutTets, NotOneDiskAnnulus) {
  // The plane z = 0 meets the torus in an annulus (radii 2 to 4).
  const std::string e = cut_error({cut_at({3, 0, 0}, {0, 0, 1}, 10.0)});
  EXPECT_NE(e.find("cut.json: cuts[0]: the section is not one disk"), std::string::npos) << e;
  EXPECT_NE(e.find("Euler characteristic 0"), std::string::npos) << e;
}

TEST(CutTets, DoesNotSeparateWhenTheRadiusIsTooSmall) {
  const std::string e = cut_error({cut_at({3, 0, 0}, {0, 1, 0}, 0.5)});
  EXPECT_NE(e.find("cut.json: cuts[0]: the cut does not separate"), std::string::npos) << e;
}

TEST(CutTets, CutsMustNotMeet) {
  Cut a = cut_at({3, 0, 0}, {0, 1, 0}, 1.5), b = cut_at({3, 0, 0}, {1, 1, 0}, 2.2);
  b.where = "cuts[1]";
  const std::string e = cut_error({a, b});
  EXPECT_NE(e.find("cut.json: cuts[1]: the cut crosses cuts[0]"), std::string::npos) << e;
}

TEST(CutTets, SplittingAGenusZeroShapeDoesNotSeparateAHandle) {
  // A cut through a cylinder cuts it in two: each part has only one of u = 0, u = 1.
  const TetMesh tets = tetrahedralize(shapes::cylinder(1.0, 4.0, 24), [] {
    TetrahedralizeConfig tc;
    tc.tet_size = 0.08;
    return tc;
  }());
  SweepConfig config;
  config.source = "cut.json";
  config.cuts = {cut_at({0, 0, 2}, {0, 0, 1}, 1.5)};
  const CutTets c = cut_tets(tets, config.cuts, config.source);
  try {
    resolve_constraints(config, SurfaceMesh(), c.tets, Eigen::VectorXi(), c.cuts);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.json: cuts[0]: the cut does not separate a handle"), std::string::npos)
        << e.what();
  }
}

TEST(CutTets, ConfigKey) {
  const SweepConfig c = parse_sweep_config(
      nlohmann::json::parse(R"({"cuts": [{"point": [3, 0, 0], "normal": [0, 2, 0], "radius": 1.5}]})"), "c.json");
  ASSERT_EQ(c.cuts.size(), 1u);
  EXPECT_FALSE(c.automatic());
  EXPECT_TRUE(c.min.empty() && c.max.empty());
  EXPECT_NEAR(c.cuts[0].normal.y(), 1.0, 1e-15);
  EXPECT_EQ(c.cuts[0].where, "cuts[0]");
  // With cuts, one of min / max alone is allowed.
  EXPECT_NO_THROW(parse_sweep_config(
      nlohmann::json::parse(R"({"cuts": [{"point": [0, 0, 0], "normal": [0, 0, 1], "radius": 1}],
                                "max": [{"nearest": [0, 0, 0]}]})"),
      "c.json"));
  auto error = [](const char* text) {
    try {
      parse_sweep_config(nlohmann::json::parse(text), "c.json");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(R"({"cuts": []})"), "c.json: cuts: expected a non-empty array of cuts");
  EXPECT_EQ(error(R"({"cuts": [{"point": [0, 0, 0], "normal": [0, 0, 0], "radius": 1}]})"),
            "c.json: cuts[0].normal: the normal must not be zero");
  EXPECT_EQ(error(R"({"cuts": [{"point": [0, 0, 0], "normal": [0, 0, 1], "radius": -1}]})"),
            "c.json: cuts[0].radius: the radius must be positive");
  EXPECT_EQ(error(R"({"cuts": [{"point": [0, 0, 0], "normal": [0, 0, 1]}]})"), "c.json: cuts[0]: missing key \"radius\"");
  EXPECT_NE(error(R"({"cuts": [{"point": [0, 0, 0], "normal": [0, 0, 1], "radius": 1, "x": 2}]})")
                .find("c.json: cuts[0]: unknown key \"x\""),
            std::string::npos);
}
