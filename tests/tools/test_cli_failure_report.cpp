// `hexsweep run` that stops with exit 2, 3 or 4 writes a failure report
// (docs/report-schema.md, "error"): report.json and report.html with what was
// computed before and the error, moved into the output folder atomically;
// every other file there (an earlier run's) stays.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_sandbox.h"
#include "shapes/procedural.h"

using namespace hexsweep;
namespace fs = std::filesystem;

namespace {

nlohmann::json report(const test::CliSandbox& box, const std::string& out) {
  return nlohmann::json::parse(test::slurp(box.dir / out / "report.json"));
}

// Only the two report files were added, no staging folder was left.
void expect_only_reports(const test::CliSandbox& box, const std::string& out, const std::string& earlier) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(box.dir / out)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::vector<std::string> want = {"report.html", "report.json"};
  if (!earlier.empty()) want.insert(want.begin(), earlier);
  EXPECT_EQ(names, want);
  for (const auto& e : fs::directory_iterator(box.dir))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
}

}  // namespace

TEST(CliFailureReport, BrokenInputGivesTheErrorAndNothingElse) {
  test::CliSandbox box("fail_input");
  // Header announces 4 faces, the file ends after 1.
  box.write("cut.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n");
  fs::create_directories(box.dir / "out");
  box.write("out/hex.mesh", "earlier");
  const test::CliResult r = box.run("run cut.off -o out");
  ASSERT_EQ(r.code, 2) << r.err;
  const nlohmann::json j = report(box, "out");
  EXPECT_EQ(j["schema"], "hexsweep-report");
  EXPECT_EQ(j["error"]["code"], 2);
  EXPECT_EQ(j["error"]["name"], "bad_input");
  EXPECT_EQ(j["error"]["stage"], "read");
  const std::string message = j["error"]["message"];
  EXPECT_NE(message.find("cut.off: truncated"), std::string::npos) << message;
  EXPECT_NE(r.err.find("hexsweep: " + message), std::string::npos) << r.err;  // the line on stderr
  for (const char* key : {"input", "tet", "slices", "hex", "base_complex", "patches"})
    EXPECT_TRUE(j[key].is_null()) << key;  // nothing was computed
  EXPECT_EQ(j["output_files"], nlohmann::json({"report.json", "report.html"}));
  EXPECT_GE(j["timings_s"]["total"].get<double>(), 0.0);
  EXPECT_EQ(test::slurp(box.dir / "out" / "hex.mesh"), "earlier");
  expect_only_reports(box, "out", "hex.mesh");
  EXPECT_NE(test::slurp(box.dir / "out" / "report.html").find("id=\"run-error\""), std::string::npos);
}

TEST(CliFailureReport, ConfigErrorAfterTheTetsKeepsInputAndTetFigures) {
  test::CliSandbox box("fail_config");
  box.surface("cyl.off", shapes::cylinder(1.0, 2.0, 24));
  // Valid JSON, but the max selector catches no vertex of this mesh: found
  // when the constraints are resolved on the tet mesh (field stage).
  box.write("far.json", R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": 0.01}}],
    "max": [{"ball": {"center": [50, 50, 50], "radius": 0.1}}], "slices": 40})");
  const test::CliResult r = box.run("run cyl.off -c far.json --tet-size 0.08 -o out");
  ASSERT_EQ(r.code, 3) << r.err;
  const nlohmann::json j = report(box, "out");
  EXPECT_EQ(j["error"]["code"], 3);
  EXPECT_EQ(j["error"]["name"], "bad_config");
  EXPECT_EQ(j["error"]["stage"], "field");
  EXPECT_NE(j["error"]["message"].get<std::string>().find("catches no vertex"), std::string::npos)
      << j["error"];
  // What was computed before the failure is there, measured.
  EXPECT_EQ(j["input"]["file"], "cyl.off");
  EXPECT_EQ(j["input"]["faces"], shapes::cylinder(1.0, 2.0, 24).F.rows());
  EXPECT_TRUE(j["input"]["repairs"].is_null());  // no repair asked
  EXPECT_GT(j["tet"]["tets"].get<long long>(), 0);
  EXPECT_EQ(j["tet"]["mesher"], "TetGen");
  EXPECT_TRUE(j["hex"].is_null());
  std::vector<std::string> stages;
  for (const auto& s : j["stage_resources"]) stages.push_back(s["stage"]);
  EXPECT_EQ(stages, (std::vector<std::string>{"read", "validate", "tetrahedralize", "field"}));
  expect_only_reports(box, "out", "");
}

