// Regression for the sweep ends on smooth domes (the femur, blade and bunny
// trouble): a capsule swept tip to tip, min and max small point-like regions
// on the two hemispherical domes. The end layouts are carried onto the domes
// (sweep_caps), which leaves hexes at the rim with two faces on one smooth
// surface; before the optimiser's untangling was made lexicographic (minimum
// first, capped frame sum as tie-breaker, one ring of neighbours active) the
// optimised mesh ended at min SJ 0.086 (the assembled one has 4 inverted
// hexes), after it 0.122: the rim geometry, not the optimiser, bounds it.
// Padded ends (sweep/padded_end.h) give every rim edge a second hex.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <iostream>

#include "field/selectors.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "sweep/hexmesh_pipeline.h"

namespace hexsweep {
namespace {

// Capsule of radius r around the z segment [0, length] as a surface of
// revolution: pole, latitude rings (hemisphere, cylinder, hemisphere), pole;
// outward oriented.
SurfaceMesh capsule(double r, double length, int around = 48, int quarter = 12, int along = 24) {
  std::vector<Vec3> profile;  // (radius, 0, z) from the bottom pole up, poles excluded
  const double pi = std::acos(-1.0);
  for (int i = 1; i <= quarter; ++i) {
    const double a = -pi / 2 + pi / 2 * i / quarter;
    profile.emplace_back(r * std::cos(a), 0, r * std::sin(a));
  }
  for (int i = 1; i < along; ++i) profile.emplace_back(r, 0, length * i / along);
  for (int i = 0; i < quarter; ++i) {
    const double a = pi / 2 * i / quarter;
    profile.emplace_back(r * std::cos(a), 0, length + r * std::sin(a));
  }
  const int nr = int(profile.size());
  SurfaceMesh m;
  m.V.resize(2 + Eigen::Index(nr) * around, 3);
  m.V.row(0) = Vec3(0, 0, -r).transpose();
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < around; ++j) {
      const double t = 2 * pi * j / around;
      m.V.row(1 + i * around + j) = Vec3(profile[size_t(i)].x() * std::cos(t),
                                         profile[size_t(i)].x() * std::sin(t), profile[size_t(i)].z())
                                        .transpose();
    }
  const int top = 1 + nr * around;
  m.V.row(top) = Vec3(0, 0, length + r).transpose();
  std::vector<Eigen::Vector3i> f;
  auto id = [&](int i, int j) { return 1 + i * around + (j % around); };
  for (int j = 0; j < around; ++j) {
    f.emplace_back(0, id(0, j + 1), id(0, j));
    for (int i = 0; i + 1 < nr; ++i) {
      f.emplace_back(id(i, j), id(i, j + 1), id(i + 1, j + 1));
      f.emplace_back(id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
    f.emplace_back(top, id(nr - 1, j), id(nr - 1, j + 1));
  }
  m.F.resize(Eigen::Index(f.size()), 3);
  for (size_t k = 0; k < f.size(); ++k) m.F.row(Eigen::Index(k)) = f[k].transpose();
  return m;
}

// The capsule swept tip to tip: `adjust` changes the config before the run.
HexmeshPipelineResult sweep_capsule(const std::function<void(HexmeshPipelineConfig&)>& adjust) {
  const SurfaceMesh surface = capsule(0.6, 2.4);
  const double zmin = surface.V.col(2).minCoeff(), zmax = surface.V.col(2).maxCoeff();
  HexmeshPipelineConfig config;
  // Small caps of the two domes: the sweep ends are (nearly) points.
  config.sweep.min = {halfspace_selector({0, 0, 1}, zmin + 0.08)};
  config.sweep.max = {halfspace_selector({0, 0, -1}, -(zmax - 0.08))};
  config.sweep.slices = 40;
  config.tetra.tet_size = 0.06;
  adjust(config);
  return run_hexmesh_pipeline(surface, "capsule", config);
}

HexmeshPipelineResult sweep_capsule(SweepEnd ends) {
  return sweep_capsule([ends](HexmeshPipelineConfig& c) { c.hex.assemble.ends = ends; });
}

void print(const char* what, const HexStageResult& h) {
  std::cout << what << ": " << h.mesh.H.rows() << " hexes (n_w " << h.sweep.n_w << "), SJ min "
            << h.quality.min << " mean " << h.quality.mean << ", inverted " << h.quality.inverted
            << " (assembled " << h.optimization.initial_min_quality << ", " << h.optimization.initial_inverted
            << " inverted), rim angles " << h.sweep.rim_angle[0] << " / " << h.sweep.rim_angle[1]
            << ", blocks " << h.base_complex.blocks.size() << "\n";
}

TEST(DomeCap, CapsuleTipToTipIsPaddedAndValid) {
  const HexStageResult padded = sweep_capsule(SweepEnd::automatic).hex;
  print("capsule, automatic ends", padded);
  EXPECT_TRUE(padded.sweep.padded[0]);
  EXPECT_TRUE(padded.sweep.padded[1]);
  EXPECT_EQ(padded.quality.inverted, 0);
  EXPECT_GE(padded.quality.min, 0.4);
  EXPECT_GE(padded.quality.mean, 0.9);
  EXPECT_EQ(padded.base_complex.blocks.size(), 7u);  // Q, four ring patches, two end blocks
  EXPECT_LT(padded.fidelity.hex_to_input, 1e-6);     // boundary stays on the surface
  EXPECT_LT(padded.fidelity.volume_error, 0.01);

  // Plain caps: the rim hexes have two faces on the smooth dome and stay poor.
  const HexStageResult capped = sweep_capsule(SweepEnd::cap).hex;
  print("capsule, plain caps", capped);
  EXPECT_FALSE(capped.sweep.padded[0] || capped.sweep.padded[1]);
  EXPECT_EQ(capped.base_complex.blocks.size(), 5u);
  EXPECT_LT(capped.quality.min, padded.quality.min - 0.2);
}

// The capsule without the optimiser, both ends read as creases (threshold
// 178 against rim angles of about 163), so both are capped by their rim
// angle. `ends`: the style asked for; `switch_ends`: AssembleConfig's switch
// of branch 0's (min, max) ends; `retry`: the pipeline may retry bad ends.
HexmeshPipelineResult crease_read_capsule(SweepEnd ends, std::array<bool, 2> switch_ends = {false, false},
                                          bool retry = true) {
  return sweep_capsule([=](HexmeshPipelineConfig& c) {
    c.hex.optimize_mesh = false;
    c.hex.optimize.untangle = retry;  // the retries run only with the untangler on (not while screening)
    c.hex.assemble.padding_angle = 179;
    c.hex.assemble.ends = ends;
    c.hex.assemble.switch_ends = {switch_ends};
  });
}

TEST(DomeCap, EndWithInvertedHexesTriesTheOtherStyle) {
  // Capped as asked: the domes keep their folded rim hexes (no retry for a
  // style that was asked for).
  const HexmeshPipelineResult asked = crease_read_capsule(SweepEnd::cap);
  EXPECT_FALSE(asked.hex.sweep.padded[0] || asked.hex.sweep.padded[1]);
  ASSERT_GT(asked.hex.quality.inverted, 0);
  // Automatic: the same caps, then each end with inverted hexes near it is
  // built padded and kept where that leaves fewer (here the max end has all
  // of them; the min end is not touched and stays capped).
  const HexmeshPipelineResult tried = crease_read_capsule(SweepEnd::automatic);
  EXPECT_FALSE(tried.hex.sweep.padded[0]);
  EXPECT_TRUE(tried.hex.sweep.padded[1]);
  EXPECT_LT(tried.hex.quality.inverted, asked.hex.quality.inverted);
  int notes = 0;
  for (const std::string& w : tried.warnings)
    notes += w.find("tried in the other style") != std::string::npos;
  EXPECT_EQ(notes, 1);
  EXPECT_EQ(tried.hex.sweep.end_reason[0].find("tried"), std::string::npos) << tried.hex.sweep.end_reason[0];
  EXPECT_NE(tried.hex.sweep.end_reason[1].find("kept the ends switched"), std::string::npos)
      << tried.hex.sweep.end_reason[1];
  EXPECT_NE(tried.hex.sweep.end_reason[1].find("max end (capped"), std::string::npos)
      << tried.hex.sweep.end_reason[1];
  // The end zones name both free ends of the chain, min first.
  ASSERT_EQ(tried.hex.sweep.end_zones.size(), 2u);
  EXPECT_EQ(tried.hex.sweep.end_zones[0].side, 0);
  EXPECT_EQ(tried.hex.sweep.end_zones[0].first_layer, 0);
  EXPECT_EQ(tried.hex.sweep.end_zones[1].side, 1);
  EXPECT_EQ(tried.hex.sweep.end_zones[1].last_layer, tried.hex.sweep.n_w - 1);
}

// The switch (AssembleConfig::switch_ends) turns exactly the ends it names;
// the other keeps its own decision and reason.
TEST(DomeCap, SwitchTurnsOnlyTheNamedEnds) {
  for (int end = 0; end < 2; ++end) {
    std::array<bool, 2> sw = {end == 0, end == 1};
    const HexmeshPipelineResult r = crease_read_capsule(SweepEnd::automatic, sw, false);
    EXPECT_EQ(r.hex.sweep.padded[0], end == 0);
    EXPECT_EQ(r.hex.sweep.padded[1], end == 1);
    for (int e = 0; e < 2; ++e) {
      const std::string& why = r.hex.sweep.end_reason[size_t(e)];
      EXPECT_EQ(why.find("as requested"), std::string::npos) << why;
      EXPECT_EQ(why.find("instead, to try the other style") != std::string::npos, e == end) << why;
    }
  }
  // A style asked for is never switched.
  const HexmeshPipelineResult asked = crease_read_capsule(SweepEnd::cap, {true, true}, false);
  EXPECT_FALSE(asked.hex.sweep.padded[0] || asked.hex.sweep.padded[1]);
}

}  // namespace
}  // namespace hexsweep

namespace hexsweep {
namespace {

// Automatic constraints (no min/max given): the pipeline tries end-region
// sizes and principal-axis slabs and keeps the first valid mesh
// (HexmeshPipelineConfig::automatic_radii, automatic_axes).
HexmeshPipelineResult sweep_automatically(const SurfaceMesh& surface) {
  HexmeshPipelineConfig config;
  config.sweep.slices = 60;
  config.tetra.tet_size = 0.05;
  return run_hexmesh_pipeline(surface, "automatic", config);
}

TEST(AutomaticConstraints, BoxIsSweptFaceToFace) {
  // The geodesic diameter of a box runs corner to corner, where no hex fits.
  const HexmeshPipelineResult r = sweep_automatically(shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6));
  std::cout << r.constraints.description << "; " << r.warnings.back() << "\n";
  EXPECT_EQ(r.hex.quality.inverted, 0);
  EXPECT_GE(r.hex.quality.min, 0.3);
  EXPECT_EQ(r.hex.base_complex.blocks.size(), 5u);  // flat end faces: plain caps
  EXPECT_LT(r.hex.fidelity.volume_error, 0.01);
  EXPECT_NE(r.warnings.back().find("automatic constraints tried"), std::string::npos);
}

TEST(AutomaticConstraints, CapsuleIsValidFromTipToTip) {
  const HexmeshPipelineResult r = sweep_automatically(capsule(0.6, 2.4));
  std::cout << r.constraints.description << "\n";
  EXPECT_EQ(r.hex.quality.inverted, 0);
  EXPECT_GE(r.hex.quality.min, 0.3);
  EXPECT_LT(r.hex.fidelity.volume_error, 0.01);
}

}  // namespace
}  // namespace hexsweep
