// End to end (issue 5): procedural cylinder, bent tube and twisted U-tube, swept
// cap to cap, through the real upstream stages: valid mesh, 5 blocks with 4
// valence-3 singular curves, boundary on the surface, volume within 1%.
// The cap selectors reach 1e-3 past the cap planes: TetGen's Steiner points on
// a cap sit up to ~1e-6 off it, and an unconstrained one lets the first level
// sets touch the cap. With fewer than ~100 slices the corner chains of the
// U-tube drift in the bend (a skeleton2d matter), so that case uses 100.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

#include "field/selectors.h"
#include "field/sweep_config.h"
#include "io/read_surface.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "sweep/hexmesh_pipeline.h"
#include "tube_sweep_expectations.h"

namespace hexsweep {
namespace {

Selector halfspace(const Vec3& normal, double offset) { return halfspace_selector(normal, offset); }
Selector both(const Selector& a, const Selector& b) { return all_selector({a, b}); }

HexmeshPipelineResult run(const char* name, const SurfaceMesh& surface, const Selector& min, const Selector& max,
                          int slices = 40) {
  HexmeshPipelineConfig config;
  config.sweep.min = {min};
  config.sweep.max = {max};
  config.sweep.slices = slices;
  config.tetra.tet_size = 0.05;  // keeps the suite fast; the bench runs the defaults
  HexmeshPipelineResult r = run_hexmesh_pipeline(surface, name, config);
  const auto& h = r.hex;
  std::cout << name << ": " << r.tets.T.rows() << " tets, layout " << r.layout_stats.resolution.n_u << "x"
            << r.layout_stats.resolution.n_v << "+" << r.layout_stats.resolution.n_ring << ", " << h.mesh.H.rows()
            << " hexes (n_w " << h.sweep.n_w << "), SJ min " << h.quality.min << " mean " << h.quality.mean
            << " (assembled " << h.optimization.initial_min_quality << " / " << h.optimization.initial_mean_quality
            << "), blocks " << h.base_complex.blocks.size() << ", volume error " << h.fidelity.volume_error
            << ", input->hex " << h.fidelity.input_to_hex << ", hex->input " << h.fidelity.hex_to_input << "; times";
  for (const auto& t : r.times) std::cout << " " << t.stage << " " << t.seconds;
  std::cout << "\n";
  test::expect_tube_ogrid_sweep(h);
  return r;
}

TEST(HexmeshPipeline, Cylinder) {
  const HexmeshPipelineResult r = run("cylinder", shapes::cylinder(1.0, 4.0, 48), halfspace({0, 0, 1}, 1e-3),
                                      halfspace({0, 0, -1}, -4 + 1e-3));
  EXPECT_GE(r.hex.quality.min, 0.6);
  EXPECT_GE(r.hex.quality.mean, 0.9);
}

TEST(HexmeshPipeline, BentTube) {
  run("bent tube", shapes::bent_tube(3.0, 1.0, 48), halfspace({0, 1, 0}, 1e-3), halfspace({1, 0, 0}, 1e-3));
}

TEST(HexmeshPipeline, TwistedUTube) {
  const HexmeshPipelineResult r =
      run("twisted U-tube", shapes::twisted_u_tube(48), both(halfspace({0, 1, 0}, 1e-3), halfspace({1, 0, 0}, 0)),
          both(halfspace({0, 1, 0}, 1e-3), halfspace({-1, 0, 0}, 0)), 100);
  EXPECT_GE(r.hex.quality.min, 0.5);
  EXPECT_GE(r.hex.quality.mean, 0.9);
}

// An element size in the wrong units asks for billions of hexes: a clear
// ConfigError before the layouts, not a run killed out of memory.
TEST(HexmeshPipeline, ElementSizeThatAsksForTooManyHexesIsAConfigError) {
  HexmeshPipelineConfig config;
  config.layout.target_edge = 1e-3;  // the cylinder's volume is 4 pi: about 1.3e10 hexes
  config.sweep.slices = 20;
  try {
    run_hexmesh_pipeline(shapes::cylinder(), "cylinder", config);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--element-size 0.001 asks for about 1.2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use an element size of at least"), std::string::npos) << e.what();
  }
  config.layout.target_edge = 0;
  config.resolution_u = config.resolution_v = 1000;
  config.resolution_w = 1000;
  EXPECT_THROW(run_hexmesh_pipeline(shapes::cylinder(), "cylinder", config), ConfigError);
}

TEST(HexmeshPipeline, RejectsNegativeResolution) {
  HexmeshPipelineConfig config;
  config.resolution_u = -1;
  EXPECT_THROW(run_hexmesh_pipeline(shapes::cylinder(), "cylinder", config), ConfigError);
}

}  // namespace
}  // namespace hexsweep

namespace hexsweep {
namespace {

// CGAL's u.off (fetched by scripts/fetch-data.sh) is a CAD-like block with 90
// degree creases: without feature snapping the hex boundary cut its corners
// (volume -1.9 %, input->hex distance 5.1 % of the diagonal).
TEST(HexmeshPipeline, CgalUBlockFollowsItsCreases) {
  const std::string path = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/u.off";
  if (!std::ifstream(path)) GTEST_SKIP() << path << " not fetched (scripts/fetch-data.sh)";
  HexmeshPipelineConfig config;
  config.sweep = read_sweep_config(std::string(HEXSWEEP_TEST_DATA_DIR) + "/../../examples/cgal_u.json");
  const HexmeshPipelineResult r = run_hexmesh_pipeline(read_surface(path), path, config);
  const HexStageResult& h = r.hex;
  std::cout << "u.off: " << h.mesh.H.rows() << " hexes, SJ min " << h.quality.min << " mean " << h.quality.mean
            << ", volume error " << h.fidelity.volume_error << ", input->hex " << h.fidelity.input_to_hex
            << ", chains " << h.optimization.feature_chains_snapped << "/" << h.feature_chains << ", corners "
            << h.optimization.feature_corners_snapped << "/" << h.feature_corners << "\n";
  EXPECT_EQ(h.quality.inverted, 0);
  EXPECT_GT(h.quality.min, 0.2);
  EXPECT_EQ(h.feature_corners, 12);
  EXPECT_EQ(h.optimization.feature_corners_snapped, 12);
  EXPECT_LT(h.fidelity.volume_error, 0.01);
  EXPECT_LT(h.fidelity.input_to_hex, 0.01);
  EXPECT_LT(h.fidelity.hex_to_input, 1e-6);
  // The optimiser's edge guard: before it the max-min search slid 18 pairs of
  // vertices together here (an edge at 4e-5 of its hex's longest, edge ratio
  // 27,000), hexes whose trilinear det J vanished and whose patch the fit
  // could not certify. The assembled mesh's worst edge ratio is 7.6; with
  // the guard 127.
  EXPECT_LT(h.aspect.edge_ratio_max, 1000);
  // Every hex is valid inside too (trilinear det J), not only at its corners.
  EXPECT_TRUE(h.folded_inside.empty());
}

}  // namespace
}  // namespace hexsweep
