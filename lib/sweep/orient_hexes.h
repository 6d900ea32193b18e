#pragma once
// Consistent orientation of a hex mesh assembled from pieces (branches and
// bifurcation junctions whose node order is known only up to a flip).
//
//   int orient_hexes(mesh)
//     Walks the face adjacency from each connected piece's first hex and
//     flips (swaps nodes 0-3 with 4-7) every hex that lists a shared face in
//     the same cyclic order as its neighbour, so every interior face is seen
//     in opposite orders from its two hexes; then flips a whole connected
//     component whose total signed volume (6-tet split) is negative. Returns
//     the number of hexes flipped. Throws InternalError when the mesh cannot be
//     oriented (a face shared by more than two hexes, or a contradiction: the
//     pieces were joined inconsistently).
#include "mesh/meshes.h"

namespace hexsweep {

int orient_hexes(HexMesh& mesh);

}  // namespace hexsweep
