// Hex assembly, caps and resolution on analytic layouts of the procedural tubes
// (synthetic_layouts.h): no upstream stage needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "mesh/error.h"
#include "optimize/hex_objective.h"
#include "optimize/hex_structure.h"
#include "sweep/assemble_hexes.h"
#include "sweep/hex_fidelity.h"
#include "sweep/layer_sampling.h"
#include "synthetic_layouts.h"

namespace hexsweep {
namespace {

int count_non_positive(const HexMesh& m) {
  int bad = 0;
  for (int h = 0; h < m.H.rows(); ++h) bad += hex_quality(m, h) <= 0;
  return bad;
}

TEST(JoinLayouts, StacksPositiveHexesWithLayoutLabels) {
  const LayoutResolution res{3, 5, 2};
  const auto layers = testing::tube_layouts(testing::cylinder_spec(), res, 6, 0.0, 1.0);
  const SweepHexes sh = join_layouts(layers);
  const LayoutTopology topo = layout_topology(res);
  EXPECT_FALSE(sh.flipped);
  EXPECT_EQ(sh.n_w, 5);
  EXPECT_EQ(sh.mesh.H.rows(), 5 * topo.quads.rows());
  EXPECT_EQ(sh.mesh.V.rows(), 6 * topo.vertex_count);
  EXPECT_EQ(count_non_positive(sh.mesh), 0);
  // Hexes of patch 0 are the inner quad Q: 3 x 5 per layer.
  EXPECT_EQ((sh.hex_patch.array() == 0).count(), 5 * 15);
  for (int h = 0; h < sh.mesh.H.rows(); ++h)
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(sh.vertex_label(sh.mesh.H(h, c), 3), sh.hex_layer[h]);
      EXPECT_EQ(sh.vertex_label(sh.mesh.H(h, c + 4), 3), sh.hex_layer[h] + 1);
    }
}

TEST(JoinLayouts, FixesClockwiseLayouts) {
  // Layouts stacked against the sweep (top to bottom) are negatively oriented.
  auto layers = testing::tube_layouts(testing::cylinder_spec(), {4, 4, 2}, 4, 0.0, 1.0);
  std::reverse(layers.begin(), layers.end());
  const SweepHexes sh = join_layouts(layers);
  EXPECT_TRUE(sh.flipped);
  EXPECT_EQ(count_non_positive(sh.mesh), 0);
}

TEST(SweepGraph, RejectsBranchesAndMixedResolutions) {
  auto layouts = testing::tube_layouts(testing::cylinder_spec(), {4, 4, 2}, 4);
  SweepGraph g = chain_graph(layouts);
  EXPECT_EQ(chain_order(g), (std::vector<int>{0, 1, 2, 3}));
  g.edges.push_back({1, 3});  // a second successor of node 1: a split
  EXPECT_THROW(chain_order(g), TopologyError);
  SweepGraph shuffled;
  shuffled.nodes = layouts;
  shuffled.edges = {{2, 3}, {0, 1}, {1, 2}};
  EXPECT_EQ(chain_order(shuffled), (std::vector<int>{0, 1, 2, 3}));
  auto other = testing::tube_layouts(testing::cylinder_spec(), {4, 5, 2}, 1);
  SweepGraph mixed = chain_graph({layouts[0], other[0]});
  EXPECT_THROW(chain_order(mixed), ConfigError);
}

TEST(LayerSampling, EqualArcLengthSpacingOnUnevenSlices) {
  // Slices crowded at the bottom (t^2 spacing): resampling must space layers evenly.
  const LayoutResolution res{4, 4, 2};
  std::vector<SliceLayout> chain;
  for (int i = 0; i <= 20; ++i) {
    const double t = double(i * i) / 400.0;
    chain.push_back(testing::tube_layouts(testing::cylinder_spec(1.0, 4.0), res, 1, t, t)[0]);
  }
  const auto layers = resample_layouts(chain, 8);
  ASSERT_EQ(layers.size(), 9u);
  for (int k = 0; k <= 8; ++k) EXPECT_NEAR(layers[size_t(k)].V(0, 2), 4.0 * k / 8.0, 1e-9);
  // Default: layer thickness ~ in-slice edge length.
  const int n = default_layer_count(chain);
  const double h = mean_layout_edge(chain[0]);
  EXPECT_NEAR(4.0 / n, h, 0.5 * h);
}

TEST(LayerSampling, LayersThinWhereTheSlicesShrinkToATip) {
  // A tube of radius 1 for its first half, then narrowing to a tenth at the
  // end (a finger or ear tip). Uniform arc length would keep layers as thick
  // as in the middle where the cells are ten times smaller; graded, no layer
  // is more than 1.5 times thicker than its cells are wide (plus the
  // interpolation between slices), and the uniform half keeps equal spacing.
  const LayoutResolution res{4, 4, 2};
  std::vector<SliceLayout> chain;
  const int n = 80;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    SliceLayout l = testing::tube_layouts(testing::cylinder_spec(1.0, 4.0), res, 1, t, t)[0];
    const double scale = t < 0.5 ? 1.0 : 1.0 - 0.9 * (t - 0.5) / 0.5;
    l.V.leftCols(2) *= scale;
    chain.push_back(l);
  }
  const std::vector<double> g = graded_arc_length(chain), s = chain_arc_length(chain);
  for (int i = 0; i <= n / 2; ++i) EXPECT_EQ(g[size_t(i)], s[size_t(i)]);  // bit for bit where cells are not small
  const auto layers = resample_layouts(chain, default_layer_count(chain));
  ASSERT_GT(layers.size(), 3u);
  double first_half = -1;
  for (size_t k = 0; k + 1 < layers.size(); ++k) {
    const double dz = layers[k + 1].V(0, 2) - layers[k].V(0, 2);
    const double h = mean_layout_edge(layers[k + 1]);
    EXPECT_LT(dz, 1.5 * h * 1.15) << "layer " << k;
    if (layers[k + 1].V(0, 2) <= 2.0) {
      if (first_half < 0) first_half = dz;
      EXPECT_NEAR(dz, first_half, 1e-9) << "layer " << k;
    }
  }
  // Uniform spacing would give the last layer the middle's thickness.
  const double last = layers.back().V(0, 2) - layers[layers.size() - 2].V(0, 2);
  EXPECT_LT(last, 0.4 * first_half);
}

