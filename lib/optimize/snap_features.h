#pragma once
// Aligning a hex mesh's boundary with the sharp feature curves of the input
// (geometry/feature_curves.h), so the hex boundary follows creases instead of
// cutting across them:
//  1. every feature corner pulls the nearest boundary vertex onto itself (it is
//     then fixed);
//  2. every chain is matched by the cheapest path of boundary edges between its
//     end vertices, an edge costing its length times 1 + 20 d / h (d: distance
//     of its midpoint from the chain, h: mean boundary edge length); closed
//     chains are split in two at half their length;
//  3. the path's vertices move onto the chain and afterwards slide only along it.
// Chains shorter than 5 h are below the mesh's resolution and ignored (with
// their corners). A corner or chain the mesh does not come near (beyond 4 h),
// whose path strays from it, or whose snap would leave a moved hex with a
// scaled Jacobian below 0.05 (a path zigzagging between grid rows collapses
// quads when straightened) is left alone and counted, never forced.
#include <array>
#include <vector>

#include "geometry/feature_curves.h"
#include "optimize/hex_structure.h"

namespace hexsweep {

struct FeatureSnap {
  std::vector<int> vertex_chain;                // per vertex: chain it slides on, -1: none
  std::vector<std::array<int, 2>> path_neighbours;  // per vertex: its neighbours along that chain's path
  std::vector<char> fixed;                      // per vertex: snapped onto a feature corner
  std::vector<char> chain_kept;                 // per chain: long enough to be matched (not short)
  int snapped_corners = 0, missed_corners = 0;  // over corners of chains long enough
  int snapped_chains = 0, missed_chains = 0;    // over chains long enough
  int short_chains = 0;                         // ignored: shorter than 5 h
  int curve_vertices = 0;                       // vertices that slide on a chain
};

// Moves the snapped vertices of `mesh` (boundary vertices only).
// Preconditions: `s` = hex_structure(mesh); boundary vertices on the surface
// the features were detected on.
FeatureSnap snap_to_features(HexMesh& mesh, const HexStructure& s, const FeatureCurves& features);

}  // namespace hexsweep
