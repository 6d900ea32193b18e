// Layouts -> optimised hex mesh on the procedural tubes with analytic layouts:
// validity, structure (5 blocks, 4 valence-3 curves), fidelity and the quality
// targets of issue 5.
#include <gtest/gtest.h>

#include <iostream>

#include "sweep/hexmesh_from_layouts.h"
#include "synthetic_layouts.h"
#include "tube_sweep_expectations.h"

namespace hexsweep {
namespace {

HexStageResult run(const char* name, const SurfaceMesh& surface, const testing::TubeSpec& spec, int slices) {
  const SurfaceProjector projector(surface);
  const auto layouts = testing::tube_layouts(spec, {8, 8, 4}, slices, 0.02, 0.98);
  HexStageResult r = hexmesh_from_layouts(chain_graph(layouts), surface, projector);
  std::cout << name << ": " << r.mesh.H.rows() << " hexes, SJ min " << r.quality.min << " mean " << r.quality.mean
            << " (before optimisation " << r.optimization.initial_min_quality << " / "
            << r.optimization.initial_mean_quality << "), blocks " << r.base_complex.blocks.size()
            << ", singular curves " << r.base_complex.singular_curves << ", volume error "
            << r.fidelity.volume_error << ", input->hex " << r.fidelity.input_to_hex << ", hex->input "
            << r.fidelity.hex_to_input << ", times " << r.seconds_assemble << " " << r.seconds_optimize << " "
            << r.seconds_quality << " s\n";
  EXPECT_EQ(r.optimization.inverted, 0);
  test::expect_tube_ogrid_sweep(r);
  return r;
}

TEST(HexmeshFromLayouts, Cylinder) {
  const HexStageResult r = run("cylinder", shapes::cylinder(1.0, 4.0, 48), testing::cylinder_spec(), 60);
  EXPECT_GE(r.quality.min, 0.6);
  EXPECT_GE(r.quality.mean, 0.9);
}

TEST(HexmeshFromLayouts, BentTube) {
  const HexStageResult r = run("bent tube", shapes::bent_tube(3.0, 1.0, 48), testing::bent_tube_spec(), 60);
  EXPECT_GE(r.quality.min, 0.5);
}

TEST(HexmeshFromLayouts, TwistedUTube) {
  const HexStageResult r = run("twisted U-tube", shapes::twisted_u_tube(48), testing::twisted_u_tube_spec(), 120);
  EXPECT_GE(r.quality.min, 0.5);
  EXPECT_GE(r.quality.mean, 0.9);
}

}  // namespace
}  // namespace hexsweep
