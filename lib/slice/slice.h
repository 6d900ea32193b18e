#pragma once
// Level-set slices of the sweep field: the contract between slicing and
// flattening (lib/slice) and the 2D skeletal structure (lib/skeleton2d).
#include <string>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// One connected component of one level set u = value, extracted by marching
// tetrahedra. Every vertex lies on a tet edge: V.row(i) = (1 - t[i]) * X(a) + t[i] * X(b)
// with (a, b) = edge.row(i) tet-mesh vertex ids.
struct SliceComponent {
  int level = -1;      // index of the level set in the sweep (0 .. N-1)
  int component = -1;  // index of this component within its level set
  double value = 0;    // iso value u

  Eigen::MatrixX3d V;     // 3D positions
  Eigen::MatrixX3i F;     // triangles (consistently oriented, normals along grad u)
  Eigen::MatrixX2i edge;  // per vertex: the tet edge it lies on
  Eigen::VectorXd t;      // per vertex: interpolation parameter along `edge`
  Eigen::VectorXi tet;    // per triangle: the tet it was cut from

  // Boundary loops (vertex ids in order); a disk has exactly one. The first loop
  // runs counter-clockwise in the flattened domain `uv`.
  std::vector<std::vector<int>> boundary_loops;
  bool is_disk = false;  // one boundary loop and Euler characteristic 1

  // Flattening (filled for disks): uv.row(i) is the 2D image of vertex i;
  // the map is bijective (no flipped triangle, simple boundary polygon).
  Eigen::MatrixX2d uv;
  std::string flattening = "none";  // "lscm", "tutte" (fallback) or "none"
  double area_distortion = 0;       // max over triangles of max(r, 1/r), r = normalised area ratio
  double angle_distortion = 0;      // mean conformal distortion (sigma1/sigma2)
};

// All components of one level set.
struct LevelSet {
  int level = -1;
  double value = 0;
  std::vector<SliceComponent> components;
};

}  // namespace hexsweep