TEST(CliFailureReport, ConfigSyntaxErrorAndTopologyError) {
  test::CliSandbox box("fail_syntax");
  box.surface("torus.off", shapes::torus(3.0, 1.0, 16));
  box.write("typo.json", R"({"min": [], "slicez": 40})");
  test::CliResult r = box.run("run torus.off -c typo.json -o out --quiet");
  ASSERT_EQ(r.code, 3) << r.err;
  nlohmann::json j = report(box, "out");
  EXPECT_EQ(j["error"]["stage"], "config");
  EXPECT_TRUE(j["input"].is_null());
  // A torus swept bottom to top has annular slices: exit 4, the report
  // replaces the previous failure report.
  box.write("flat.json", R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": -0.9}}],)"
                         R"( "max": [{"halfspace": {"normal": [0, 0, -1], "offset": -0.9}}], "slices": 40})");
  r = box.run("run torus.off -c flat.json -o out --quiet");
  ASSERT_EQ(r.code, 4) << r.err;
  j = report(box, "out");
  EXPECT_EQ(j["error"]["name"], "unsupported_topology");
  EXPECT_EQ(j["error"]["stage"], "slices");
  EXPECT_EQ(j["input"]["genus"], 1);
  EXPECT_GT(j["tet"]["vertices"].get<long long>(), 0);
  expect_only_reports(box, "out", "");
}

// --time-limit reached before any hex mesh existed: exit 8, one line naming
// the stage and what to change, the failure report (error.code 8 and the
// time_limit section), no staging folder, no other output; quickly.
TEST(CliFailureReport, TimeLimitBeforeAnyHexMesh) {
  test::CliSandbox box("fail_time");
  box.surface("cyl.off", shapes::cylinder(1.0, 2.0, 24));
  const auto t0 = std::chrono::steady_clock::now();
  const test::CliResult r = box.run("run cyl.off --time-limit 0.001 -o out");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  ASSERT_EQ(r.code, 8) << r.err;
  // The stages up to the hex mesh have three quarters of the limit.
  const std::string line = "hexsweep: time limit reached in stage ";
  const size_t at = r.err.find(line);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n', at), r.err.size() - 1) << "one line, the last: " << r.err;
  EXPECT_NE(r.err.find("before a hex mesh existed (the stages up to the hex mesh had 0.000"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(" s of the 0.001 s limit)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("raise --time-limit (\"time_limit\" in the config)"), std::string::npos) << r.err;
  const nlohmann::json j = report(box, "out");
  EXPECT_EQ(j["error"]["code"], 8);
  EXPECT_EQ(j["error"]["name"], "time_limit");
  EXPECT_EQ(j["error"]["stage"], "validate");  // the stage the message names
  EXPECT_NE(r.err.find("reached in stage validate"), std::string::npos) << r.err;
  EXPECT_EQ(j["time_limit"]["seconds"], 0.001);
  EXPECT_EQ(j["time_limit"]["reached"], true);
  EXPECT_TRUE(j["hex"].is_null());
  expect_only_reports(box, "out", "");
}

// The limit from the config, and its parsing errors (exit 3 for the config,
// exit 1 for the command line).
TEST(CliFailureReport, TimeLimitFromTheConfigAndBadValues) {
  test::CliSandbox box("fail_time_config");
  box.surface("cyl.off", shapes::cylinder(1.0, 2.0, 24));
  box.write("quick.json", R"({"time_limit": 0.001})");
  test::CliResult r = box.run("run cyl.off -c quick.json -o out --quiet");
  EXPECT_EQ(r.code, 8) << r.err;
  EXPECT_NE(r.err.find("of the 0.001 s limit)"), std::string::npos) << r.err;
  box.write("negative.json", R"({"time_limit": -1})");
  r = box.run("run cyl.off -c negative.json -o out2 --quiet");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("time_limit: must be a number of seconds >= 0"), std::string::npos) << r.err;
  box.write("text.json", R"({"time_limit": "soon"})");
  r = box.run("run cyl.off -c text.json -o out2 --quiet");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("time_limit"), std::string::npos) << r.err;
  r = box.run("run cyl.off --time-limit -5 -o out3 --quiet");
  EXPECT_EQ(r.code, 1) << r.err;
  r = box.run("run cyl.off --time-limit soon -o out3 --quiet");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_FALSE(fs::exists(box.dir / "out3"));
}
