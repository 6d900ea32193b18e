// `hexsweep run` end to end as a user meets it: the built-in example without
// arguments delivers every promised file, report.json agrees with independent
// re-checks of the written files, and failing runs leave earlier results alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli_sandbox.h"
#include "geometry/surface_projector.h"
#include "iga_export/multipatch_io.h"
#include "io/read_vtk_xml.h"
#include "io/volume_mesh_io.h"
#include "pipeline/builtin_example.h"
#include "quality/compute_base_complex.h"
#include "quality/scaled_jacobian.h"
#include "shapes/procedural.h"
#include "shapes/robust_shapes.h"
#include "sweep/hex_fidelity.h"

using namespace hexsweep;
namespace fs = std::filesystem;

namespace {
const char* kOutputs[] = {"hex.vtu",     "hex.mesh",           "base_complex.vtp", "patches.xml",
                          "patches.mfem", "patches_geopdes.txt", "patches.vtu",      "patches.h5",
                          "sweep.json",  "report.json", "report.html"};
}

TEST(CliRun, BuiltInExampleDeliversCertifiedPatchesAndAnHonestReport) {
  test::CliSandbox box("run_builtin");
  const test::CliResult r = box.run("run --slices 120");
  ASSERT_EQ(r.code, 0) << r.err;
  // Progress lines go to stderr, the summary to stdout.
  EXPECT_NE(r.err.find("[1/"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("certified"), std::string::npos);
  const fs::path out = box.dir / "hexsweep-out";
  for (const char* f : kOutputs) EXPECT_TRUE(fs::exists(out / f)) << f;
  // No staging folder is left behind.
  for (const auto& e : fs::directory_iterator(box.dir))
    EXPECT_EQ(e.path().filename().string().find(".hexsweep-out.partial"), std::string::npos);

  const nlohmann::json rep = nlohmann::json::parse(test::slurp(out / "report.json"));
  // Re-check the written hex mesh with the library, independently of the run.
  const HexMesh hex = read_hex_mesh((out / "hex.vtu").string());
  ASSERT_EQ(rep["hex"]["elements"].get<long long>(), hex.H.rows());
  const QualitySummary q = summarize_quality(scaled_jacobians(hex));
  EXPECT_EQ(q.inverted, 0);
  EXPECT_NEAR(rep["hex"]["scaled_jacobian"]["min"].get<double>(), q.min, 1e-12);
  EXPECT_NEAR(rep["hex"]["scaled_jacobian"]["mean"].get<double>(), q.mean, 1e-12);
  // No inverted or folded hex after the first optimiser round: no second one.
  EXPECT_EQ(rep["hex"]["optimizer_rounds"].get<int>(), 1);
  const HexMesh medit = read_hex_mesh((out / "hex.mesh").string());
  EXPECT_EQ(medit.H, hex.H);
  EXPECT_LT((medit.V - hex.V).cwiseAbs().maxCoeff(), 1e-12);
  // Fidelity to the input, recomputed from the written mesh: within 1 %.
  const SurfaceMesh input = builtin_example_surface();
  const SurfaceProjector projector(input);
  const HexFidelity fidelity = measure_fidelity(hex, input, projector);
  EXPECT_LT(fidelity.volume_error, 0.01);
  EXPECT_LT(fidelity.input_to_hex, 0.01);
  EXPECT_NEAR(rep["hex"]["fidelity"]["volume_error"].get<double>(), fidelity.volume_error, 1e-9);
  EXPECT_NEAR(rep["hex"]["fidelity"]["input_to_hex"].get<double>(), fidelity.input_to_hex, 1e-9);
  // The U-tube's legs end in flat disks (a crease at the rim): plain caps.
  ASSERT_EQ(rep["hex"]["ends"].size(), 2u);
  for (const auto& end : rep["hex"]["ends"]) {
    EXPECT_EQ(end["style"].get<std::string>(), "cap");
    EXPECT_LT(end["rim_angle_deg"].get<double>(), 150.0);
  }
  // A bifurcation-free sweep: the five-patch structure, one patch per block.
  const BaseComplex bc = compute_base_complex(hex);
  EXPECT_EQ(bc.blocks.size(), 5u);
  EXPECT_EQ(rep["base_complex"]["components"].get<int>(), 5);
  EXPECT_EQ(rep["patches"]["count"].get<int>(), 5);
  EXPECT_TRUE(rep["patches"]["jacobian"]["certified_positive"].get<bool>());
  EXPECT_LT(rep["patches"]["surface_deviation"]["max_rel"].get<double>(), 0.005);
  // The report records what was run and what was delivered.
  EXPECT_EQ(rep["command_line"].size(), 4u);
  const Multipatch delivered = read_multipatch((out / "patches.h5").string());
  for (size_t p = 0; p < delivered.patches.size(); ++p)
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(rep["patches"]["per_patch"][p]["degree"][size_t(d)].get<int>(),
                delivered.patches[p].basis[size_t(d)].degree);
  // Every IGA file holds the same five patches.
  const Multipatch h5 = read_multipatch((out / "patches.h5").string());
  for (const char* f : {"patches.xml", "patches.mfem", "patches_geopdes.txt"}) {
    const Multipatch m = read_multipatch((out / f).string());
    ASSERT_EQ(m.patches.size(), h5.patches.size()) << f;
    for (size_t p = 0; p < m.patches.size(); ++p)
      EXPECT_LT((m.patches[p].control_points - h5.patches[p].control_points).cwiseAbs().maxCoeff(), 1e-12) << f;
  }
  // `hexsweep check` re-certifies the exported patches.
  const test::CliResult check = box.run("check hexsweep-out/patches.h5");
  EXPECT_EQ(check.code, 0) << check.err << check.out;
}

TEST(CliRun, FailedRunKeepsEarlierResults) {
  test::CliSandbox box("run_fail");
  fs::create_directories(box.dir / "hexsweep-out");
  box.write("hexsweep-out/hex.mesh", "earlier");
  // Missing input: bad input, one line naming the file.
  test::CliResult r = box.run("run missing.off");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing.off"), std::string::npos);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // A torus swept bottom to top has annular slices: unsupported topology.
  box.surface("torus.off", shapes::torus(3.0, 1.0, 16));
  box.write("flat.json",
            R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": -0.9}}],)"
            R"( "max": [{"halfspace": {"normal": [0, 0, -1], "offset": -0.9}}], "slices": 40})");
  r = box.run("run torus.off -c flat.json --quiet");
  EXPECT_EQ(r.code, 4) << r.err;
  // The earlier files stay; report.json now describes the failed run
  // (tests/tools/test_cli_failure_report.cpp).
  EXPECT_EQ(test::slurp(box.dir / "hexsweep-out" / "hex.mesh"), "earlier");
  EXPECT_NE(test::slurp(box.dir / "hexsweep-out" / "report.json").find("\"unsupported_topology\""), std::string::npos);
  EXPECT_FALSE(fs::exists(box.dir / "hexsweep-out" / "hex.vtu"));
  // Bad config value: exit 3.
  r = box.run("run --resolution 3,x,1 --quiet");
  EXPECT_EQ(r.code, 3) << r.err;
  // Unknown end style: a usage error naming the choices.
  r = box.run("run --ends round --quiet");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("padded"), std::string::npos) << r.err;
}

