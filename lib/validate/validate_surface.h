#pragma once
// Input validation (DESIGN.md stage 1): turns the triangles read from a file
// into a closed, oriented, manifold SurfaceMesh, or throws InputError naming
// the file and the first problem found. Runs before any heavy work.
#include <string>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

struct ValidationOptions {
  // Keep only the component enclosing the largest volume instead of failing
  // when the surface has several (CLI: --largest-component).
  bool largest_component = false;
};

struct ValidatedSurface {
  SurfaceMesh mesh;                   // closed, manifold, outward, one component
  std::vector<std::string> warnings;  // one line each, already naming the file
  int genus = 0;                      // of the kept component (Euler characteristic)
  int components = 1;                 // components found in the input
  // For every vertex of `mesh`: its row in the input (unreferenced vertices
  // and dropped components are removed, so rows may shift).
  Eigen::VectorXi input_vertex;
  double area = 0, volume = 0;        // of `mesh` (volume > 0)
};

// Checks, in this order, and throws InputError(file_name, problem) on:
//   face indices out of range; non-finite coordinates; faces repeating a vertex
//   or of zero area; vertices at identical positions; edges shared by more than
//   two faces (non-manifold edges); open boundary (the message gives the number
//   of boundary loops); inconsistent orientation between neighbouring faces;
//   non-manifold vertices (several fans of faces meet at one vertex); several
//   components (unless options.largest_component); zero enclosed volume;
//   self-intersections (CGAL::Polygon_mesh_processing::does_self_intersect).
// Fixes with a warning instead: unreferenced vertices (removed), inward
// orientation (all faces flipped), extra components with largest_component.
ValidatedSurface validate_surface(const SurfaceMesh& input, const std::string& file_name,
                                  const ValidationOptions& options = {});

}  // namespace hexsweep
