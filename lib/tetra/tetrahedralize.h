#pragma once
// Quality tetrahedral mesh of the volume enclosed by a validated surface,
// by the TetGen library (TetGen headers stay in tetrahedralize.cpp).
#include <string>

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
//
// TetGen runs in a child process (tetrahedralize_isolated.cpp): on some inputs
// it fails an assert() or calls exit(), which would end the whole program. A
// child that dies that way becomes an InputError naming TetGen's message.
TetMesh tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeConfig& config = {});

// tetrahedralize() for a surface read from file `name`: errors about the input
// (ExitCode::bad_input) are prefixed with the name, so the message names the file.
TetMesh tetrahedralize_input(const SurfaceMesh& surface, const TetrahedralizeConfig& config, const std::string& name);

// The same in this process (no protection against TetGen's assert/exit).
TetMesh tetrahedralize_in_process(const SurfaceMesh& surface, const TetrahedralizeConfig& config = {});

}  // namespace hexsweep
