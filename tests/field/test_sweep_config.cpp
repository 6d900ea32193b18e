// Every bad config gives one clear ConfigError naming the file and the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "field/constraints.h"
#include "field/sweep_config.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

std::string parse_error(const std::string& text) {
  try {
    parse_sweep_config(nlohmann::json::parse(text), "bad.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SweepConfig, ParsesAllSelectors) {
  const SweepConfig c = parse_sweep_config(nlohmann::json::parse(R"({
    "min": [{"vertices": [0, 5]}, {"ball": {"center": [0, 0, 0], "radius": 0.5}}],
    "max": [{"all": [{"halfspace": {"normal": [0, 0, -2], "offset": -6}}, {"nearest": [1, 2, 3]}]}],
    "slices": 42, "allow_holes": true, "description": "x"})"), "ok.json");
  ASSERT_EQ(c.min.size(), 2u);
  EXPECT_EQ(c.min[0].vertices, (std::vector<int>{0, 5}));
  EXPECT_EQ(c.min[1].kind, Selector::Kind::ball);
  ASSERT_EQ(c.max[0].children.size(), 2u);
  EXPECT_NEAR(c.max[0].children[0].normal.z(), -1.0, 1e-15);
  EXPECT_NEAR(c.max[0].children[0].offset, -3.0, 1e-15);
  EXPECT_EQ(c.max[0].children[1].where, "max[0].all[1]");
  EXPECT_EQ(c.slices, 42);
  EXPECT_TRUE(c.allow_holes);
  EXPECT_TRUE(c.trim_regions);  // the default
  EXPECT_FALSE(parse_sweep_config(nlohmann::json::parse(R"({"trim_regions": false})"), "x").trim_regions);
  EXPECT_EQ(c.bifurcation, "");  // the default: not chosen (basic, valence5 where it ranks higher)
  EXPECT_EQ(parse_sweep_config(nlohmann::json::parse(R"({"bifurcation": "valence5"})"), "x").bifurcation, "valence5");
  EXPECT_FALSE(c.automatic());
  EXPECT_TRUE(parse_sweep_config(nlohmann::json::parse("{}"), "x").automatic());
}

TEST(SweepConfig, SyntaxErrorsAreClear) {
  struct Case {
    const char* json;
    const char* expect;
  } cases[] = {
      {R"({"min": [{"vertices": [1]}], "max": [{"vertices": [2]}], "slice": 3})", "unknown key \"slice\""},
      {R"({"min": [{"vertices": [1]}]})", "\"max\" is missing"},
      {R"({"min": [{"vertices": [1.5]}], "max": [{"vertices": [2]}]})", "min[0].vertices[0]: expected an integer"},
      {R"({"min": [{"vertices": [-1]}], "max": [{"vertices": [2]}]})", "out of range"},
      {R"({"min": [{"ball": {"center": [0, 0], "radius": 1}}], "max": [{"vertices": [2]}]})",
       "min[0].ball.center: expected an array of 3 numbers"},
      {R"({"min": [{"ball": {"center": [0, 0, 0], "radius": -1}}], "max": [{"vertices": [2]}]})",
       "radius must be positive"},
      {R"({"min": [{"ball": {"center": [0, 0, 0], "radius": 1, "r": 2}}], "max": [{"vertices": [2]}]})",
       "unknown key \"r\""},
      {R"({"min": [{"halfspace": {"normal": [0, 0, 0], "offset": 1}}], "max": [{"vertices": [2]}]})",
       "normal must not be zero"},
      {R"({"min": [{"nearest": [0, "a", 0]}], "max": [{"vertices": [2]}]})", "min[0].nearest[1]: expected a number"},
      {R"({"min": [{"cube": 1}], "max": [{"vertices": [2]}]})", "unknown key \"cube\""},
      {R"({"min": [{"vertices": [1], "nearest": [0, 0, 0]}], "max": [{"vertices": [2]}]})", "exactly one key"},
      {R"({"min": [], "max": [{"vertices": [2]}]})", "min: expected a non-empty array"},
      {R"({"min": [{"all": []}], "max": [{"vertices": [2]}]})", "min[0].all: expected a non-empty array"},
      {R"({"slices": 0})", "slices: must be between 1 and 100000"},
      {R"({"slices": "many"})", "slices: expected an integer"},
      {R"({"allow_holes": 1})", "allow_holes: expected true or false"},
      {R"({"trim_regions": "yes"})", "trim_regions: expected true or false"},
      {R"({"bifurcation": "valence6"})", "bifurcation: expected \"basic\" or \"valence5\""},
      {R"({"bifurcation": 5})", "bifurcation: expected \"basic\" or \"valence5\""},
      {R"([1, 2])", "must be a JSON object"},
  };
  for (const Case& c : cases) {
    const std::string msg = parse_error(c.json);
    EXPECT_NE(msg.find("bad.json: "), std::string::npos) << c.json << " -> " << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.json << " -> \"" << msg << "\"";
  }
}

TEST(SweepConfig, NonFiniteNumbersAreRejected) {
  // JSON text cannot spell NaN; a json value built in code (or by another tool) can.
  nlohmann::json j = nlohmann::json::parse(R"({"min": [{"nearest": [0, 0, 0]}], "max": [{"vertices": [2]}]})");
  j["min"][0]["nearest"][1] = std::nan("");
  try {
    parse_sweep_config(j, "bad.json");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: min[0].nearest[1]: the number is not finite"), std::string::npos)
        << e.what();
  }
}

TEST(SweepConfig, FileErrorsNameTheFile) {
  const std::string path = ::testing::TempDir() + "/hexsweep_bad_config.json";
  {
    std::ofstream out(path);
    out << "{\"min\": [ {\"vertices\": [1]} ";
  }
  try {
    read_sweep_config(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": invalid JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_sweep_config(path + ".missing"), ConfigError);
  {
    std::ofstream out(path);
    out << R"({"slices": 1e400})";  // overflows double: the JSON reader rejects it
  }
  EXPECT_THROW(read_sweep_config(path), ConfigError);
}

TEST(SweepConfig, MeshDependentErrorsAreClear) {
  const SurfaceMesh s = shapes::cylinder(1.0, 4.0, 12);
  TetrahedralizeConfig tc;
  tc.tet_size = 0.15;
  const TetMesh tet = tetrahedralize(s, tc);
  auto resolve_error = [&](const std::string& text) -> std::string {
    try {
      resolve_constraints(parse_sweep_config(nlohmann::json::parse(text), "bad.json"), s, tet);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(resolve_error(R"({"min": [{"ball": {"center": [9, 9, 9], "radius": 0.1}}], "max": [{"vertices": [2]}]})")
                .find("bad.json: min[0]: the selection catches no vertex"),
            std::string::npos);
  EXPECT_NE(resolve_error(R"({"min": [{"vertices": [100000]}], "max": [{"vertices": [2]}]})")
                .find("min[0]: vertex index 100000 is out of range (the input has"),
            std::string::npos);
  // Untrimmed: trim_regions would cut both deep halfspace regions back to
  // their end caps, and they would no longer overlap.
  EXPECT_NE(resolve_error(R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": 2.5}}],
                              "max": [{"halfspace": {"normal": [0, 0, -1], "offset": -1.5}}],
                              "trim_regions": false})")
                .find("min and max overlap"),
            std::string::npos);
  // Intersection of two disjoint regions is empty.
  EXPECT_NE(resolve_error(R"({"min": [{"all": [{"halfspace": {"normal": [0, 0, 1], "offset": 0.1}},
                                               {"halfspace": {"normal": [0, 0, -1], "offset": -3.9}}]}],
                              "max": [{"vertices": [2]}]})")
                .find("catches no vertex"),
            std::string::npos);
  // Two disjoint cylinders, constraints only on the first.
  SurfaceMesh two = s;
  two.V.conservativeResize(2 * s.V.rows(), 3);
  two.F.conservativeResize(2 * s.F.rows(), 3);
  two.V.bottomRows(s.V.rows()) = s.V.rowwise() + Eigen::RowVector3d(5, 0, 0);
  two.F.bottomRows(s.F.rows()) = s.F.array() + int(s.V.rows());
  const TetMesh tet2 = tetrahedralize(two, tc);
  try {
    resolve_constraints(parse_sweep_config(nlohmann::json::parse(
                                               R"({"min": [{"nearest": [0, 0, 0]}], "max": [{"nearest": [0, 0, 4]}]})"),
                                           "bad.json"),
                        two, tet2);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("has no min constraint"), std::string::npos) << e.what();
  }
  // The automatic default handles each component separately.
  const SweepConstraints c = resolve_constraints(SweepConfig{}, two, tet2);
  EXPECT_EQ(c.diameter_ends.size(), 4u);
}
