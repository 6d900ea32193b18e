#pragma once
// Combinatorial structure of a hex mesh that smoothing needs: boundary quads,
// unique edges with their valence (number of incident hexes), and a
// classification of every vertex by how it may move:
//  - free:     interior, regular (moves anywhere);
//  - surface:  on the boundary away from feature curves (slides on the input surface);
//  - curve:    on exactly one feature/singular curve (slides along it);
//  - fixed:    where curves meet or end (base-complex corners), or locked by the caller.
// Feature curves are boundary edges whose two boundary quads meet at a dihedral
// angle above the feature angle (whatever their valence: a valence-1 edge on a
// smooth dome is no feature); singular curves are interior edges with valence != 4.
#include <array>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

enum class VertexMobility : unsigned char { free = 0, surface = 1, curve = 2, fixed = 3 };

struct HexStructure {
  Eigen::MatrixX4i boundary_quads;  // outward (right-hand normal out of the volume)
  Eigen::VectorXi boundary_quad_hex;
  std::vector<std::array<int, 2>> edges;  // unique, smaller id first
  std::vector<int> edge_valence;          // hexes per edge
  std::vector<char> edge_on_boundary;
  std::vector<char> edge_is_curve;        // feature or singular edge
  std::vector<VertexMobility> mobility;   // per vertex
  std::vector<std::array<int, 2>> curve_neighbours;  // per vertex: its two curve neighbours (curve vertices)
  std::vector<std::vector<int>> neighbours;          // edge neighbours per vertex
  std::vector<std::vector<int>> boundary_neighbours; // neighbours along boundary edges
  std::vector<std::vector<int>> vertex_hexes;        // incident hexes per vertex
  int singular_edge_count = 0;  // interior edges with valence != 4
  int feature_edge_count = 0;   // boundary edges that are feature edges
};

// `locked` (optional, one entry per vertex, nonzero = keep in place) adds fixed
// vertices, e.g. base-complex corners known from the sweep labels.
// Throws InputError("mesh", ...) if a face is shared by more than two hexes.
HexStructure hex_structure(const HexMesh& mesh, double feature_angle_degrees = 50.0,
                           const std::vector<char>* locked = nullptr);

}  // namespace hexsweep
