// The sweep design written back as a config (field/sweep_config_json.h), the
// geodesic selector it uses, and the reuse of the harmonic factorisation
// (field/harmonic_field.h HarmonicCache).
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "field/constraints.h"
#include "field/harmonic_field.h"
#include "field/sweep_config.h"
#include "field/sweep_config_json.h"
#include "mesh/error.h"
#include "shapes/branching.h"
#include "shapes/procedural.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

TetMesh tets(const SurfaceMesh& s, double size) {
  TetrahedralizeConfig tc;
  tc.tet_size = size;
  return tetrahedralize(s, tc);
}

TEST(SweepConfigJson, EverySelectorKindRoundTrips) {
  const std::string text =
      R"({"min": [{"vertices": [3, 1]}, {"ball": {"center": [0.1, 0.2, 0.3], "radius": 0.4}},
                                       {"geodesic": {"center": [1e-17, -2.5, 3.0000000000000004], "radius": 0.125}},
                                       {"face": {"point": [0.5, 0.25, -1], "feature_angle": 30}}],
                               "max": [{"all": [{"halfspace": {"normal": [0, 0, 2], "offset": 3}},
                                                {"nearest": [1, 2, 3]}]}],
                               "slices": 77, "tet_size": 0.05, "repair": true, "trim_regions": false,
                               "bifurcation": "valence5"})";
  const SweepConfig a = parse_sweep_config(nlohmann::json::parse(text), "a.json");
  ASSERT_EQ(a.min[2].kind, Selector::Kind::geodesic);
  const nlohmann::json written = sweep_config_json(a, "round trip");
  const SweepConfig b = parse_sweep_config(written, "b.json");
  // Written again: the same JSON (numbers with round-trip precision).
  EXPECT_EQ(sweep_config_json(b, "round trip"), written);
  EXPECT_EQ(b.slices, 77);
  EXPECT_EQ(b.tet_size, 0.05);
  EXPECT_TRUE(b.repair);
  EXPECT_FALSE(b.trim_regions);
  EXPECT_EQ(b.bifurcation, "valence5");
  ASSERT_EQ(b.min.size(), 4u);
  EXPECT_EQ(b.min[0].vertices, (std::vector<int>{3, 1}));
  EXPECT_EQ(b.min[3].kind, Selector::Kind::face);
  EXPECT_EQ(b.min[3].center, Vec3(0.5, 0.25, -1));
  EXPECT_EQ(b.min[3].feature_angle, 30);
  EXPECT_EQ(b.min[2].center, Vec3(1e-17, -2.5, 3.0000000000000004));
  EXPECT_EQ(b.min[2].radius, 0.125);
  EXPECT_EQ(b.max[0].children[0].normal, Vec3(0, 0, 1));
  EXPECT_EQ(b.max[0].children[0].offset, 1.5);
  EXPECT_EQ(written["description"], "round trip");
}

TEST(SweepConfigJson, GeodesicSelectorIsValidated) {
  EXPECT_THROW(
      parse_sweep_config(nlohmann::json::parse(R"({"min": [{"geodesic": {"center": [0, 0, 0], "radius": 0}}],
                                                            "max": [{"nearest": [1, 1, 1]}]})"),
                         "g.json"),
      ConfigError);
  EXPECT_THROW(
      parse_sweep_config(nlohmann::json::parse(R"({"min": [{"geodesic": {"centre": [0, 0, 0], "radius": 1}}],
                                                            "max": [{"nearest": [1, 1, 1]}]})"),
                         "g.json"),
      ConfigError);
}

TEST(SweepConfigJson, AutomaticRegionsWrittenAsGeodesicSelectorsSelectTheSameVertices) {
  // A U-tube: the diameter ends are on the two legs' end faces.
  const SurfaceMesh s = shapes::u_tube(2.0, 0.8, 3.0, 0.0, 1.0, 16);
  const TetMesh t = tets(s, 0.08);
  for (double radius : {0.02, 0.08}) {
    SweepConfig automatic;
    automatic.automatic_radius = radius;
    const SweepConstraints c = resolve_constraints(automatic, s, t);
    const SweepConfig written = explicit_sweep_config(automatic, c, s, t);
    ASSERT_EQ(written.min.size(), 1u);
    ASSERT_EQ(written.max.size(), 1u);
    EXPECT_EQ(written.min[0].kind, Selector::Kind::geodesic);
    // Through JSON, as sweep.json is read back.
    const SweepConfig read = parse_sweep_config(sweep_config_json(written, ""), "sweep.json");
    const SweepConstraints again = resolve_constraints(read, s, t);
    EXPECT_EQ(again.min_vertices, c.min_vertices);
    EXPECT_EQ(again.max_vertices, c.max_vertices);
    EXPECT_GT(c.min_vertices.size(), 3u);
  }
}

