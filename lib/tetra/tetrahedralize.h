#pragma once
// Quality tetrahedral mesh of the volume enclosed by a validated surface,
// by the TetGen library (TetGen headers stay in tetrahedralize.cpp).
#include "mesh/meshes.h"

namespace hexsweep {

struct TetrahedralizeConfig {
  // Target tet edge length relative to the bounding-box diagonal. 0.03 gives
  // about 60k-120k tets on bunny-sized models: enough resolution for 200-600
  // level sets while keeping the harmonic solve near one second (DESIGN.md).
  double tet_size = 0.03;
  // TetGen's radius-edge ratio bound (-q).
  double radius_edge = 1.5;
  // Keep input triangles unsplit (-Y). Off by default: TetGen may add Steiner
  // points on the surface, which gives uniform element sizes even when the input
  // triangles are long and thin; every boundary face still lies in one input
  // triangle (TetMesh::boundary_face_triangle).
  bool preserve_surface = false;
};

// Precondition: `surface` is closed, manifold, outward-oriented and free of
// self-intersections (validate it first).
// Postconditions (checked in tests/tetra): every tet has positive volume; every
// boundary face lies inside the input triangle named by boundary_face_triangle;
// every input vertex is a tet vertex (input_vertex); the tet volume equals the
// enclosed volume.
// Throws InputError-like hexsweep::Error when TetGen rejects the input.
TetMesh tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeConfig& config = {});

}  // namespace hexsweep
