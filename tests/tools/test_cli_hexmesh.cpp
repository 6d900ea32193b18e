// `hexsweep hexmesh` as a user runs it: the built-in example at default and
// chosen sizes and end styles, every written mesh re-read and re-checked with
// the library, and the usage errors.
#include <gtest/gtest.h>

#include "cli_sandbox.h"
#include "io/volume_mesh_io.h"
#include "quality/compute_base_complex.h"
#include "quality/scaled_jacobian.h"

namespace hexsweep {
namespace {

namespace fs = std::filesystem;

struct Written {
  HexMesh mesh;
  QualitySummary quality;
  size_t blocks = 0;
};

Written reread(const fs::path& p) {
  Written w;
  w.mesh = read_hex_mesh(p.string());
  w.quality = summarize_quality(scaled_jacobians(w.mesh));
  w.blocks = compute_base_complex(w.mesh).blocks.size();
  return w;
}

TEST(CliHexmesh, BuiltInExampleAtTwoElementSizesAndBothEndStyles) {
  test::CliSandbox box("hexmesh_builtin");
  const test::CliResult fine = box.run("hexmesh --slices 100 --element-size 0.2 -o fine.vtu");
  ASSERT_EQ(fine.code, 0) << fine.err;
  EXPECT_TRUE(fs::exists(box.dir / "base_complex.vtp"));
  const std::string vtu = test::slurp(box.dir / "fine.vtu");
  for (const char* array : {"scaled_jacobian", "block", "layout_patch", "layer"})
    EXPECT_NE(vtu.find(array), std::string::npos) << array;
  const Written f = reread(box.dir / "fine.vtu");
  EXPECT_EQ(f.quality.inverted, 0);
  EXPECT_EQ(f.blocks, 5u);  // flat leg ends: plain caps

  // Twice the element size: about an eighth of the hexes.
  const test::CliResult coarse = box.run("hexmesh --slices 100 --element-size 0.4 -o coarse.mesh");
  ASSERT_EQ(coarse.code, 0) << coarse.err;
  const Written c = reread(box.dir / "coarse.mesh");
  EXPECT_EQ(c.quality.inverted, 0);
  const double ratio = double(f.mesh.H.rows()) / double(c.mesh.H.rows());
  EXPECT_GT(ratio, 4.0);
  EXPECT_LT(ratio, 16.0);

  // Padded ends on request: an end block at each end, 7 blocks, still valid.
  const test::CliResult padded = box.run("hexmesh --slices 100 --element-size 0.4 --ends padded -o padded.vtu");
  ASSERT_EQ(padded.code, 0) << padded.err;
  const Written p = reread(box.dir / "padded.vtu");
  EXPECT_EQ(p.quality.inverted, 0);
  EXPECT_EQ(p.blocks, 7u);
}

TEST(CliHexmesh, UsageErrorsNameTheOption) {
  test::CliSandbox box("hexmesh_usage");
  for (const char* args : {"hexmesh --ends round -o a.vtu", "hexmesh --element-size 0 -o a.vtu",
                           "hexmesh --element-size -1 -o a.vtu", "hexmesh -o a.stl"}) {
    const test::CliResult r = box.run(args);
    EXPECT_EQ(r.code, 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(box.dir / "a.vtu")) << args;
  }
  const test::CliResult r = box.run("hexmesh --ends round -o a.vtu");
  EXPECT_NE(r.err.find("--ends"), std::string::npos) << r.err;
  // Numbers out of range: the option, the value and the rule, in one short
  // line (not the 300-digit range of a double).
  for (const auto& [args, says] : std::vector<std::pair<const char*, const char*>>{
           {"hexmesh --element-size -1 -o a.vtu", "--element-size: -1: must be greater than 0"},
           {"hexmesh --element-size abc -o a.vtu", "--element-size: abc: not a number"},
           {"run --search-width -1 -o out", "--search-width: -1: must be 0 or more"},
           {"run --search-after-valid -2 -o out", "--search-after-valid: Value -2 not in range"},
           {"run --time-limit -5 -o out", "--time-limit: -5: must be 0 or more"},
           {"--threads -2 run -o out", "--threads: -2: must be 0 or more"}}) {
    const test::CliResult bad = box.run(args);
    EXPECT_EQ(bad.code, 1) << args << ": " << bad.err;
    EXPECT_NE(bad.err.find(says), std::string::npos) << args << ": " << bad.err;
    EXPECT_LT(bad.err.size(), 200u) << args << ": " << bad.err;
    EXPECT_FALSE(fs::exists(box.dir / "out")) << args;
  }
}

TEST(CliHexmesh, MissingOutputFolderFailsBeforeAnyWork) {
  // Exit 6 naming the folder, before the tet mesh is even made: the message
  // would otherwise come after the whole run. tetmesh checks the same.
  test::CliSandbox box("hexmesh_folder");
  for (const char* args : {"hexmesh -o no_such_folder/hex.vtu", "tetmesh -o no_such_folder/tets.vtu"}) {
    const test::CliResult r = box.run(args);
    EXPECT_EQ(r.code, 6) << args << ": " << r.err;
    EXPECT_NE(r.err.find("no_such_folder does not exist"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("tetrahedralize"), std::string::npos) << "work started: " << r.err;
    EXPECT_FALSE(fs::exists(box.dir / "no_such_folder"));
  }
}

}  // namespace
}  // namespace hexsweep
