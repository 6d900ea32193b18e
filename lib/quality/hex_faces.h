#pragma once
// Face and edge connectivity of a conforming hex mesh, its boundary quads and
// edge valences. Computed once by hex_faces() and passed around by value; the
// optimize, sweep and spline stages use it for boundary extraction and to tell
// regular from singular edges.
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// Row-major: a hex's faces / edges are adjacent in memory (all access is per hex).
using MatrixX6i = Eigen::Matrix<int, Eigen::Dynamic, 6, Eigen::RowMajor>;
using MatrixX12i = Eigen::Matrix<int, Eigen::Dynamic, 12, Eigen::RowMajor>;
using RowMatrixX8i = Eigen::Matrix<int, Eigen::Dynamic, 8, Eigen::RowMajor>;

struct HexFaces {
  // Unique faces. faces.row(f) is ordered as hex face_hex(f, 0) sees it
  // (hex_topology::faces order), i.e. its right-hand normal points out of that hex.
  Eigen::MatrixX4i faces;
  Eigen::MatrixX2i face_hex;    // the hexes on both sides; column 1 is -1 on the boundary
  Eigen::MatrixX2i face_local;  // local face index 0..5 in each hex (-1 with no hex)
  MatrixX6i hex_face;           // face id of (hex, local face)
  // Unique edges, smaller vertex id first.
  Eigen::MatrixX2i edges;
  MatrixX12i hex_edge;          // edge id of (hex, local edge hex_topology::edges)
  Eigen::VectorXi edge_valence;   // number of hexes containing the edge
  Eigen::VectorXi edge_boundary;  // 1 if a boundary face contains the edge
  // Faces around each edge (CSR): edge_face[edge_face_offset[e] .. edge_face_offset[e+1]).
  std::vector<int> edge_face_offset, edge_face;
  Eigen::VectorXi vertex_boundary;  // 1 if a boundary face contains the vertex
  bool is_boundary_face(int f) const { return face_hex(f, 1) < 0; }
  // Regular edge: interior with valence 4, or on the boundary with valence 2.
  bool is_regular_edge(int e) const { return edge_valence[e] == (edge_boundary[e] ? 2 : 4); }
};

// Connectivity of a hex mesh. Preconditions checked (InputError("mesh", ...)):
// vertex ids in range, 8 distinct vertices per hex, every face shared by at most
// two hexes and seen by both as the same quad. Vertices used by no hex are allowed.
// Cost: O(n log n) sorts of the 6n face and 12n edge incidences (parallel).
HexFaces hex_faces(const HexMesh& mesh);

// Boundary quads of a hex mesh, each with the hex and local face it belongs to.
// quads are ordered so their right-hand normal points out of the volume (for a
// positively oriented mesh) and use the hex mesh's vertex ids.
struct HexBoundary {
  Eigen::MatrixX4i quads;
  Eigen::VectorXi hex, local_face, face;  // face = id in HexFaces::faces
};
HexBoundary hex_boundary(const HexFaces& faces);

// The boundary as a QuadMesh (V = mesh.V, all vertices kept so ids match the hex mesh).
QuadMesh hex_boundary_mesh(const HexMesh& mesh, const HexFaces& faces);

// For each local face (hex_topology::faces) the local edges (hex_topology::edges)
// along its boundary, in the face's vertex order: edge k joins face corners k, k+1.
const int (&hex_face_edges())[6][4];

}  // namespace hexsweep
