#pragma once
// The plain mesh structs passed between stages (DESIGN.md, "Data contracts").
// Geometry is Eigen matrices, one row per vertex or cell; no hidden state.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace hexsweep {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
using MatrixX8i = Eigen::Matrix<int, Eigen::Dynamic, 8>;

// Closed, oriented, manifold triangle surface. After validation the normals
// (right-hand rule on F's rows) point out of the enclosed volume.
struct SurfaceMesh {
  Eigen::MatrixX3d V;  // vertex positions
  Eigen::MatrixX3i F;  // triangles, counter-clockwise seen from outside
};

// Tetrahedral mesh of the volume a SurfaceMesh encloses.
// Every tet is positively oriented: ((v1-v0) x (v2-v0)) . (v3-v0) > 0.
struct TetMesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX4i T;
  // Boundary faces, outward oriented, and the input triangle each one lies in
  // (for TetGen's tets: the triangle holding its centroid; the face itself may
  // straddle that triangle's coplanar neighbours, tetra/coplanar_groups.h).
  Eigen::MatrixX3i boundary_faces;
  Eigen::VectorXi boundary_face_triangle;
  // For every vertex: an input triangle it lies on, or -1 for interior vertices.
  Eigen::VectorXi vertex_surface_triangle;
  // For every input surface vertex i: the tet vertex at the same position.
  Eigen::VectorXi input_vertex;
};

// All-hex mesh. Node order is VTK's: nodes 0-3 the bottom face counter-clockwise
// seen from above, node 4+k above node k; valid hexes have
// ((p1-p0) x (p3-p0)) . (p4-p0) > 0.
struct HexMesh {
  Eigen::MatrixX3d V;
  MatrixX8i H;
};

// Quad surface mesh (slice layouts, hex boundaries).
struct QuadMesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX4i Q;
};

// Local corner/edge/face tables of a VTK-ordered hex.
namespace hex_topology {
// The 12 edges as node pairs.
inline constexpr int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                     {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
// The 6 faces, each ordered so its right-hand normal points out of the hex.
inline constexpr int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                    {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
// For each corner: its three neighbours ordered so (n0-c) x (n1-c) . (n2-c) > 0
// on a valid hex (the corner's right-handed edge frame).
inline constexpr int corner_frames[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                            {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
}  // namespace hex_topology

// Length of the diagonal of the axis-aligned bounding box of V (0 if V is empty).
double bounding_box_diagonal(const Eigen::MatrixX3d& V);

// Signed volume enclosed by a closed triangle surface (positive when outward).
double enclosed_volume(const SurfaceMesh& surface);

// Signed volume of the tet (a, b, c, d).
inline double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

}  // namespace hexsweep
