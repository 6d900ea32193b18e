#pragma once
// Test helper: the known answer of a tube swept cap to cap with the five-patch
// O-grid layout: no inverted hex, 5 blocks, the 4 interior valence-3 curves
// along the sweep (one singular edge per layer each; boundary edges of valence
// 1 on the cap rims are singular by definition too, so only valence 3 is
// counted), volume and distance to the input within 1%, boundary vertices on
// the surface.
#include <gtest/gtest.h>

#include "sweep/hexmesh_from_layouts.h"

namespace hexsweep::test {

inline void expect_tube_ogrid_sweep(const HexStageResult& h) {
  EXPECT_EQ(h.quality.inverted, 0);
  EXPECT_EQ(h.base_complex.blocks.size(), 5u);
  int interior_valence3 = 0;
  for (size_t e = 0; e < h.base_complex.singular_edges.size(); ++e)
    interior_valence3 += h.base_complex.singular_edge_valence[e] == 3;
  EXPECT_EQ(interior_valence3, 4 * h.sweep.n_w);
  EXPECT_LT(h.fidelity.volume_error, 0.01);
  EXPECT_LT(h.fidelity.input_to_hex, 0.01);
  EXPECT_LT(h.fidelity.hex_to_input, 1e-6);  // boundary vertices projected onto the surface
}

}  // namespace hexsweep::test