TEST(HarmonicCache, OneFactorisationServesTheSameDirichletSetBitForBit) {
  const SurfaceMesh s = shapes::y_shape(0.15);
  const TetMesh t = tets(s, 0.1);
  // Three tip regions; min on one, max on the others: the same constrained set.
  const std::string tips[3] = {R"({"ball": {"center": [0, 0, -2], "radius": 0.4}})",
                               R"({"ball": {"center": [1.6, 0, 1.85], "radius": 0.4}})",
                               R"({"ball": {"center": [-1.6, 0, 1.85], "radius": 0.4}})"};
  HarmonicCache cache;
  for (int k = 0; k < 3; ++k) {
    std::string max;
    for (int j = 0; j < 3; ++j)
      if (j != k) max += (max.empty() ? "" : ", ") + tips[j];
    const SweepConfig cfg = parse_sweep_config(
        nlohmann::json::parse("{\"min\": [" + tips[k] + "], \"max\": [" + max + "]}"), "t.json");
    const SweepConstraints c = resolve_constraints(cfg, s, t);
    const SweepField cached =
        solve_harmonic(t, c.min_vertices, c.max_vertices, SparseSolver::cholmod_supernodal, &cache);
    const SweepField fresh = solve_harmonic(t, c.min_vertices, c.max_vertices);
    EXPECT_TRUE(cached.u == fresh.u) << "design " << k;
    EXPECT_EQ(cached.edges, fresh.edges);
    EXPECT_LT(cached.residual, 1e-8);
  }
  EXPECT_EQ(cache.factorisations, 1);
  EXPECT_EQ(cache.reused, 2);
  // Another constrained set: factorised again.
  const SweepConfig other = parse_sweep_config(
      nlohmann::json::parse("{\"min\": [" + tips[0] + "], \"max\": [" + tips[1] + "]}"), "o.json");
  const SweepConstraints c = resolve_constraints(other, s, t);
  solve_harmonic(t, c.min_vertices, c.max_vertices, SparseSolver::cholmod_supernodal, &cache);
  EXPECT_EQ(cache.factorisations, 2);
}

TEST(SweepConfigJson, CutsRoundTripWithOrWithoutMinAndMax) {
  for (const char* text :
       {R"({"cuts": [{"point": [1, 0, 0], "normal": [0, 3, 0], "radius": 1.5}]})",
        R"({"min": [{"vertices": [0]}], "cuts": [{"point": [0, 0, 0.5], "normal": [1, 1, 0], "radius": 2}]})"}) {
    const SweepConfig a = parse_sweep_config(nlohmann::json::parse(text), "a.json");
    const nlohmann::json written = sweep_config_json(a, "");
    const SweepConfig b = parse_sweep_config(written, "b.json");
    ASSERT_EQ(b.cuts.size(), 1u) << written.dump();
    EXPECT_LT((b.cuts[0].point - a.cuts[0].point).norm(), 1e-15);
    EXPECT_LT((b.cuts[0].normal - a.cuts[0].normal).norm(), 1e-15);
    EXPECT_EQ(b.cuts[0].radius, a.cuts[0].radius);
    EXPECT_EQ(b.min.size(), a.min.size());
    EXPECT_EQ(b.max.size(), a.max.size());
  }
}

}  // namespace

namespace {

// Every shipped example parses (docs/config.md), so examples/README's commands
// never stop at the config; and what it says of its cuts is what was read.
TEST(SweepConfigJson, EveryExampleConfigParses) {
  const std::filesystem::path dir = std::filesystem::path(HEXSWEEP_TEST_DATA_DIR) / ".." / ".." / "examples";
  int read = 0, with_cuts = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    SweepConfig c;
    ASSERT_NO_THROW(c = read_sweep_config(entry.path().string()));
    ++read;
    with_cuts += !c.cuts.empty();
    for (const Cut& cut : c.cuts) {
      EXPECT_GT(cut.radius, 0);
      EXPECT_NEAR(cut.normal.norm(), 1.0, 1e-12);
    }
  }
  EXPECT_GE(read, 10);
  EXPECT_GE(with_cuts, 4);  // torus, kitten, eight, 3holes
}

}  // namespace