struct TubeCase {
  const char* name;
  SurfaceMesh surface;
  testing::TubeSpec spec;
};

// Caps close the gaps at both flat ends: volume and boundary follow the surface.
void check_capped_tube(const TubeCase& c, const LayoutResolution& res, int slices) {
  SCOPED_TRACE(c.name);
  const SurfaceProjector projector(c.surface);
  const auto layouts = testing::tube_layouts(c.spec, res, slices, 0.02, 0.98);
  const SweepHexes sh = assemble_hexes(chain_graph(layouts), &projector);
  EXPECT_EQ(count_non_positive(sh.mesh), 0);
  EXPECT_EQ(sh.cap_ray_misses, 0);
  // Flat end disks meet the wall at a crease: the automatic choice keeps plain caps.
  for (int end = 0; end < 2; ++end) {
    EXPECT_FALSE(sh.padded[size_t(end)]);
    EXPECT_LT(sh.rim_angle[size_t(end)], 120.0);
  }
  EXPECT_GT(sh.cap_travel[0], 0);
  EXPECT_GT(sh.cap_travel[1], 0);
  const HexFidelity f = measure_fidelity(sh.mesh, c.surface, projector);
  double qmin = 1;
  for (int h = 0; h < sh.mesh.H.rows(); ++h) qmin = std::min(qmin, hex_quality(sh.mesh, h));
  std::cout << c.name << ": " << sh.mesh.H.rows() << " hexes, n_w " << sh.n_w << ", volume error " << f.volume_error
            << ", input->hex " << f.input_to_hex << ", hex->input " << f.hex_to_input << ", min SJ " << qmin
            << ", cap travel " << sh.cap_travel[0] << " " << sh.cap_travel[1] << "\n";
  EXPECT_LT(f.volume_error, 0.01) << "hex " << f.hex_volume << " input " << f.input_volume;
  EXPECT_LT(f.input_to_hex, 0.01);
  EXPECT_LT(f.hex_to_input, 0.01);
  // Structure: 4 valence-3 singular curves running the whole sweep, nothing else.
  const HexStructure s = hex_structure(sh.mesh);
  int valence3 = 0, other = 0;
  for (size_t e = 0; e < s.edges.size(); ++e)
    if (!s.edge_on_boundary[e] && s.edge_valence[e] != 4) (s.edge_valence[e] == 3 ? valence3 : other)++;
  EXPECT_EQ(valence3, 4 * sh.n_w);
  EXPECT_EQ(other, 0);
}

