// `hexsweep check` end to end on hex meshes written in each readable format:
// the report (text and JSON) and the documented exit codes.
#include <gtest/gtest.h>
#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli_sandbox.h"
#include "io/volume_mesh_io.h"
#include "quality/hex_test_meshes.h"

using namespace hexsweep;

namespace {

using test::CliResult;
using test::slurp;
using Sandbox = test::CliSandbox;

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(CliCheck, OGridInVtuAndMeshGivesFiveBlocks) {
  Sandbox box("ogrid");
  const HexMesh m = test::ogrid_cylinder(4, 2, 3);
  for (const std::string ext : {".vtu", ".mesh"}) {
    const std::string file = box.path("ogrid" + ext), json = box.path("report" + ext + ".json");
    write_hex_mesh(file, m);
    const CliResult r = box.run("check '" + file + "' --json '" + json + "'");
    EXPECT_EQ(r.code, 0) << ext << "\n" << r.out << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_NE(r.out.find("base complex: 5 blocks"), std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(j["hexes"], m.H.rows());
    EXPECT_EQ(j["base_complex"]["blocks"], 5);
    EXPECT_EQ(j["base_complex"]["interior_singular_edges"]["curves"], 4);
    EXPECT_EQ(j["base_complex"]["interior_singular_edges"]["by_valence"]["3"], 12);
    EXPECT_EQ(j["scaled_jacobian"]["inverted"], 0);
    EXPECT_GT(j["scaled_jacobian"]["min"].get<double>(), 0.5);
    EXPECT_EQ(j["folded_inside"]["count"], 0);  // an O-grid of a cylinder is valid inside too
    int total = 0;
    for (int c : j["scaled_jacobian"]["histogram"]["counts"]) total += c;
    EXPECT_EQ(total, m.H.rows());
    EXPECT_EQ(j["exit_code"], 0);
  }
}

TEST(CliCheck, InvertedHexGivesQualityExitCodeAndNamesIt) {
  Sandbox box("inverted");
  HexMesh m = test::structured_box(3, 3, 3);
  // Push the top-right-back corner of hex 13 (the centre one) through its bottom face.
  const int h = 13;
  m.V.row(m.H(h, 6)) = m.V.row(m.H(h, 0)) + Eigen::RowVector3d(0.1, 0.1, -0.2);
  const std::string file = box.path("bad.vtu"), json = box.path("bad.json");
  write_hex_mesh(file, m);
  const CliResult r = box.run("check '" + file + "' --json '" + json + "'");
  EXPECT_EQ(r.code, 5) << r.out << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.out.find(" 13 ("), std::string::npos) << r.out;  // listed among the worst
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_GE(j["scaled_jacobian"]["inverted"].get<int>(), 1);
  EXPECT_LE(j["scaled_jacobian"]["min"].get<double>(), 0.0);
  bool listed = false;
  for (const auto& w : j["scaled_jacobian"]["worst"]) listed = listed || w["hex"] == h;
  EXPECT_TRUE(listed);
  EXPECT_EQ(j["exit_code"], 5);
  EXPECT_EQ(j["base_complex"]["blocks"], 1);  // structure is still reported
}

// The centre hex of a 3 x 3 x 3 box moved to a shape valid at every corner
// that folds inside (tests/optimize: UnfoldsAHexThatIsValidAtItsCorners):
// the scaled Jacobian passes it, the trilinear test names it; the exit code
// stays 0 (no hex is inverted by the Verdict measure).
TEST(CliCheck, NamesAHexFoldedInsideThatTheCornersPass) {
  Sandbox box("folded");
  HexMesh m = test::structured_box(3, 3, 3);
  const Eigen::RowVector3d offset[8] = {
      {0.377, -0.308, 0.45},   {0.231, 0.02, -0.472},  {-0.059, 0.084, -0.458},  {-0.177, -0.083, 0.257},
      {0.413, -0.289, -0.469}, {0.029, -0.215, 0.162}, {-0.036, -0.071, -0.297}, {0.451, -0.306, -0.385}};
  const int h = 13;
  // The offsets are in the hex's own edge frame (an affine map keeps both
  // the corner signs and the fold).
  const Eigen::RowVector3d o = m.V.row(m.H(h, 0)), ex = m.V.row(m.H(h, 1)) - o, ey = m.V.row(m.H(h, 3)) - o,
                           ez = m.V.row(m.H(h, 4)) - o;
  for (int c = 0; c < 8; ++c) m.V.row(m.H(h, c)) += offset[c](0) * ex + offset[c](1) * ey + offset[c](2) * ez;
  const std::string file = box.path("folded.vtu"), json = box.path("folded.json");
  write_hex_mesh(file, m);
  const CliResult r = box.run("check '" + file + "' --json '" + json + "'");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("not proven valid inside (trilinear det J): 1; first: 13"), std::string::npos)
      << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["scaled_jacobian"]["inverted"], 0);
  EXPECT_EQ(j["folded_inside"]["count"], 1);
  EXPECT_EQ(j["folded_inside"]["first"], nlohmann::json::array({13}));
}

TEST(CliCheck, BadInputGivesOneLineAndExitCode2) {
  Sandbox box("badinput");
  CliResult r = box.run("check '" + box.path("missing.vtu") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  // Non-conforming: a third hex on the face between two others.
  HexMesh m = test::structured_box(1, 1, 2);
  HexMesh bad = m;
  bad.H.conservativeResize(3, 8);
  bad.V.conservativeResize(m.V.rows() + 4, 3);
  for (int k = 0; k < 4; ++k) {
    bad.V.row(m.V.rows() + k) = m.V.row(m.H(0, 4 + k)) + Eigen::RowVector3d(0, 0, 0.3) +
                                Eigen::RowVector3d(2.0, 0, 0) * (k == 1 || k == 2);
    bad.H(2, k) = m.H(0, 4 + k);
    bad.H(2, 4 + k) = int(m.V.rows()) + k;
  }
  const std::string file = box.path("nonconforming.vtu");
  write_hex_mesh(file, bad);
  r = box.run("check '" + file + "'");
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("non-conforming"), std::string::npos) << r.err;
}