TEST(CliRun, AWriterThatFailsLeavesTheFolderAsItWas) {
  // The files are written concurrently (and the report's pictures beside
  // them): with a file-size limit the larger files fail (EFBIG; SIGXFSZ
  // ignored) while the small ones are written. Exit 6, one line naming a
  // file, and the output folder holds only what it held before.
  test::CliSandbox box("run_writer_fails");
  fs::create_directories(box.dir / "out");
  box.write("out/hex.mesh", "earlier");
  const std::string cmd = "cd '" + box.dir.string() + "' && bash -c \"trap '' XFSZ; ulimit -f 1000; exec '" +
                          std::string(HEXSWEEP_BINARY) + "' --quiet run -o out\" > stdout 2> stderr";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  const std::string err = test::slurp(box.dir / "stderr");
  EXPECT_EQ(WEXITSTATUS(status), 6) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("write failed"), std::string::npos) << err;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(box.dir / "out")) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"hex.mesh"});
  EXPECT_EQ(test::slurp(box.dir / "out" / "hex.mesh"), "earlier");
  for (const auto& e : fs::directory_iterator(box.dir))  // no staging folder left behind
    EXPECT_EQ(e.path().filename().string().find(".out.partial"), std::string::npos) << e.path();
}

TEST(CliRun, CoarseMeshThatMissesTheShapeIsAQualityFailure) {
  // 2 x 2 cells across the U-tube's round section: a square of hexes inside a
  // circle loses about a sixth of the volume. Valid hexes, certified patches,
  // but not the shape: exit 5, files written, the message says why.
  test::CliSandbox box("run_coarse");
  const test::CliResult r = box.run("run --slices 80 --resolution 2,2,8 --quiet");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("misses part of the shape"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const fs::path out = box.dir / "hexsweep-out";
  const nlohmann::json rep = nlohmann::json::parse(test::slurp(out / "report.json"));
  const HexMesh hex = read_hex_mesh((out / "hex.vtu").string());
  EXPECT_EQ(summarize_quality(scaled_jacobians(hex)).inverted, 0);
  const SurfaceMesh input = builtin_example_surface();
  const SurfaceProjector projector(input);
  const HexFidelity fidelity = measure_fidelity(hex, input, projector);
  EXPECT_GT(fidelity.volume_error, 0.05);
  EXPECT_NEAR(rep["hex"]["fidelity"]["volume_error"].get<double>(), fidelity.volume_error, 1e-9);
}

TEST(CliSlices, LayoutWritesOneQuadLayoutPerSliceAndTheCornerChains) {
  test::CliSandbox box("slices_layout");
  const test::CliResult r = box.run("slices --slices 30 --layout -o sl --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(box.dir / "sl" / "corners.vtp"));
  EXPECT_TRUE(fs::exists(box.dir / "sl" / "slices.json"));
  int layouts = 0;
  for (const auto& e : fs::directory_iterator(box.dir / "sl"))
    layouts += e.path().filename().string().rfind("layout_", 0) == 0;
  EXPECT_EQ(layouts, 30);
}

// A sweep that splits: the layouts of every branch, as `run` builds them,
// with the corner chains per branch and the branches in slices.json.
TEST(CliSlices, LayoutOfABranchingSweepWritesEveryBranch) {
  test::CliSandbox box("slices_layout_branching");
  const auto all = shapes::branching_shapes();
  const auto& y = *std::find_if(all.begin(), all.end(), [](const auto& s) { return s.name == "y_split"; });
  box.surface("y.off", y.surface);
  box.write("y.json", y.config_json);
  const test::CliResult r = box.run("slices y.off -c y.json --slices 60 --layout -o sl --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(box.dir / "sl" / "slices.json"));
  ASSERT_EQ(j["branches"].size(), 3u);
  size_t listed = 0;
  for (const auto& b : j["branches"]) {
    EXPECT_TRUE(fs::exists(box.dir / "sl" / b["corners"].get<std::string>()));
    listed += b["layouts"].get<size_t>();
  }
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(box.dir / "sl"))
    files += e.path().filename().string().rfind("layout_", 0) == 0;
  EXPECT_EQ(files, listed);
  // Every slice component has at most one layout (thinning next to the split drops a few).
  size_t components = 0;
  for (const auto& l : j["slices"]) components += l["components"].size();
  EXPECT_LE(files, components);
  EXPECT_GE(files, components - 12);
  // The split's junction as assembled: its hexes (stacks and crotch), readable as a hex mesh.
  const HexMesh junction = read_hex_mesh((box.dir / "sl" / "junctions.vtu").string());
  EXPECT_GT(junction.H.rows(), 0);
  EXPECT_LT(junction.H.rows(), 2000);
  // One split, basic style: one saddle patch, its quads in saddle_patches.vtp
  // and its top row, the separatrix, on the surface in separatrices.vtp.
  const nlohmann::json& sp = j["saddle_patches"];
  ASSERT_EQ(sp["patches"].size(), 1u) << sp.dump();
  const nlohmann::json& p0 = sp["patches"][0];
  EXPECT_EQ(p0["kind"], "split");
  EXPECT_EQ(p0["cut"], 0);
  const long long nv = p0["cells"][0], nr = p0["cells"][1];
  EXPECT_GE(nv, 2);
  EXPECT_GE(nr, 1);
  const VtkXmlFile quads = read_vtk_xml_file((box.dir / "sl" / sp["file"].get<std::string>()).string());
  EXPECT_EQ(quads.count("NumberOfPolys"), nv * nr);
  const VtkXmlFile curves =
      read_vtk_xml_file((box.dir / "sl" / sp["separatrices"].get<std::string>()).string());
  ASSERT_EQ(curves.count("NumberOfLines"), 1);
  const VtkXmlArray* event = curves.find("CellData", "event");
  ASSERT_NE(event, nullptr);
  EXPECT_EQ(event->values.at(0), p0["event"].get<double>());
  const VtkXmlArray* offsets = curves.find("Lines", "offsets");
  const VtkXmlArray* ids = curves.find("Lines", "connectivity");
  ASSERT_TRUE(offsets && ids);
  EXPECT_EQ(offsets->values.at(0), double(nv + 1));
  const VtkXmlArray* points = curves.find("Points", "");
  ASSERT_NE(points, nullptr);
  const SurfaceProjector on(y.surface);
  const double diagonal = (y.surface.V.colwise().maxCoeff() - y.surface.V.colwise().minCoeff()).norm();
  for (double id : ids->values) {
    const size_t k = size_t(id) * 3;
    const Vec3 q(points->values.at(k), points->values.at(k + 1), points->values.at(k + 2));
    EXPECT_LT(on.closest(q).distance, 1e-6 * diagonal) << q.transpose();
  }
}