TEST(AssembleHexes, CappedCylinder) {
  check_capped_tube({"cylinder", shapes::cylinder(1.0, 4.0, 48), testing::cylinder_spec()}, {8, 8, 4}, 60);
}

TEST(AssembleHexes, CappedBentTube) {
  check_capped_tube({"bent tube", shapes::bent_tube(3.0, 1.0, 48), testing::bent_tube_spec()}, {8, 8, 4}, 60);
}

TEST(AssembleHexes, CappedTwistedUTube) {
  check_capped_tube({"twisted U-tube", shapes::twisted_u_tube(48), testing::twisted_u_tube_spec()}, {8, 8, 4}, 120);
}

TEST(AssembleHexes, PointCapFillsDome) {
  // A cone-like tip: slices stop below the apex region; the last layout is
  // carried onto the dome so no volume is lost.
  const testing::TubeSpec spec{[](double t) { return Vec3(0, 0, 2 * t); },
                               [](double t) {
                                 const double r = std::sqrt(std::max(1e-4, 1 - t * t));
                                 return shapes::TubeSection{r, r, 0.0};
                               }};
  const SurfaceMesh dome = shapes::tube(spec.curve, spec.section, 48, 96);
  const SurfaceProjector projector(dome);
  const auto layouts = testing::tube_layouts(spec, {6, 6, 3}, 40, 0.02, 0.8);
  const SweepHexes sh = assemble_hexes(chain_graph(layouts), &projector);
  EXPECT_EQ(count_non_positive(sh.mesh), 0);
  // The dome continues the wall smoothly: the automatic choice pads the top end
  // (and keeps the flat bottom disk a plain cap).
  EXPECT_FALSE(sh.padded[0]);
  EXPECT_TRUE(sh.padded[1]);
  EXPECT_GT(sh.rim_angle[1], 150.0);
  const HexFidelity f = measure_fidelity(sh.mesh, dome, projector);
  double qmin = 1;
  for (int h = 0; h < sh.mesh.H.rows(); ++h) qmin = std::min(qmin, hex_quality(sh.mesh, h));
  std::cout << "dome: " << sh.mesh.H.rows() << " hexes, n_w " << sh.n_w << ", volume error " << f.volume_error
            << ", input->hex " << f.input_to_hex << ", min SJ " << qmin << ", cap travel " << sh.cap_travel[1] << "\n";
  EXPECT_LT(f.volume_error, 0.02);
  EXPECT_LT(f.input_to_hex, 0.02);
  // The carried layout reaches the surface: the top layer's centre is at the tip (z ~ 2).
  EXPECT_NEAR(sh.layers.back().V.col(2).maxCoeff(), dome.V.col(2).maxCoeff(), 0.05);
}

}  // namespace
}  // namespace hexsweep
