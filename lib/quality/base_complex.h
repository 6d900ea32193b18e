#pragma once
// The base complex of a hex mesh (DESIGN.md, "Definitions"): singular edges,
// separatrix sheets and blocks. Computed from the mesh alone, so it works on
// third-party meshes too. The spline fitter fits one patch per block.
#include <array>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// One block: a deformed cuboid made of a x b x c hexes whose vertices form a
// structured grid. grid[i + (a+1) * (j + (b+1) * k)] is the mesh vertex at
// grid position (i, j, k); the grid is right-handed (i, j, k follow a valid hex's
// node 0->1, 0->3, 0->4 directions), so grid-ordered hexes are positively oriented.
struct BaseComplexBlock {
  int a = 0, b = 0, c = 0;
  std::vector<int> grid;
  std::vector<int> hexes;  // hex ids in the block
  int vertex(int i, int j, int k) const { return grid[size_t(i + (a + 1) * (j + (b + 1) * k))]; }
};

struct BaseComplex {
  // Mesh edges (vertex pairs, smaller id first) that are singular: interior edges
  // with valence != 4, boundary edges with valence != 2; and their valences.
  std::vector<std::array<int, 2>> singular_edges;
  std::vector<int> singular_edge_valence;
  // Vertices where singular edges meet or end (singular nodes).
  std::vector<int> singular_nodes;
  // Number of singular edge curves (chains of singular edges between singular nodes).
  int singular_curves = 0;
  Eigen::VectorXi hex_block;  // block id per hex
  std::vector<BaseComplexBlock> blocks;

  // Added fields (compatible): details the check report and the smoother use.
  std::vector<int> singular_edge_boundary;  // per singular edge: 1 on the boundary, 0 interior
  std::vector<int> singular_edge_curve;     // per singular edge: its curve id (0..singular_curves-1)
  Eigen::MatrixX4i sheet_faces;  // interior faces on separatrix sheets (block interfaces), as quads
  // Extra sheets grown to cut blocks that closed up on themselves (periodic rings
  // without singularity, docs/base-complex.md); 0 for most meshes.
  int seam_sheets = 0;
};

}  // namespace hexsweep
