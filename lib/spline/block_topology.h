#pragma once
// Conforming topology of a base complex for multipatch fitting.
//
// * Edge classes: parallel block edges are linked through opposite edges of a
//   block face (so the four edges of a block along one direction are one class)
//   and across blocks where blocks share an edge (identified by its mesh vertex
//   ids). Each class gets ONE span count and ONE knot vector; a block whose
//   direction runs against the class reference uses the reversed vector (t -> 1-t),
//   so the multipatch is conforming.
// * Interfaces: block faces with the same mesh vertex grid, with the direction
//   map of multipatch.h (direction_same of the normal direction is true when one
//   side is a max side and the other a min side, i.e. the parameter keeps growing
//   across the interface; G+Smo's convention).
// * Boundary: block faces that are no interface.
#include <array>
#include <vector>

#include "quality/base_complex.h"
#include "spline/multipatch.h"

namespace hexsweep {

struct BlockTopology {
  std::vector<std::array<int, 3>> edge_class;      // class per (block, direction)
  std::vector<std::array<bool, 3>> class_forward;  // direction runs like the class reference
  std::vector<int> class_cells;                    // hex cells along each class
  // Classes whose blocks use them both ways round (a closed sweep whose layout
  // comes back turned: the class meets itself reversed around the loop): their
  // parameters, and so their knot vectors, are symmetric under t -> 1 - t, so
  // either orientation gives the same vector.
  std::vector<char> class_symmetric;
  // Chord-length parameters per class (cells + 1 values, 0 .. 1), averaged over
  // every grid line of every block in the class, in the class reference direction.
  std::vector<std::vector<double>> class_params;
  std::vector<PatchInterface> interfaces;
  std::vector<PatchBoundary> boundary;
  // Block edges shared between blocks: (block, edge id 0..11, forward) lists, one
  // per shared edge; forward = 1 when the edge's grid direction runs like the
  // list's first entry.
  std::vector<std::vector<std::array<int, 3>>> shared_edges;
  // Blocks meeting at a mesh vertex that is a block corner: (block, corner id 0..7) lists.
  std::vector<std::vector<std::array<int, 2>>> shared_corners;
};

// Block edge e (0..11): direction edge_dir = e / 4, and the two fixed grid ends
// of the other directions: bit 0 of (e % 4) for the first other direction,
// bit 1 for the second (other directions in increasing order).
inline int block_edge_direction(int e) { return e / 4; }

// Preconditions: every block has a, b, c >= 1 and a full grid of mesh vertex ids
// into mesh.V. Throws TopologyError when the blocks are not conforming (shared
// edges with different cell counts). A class that cannot be oriented
// consistently is made symmetric (class_symmetric).
BlockTopology block_topology(const HexMesh& mesh, const BaseComplex& complex);

// Reversal-aware parameters of block b along direction d (class params, reversed
// as 1 - t when the direction runs against the class).
std::vector<double> block_params(const BlockTopology& topo, int block, int d);

}  // namespace hexsweep
