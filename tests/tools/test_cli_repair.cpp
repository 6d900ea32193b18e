// `--repair` end to end: off by default (today's exit-2 message), on through
// the flag or the config key, the repair line on stderr and in report.json,
// --repaired-surface written and valid, and --repaired-surface alone refused.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli_sandbox.h"
#include "io/read_surface.h"
#include "shapes/procedural.h"
#include "validate/validate_surface.h"

using namespace hexsweep;
namespace fs = std::filesystem;

namespace {

// A cylinder with face 0 twice: 3 non-manifold edges, like the paper's
// fertility input.
SurfaceMesh duplicated_face() {
  SurfaceMesh m = shapes::cylinder(1.0, 2.0, 24);
  m.F.conservativeResize(m.F.rows() + 1, 3);
  m.F.row(m.F.rows() - 1) = m.F.row(0);
  return m;
}

const char* kConfig = R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": 0.01}}],
 "max": [{"halfspace": {"normal": [0, 0, -1], "offset": -1.99}}], "slices": 40, "repair": true})";

}  // namespace

TEST(CliRepair, OffByDefaultTheInputIsRefusedAsBefore) {
  test::CliSandbox box("repair_off");
  box.surface("dup.off", duplicated_face());
  const test::CliResult r = box.run("run dup.off -o out");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("dup.off: 3 non-manifold edges"), std::string::npos) << r.err;
  // Only the failure report (test_cli_failure_report.cpp): no repair was asked.
  const nlohmann::json rep = nlohmann::json::parse(test::slurp(box.dir / "out" / "report.json"));
  EXPECT_EQ(rep["error"]["code"], 2);
  EXPECT_TRUE(rep["input"].is_null());
  EXPECT_FALSE(fs::exists(box.dir / "out" / "hex.vtu"));
  const test::CliResult alone = box.run("run dup.off --repaired-surface r.off -o out");
  EXPECT_EQ(alone.code, 3) << alone.err;
  EXPECT_NE(alone.err.find("--repaired-surface needs --repair"), std::string::npos) << alone.err;
  EXPECT_EQ(box.run("run dup.off --repair --repaired-surface r.stl -o out").code, 1);
}

TEST(CliRepair, ConfigKeyRepairsWritesTheSurfaceAndReportsIt) {
  test::CliSandbox box("repair_on");
  box.surface("dup.off", duplicated_face());
  box.write("cfg.json", kConfig);
  const test::CliResult r = box.run("run dup.off -c cfg.json --repaired-surface r.off -o out");
  ASSERT_TRUE(r.code == 0 || r.code == 5) << r.err;
  EXPECT_NE(r.err.find("warning: dup.off: repaired: 1 duplicate face removed"), std::string::npos) << r.err;
  const SurfaceMesh repaired = read_surface(box.path("r.off"));
  EXPECT_EQ(repaired.F.rows(), duplicated_face().F.rows() - 1);
  EXPECT_NO_THROW(validate_surface(repaired, "r.off"));
  const std::string report = test::slurp(box.dir / "out" / "report.json");
  EXPECT_NE(report.find("repaired: 1 duplicate face removed"), std::string::npos);
  // The same as structured fields: every kind counted, the one change made.
  const nlohmann::json j = nlohmann::json::parse(report);
  const nlohmann::json& repairs = j["input"]["repairs"];
  ASSERT_TRUE(repairs.is_object()) << j["input"].dump();
  EXPECT_EQ(repairs["duplicate_faces"], 1);
  EXPECT_EQ(repairs["merged_vertices"], 0);
  EXPECT_EQ(repairs["filled_holes"], 0);
  EXPECT_EQ(repairs["total"], 1);
  EXPECT_EQ(repairs["self_intersections_removed"], false);
  EXPECT_EQ(j["input"]["faces"], repaired.F.rows());
  EXPECT_EQ(j["tet"]["mesher"], "TetGen");
  EXPECT_TRUE(j["error"].is_null());
  // And on the page, checked against the embedded JSON by its script.
  const std::string page = test::slurp(box.dir / "out" / "report.html");
  EXPECT_NE(page.find("repairs (--repair)"), std::string::npos);
  EXPECT_NE(page.find("data-key=\"input.repairs.duplicate_faces\""), std::string::npos);
  EXPECT_NE(page.find("tets made by"), std::string::npos);
}

TEST(CliRepair, FieldCommandTakesTheFlag) {
  test::CliSandbox box("repair_field");
  box.surface("dup.off", duplicated_face());
  EXPECT_EQ(box.run("field dup.off -o f.vtu").code, 2);
  const test::CliResult r = box.run("field dup.off --repair -o f.vtu");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("repaired: 1 duplicate face removed"), std::string::npos) << r.err;
}
