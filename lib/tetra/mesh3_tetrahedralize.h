#pragma once
// The last-resort tet mesher: CGAL Mesh_3 from a polyhedral domain with its
// sharp features protected (CGAL headers stay in mesh3_tetrahedralize.cpp,
// the heaviest translation unit of the project: keep it untouched).
//
// Input:  a validated surface; the target edge length h (model units); the
//         dihedral angle (degrees) above which input edges are protected features.
// Output: tets (positively oriented), boundary faces (outward), with
//         boundary_face_triangle, vertex_surface_triangle and input_vertex
//         still empty: Mesh_3 places its own surface vertices, so the caller
//         re-derives the links to the input by closest points
//         (link_to_input_surface in tetrahedralize.h).
// Sizes: edge_size = facet_size = cell_size = h, facet_distance = h / 10,
// facet_angle 25 degrees, cell radius-edge ratio 3; no perturbation or
// exudation (they cost time and TetGen's output is not optimised either).
// Throws InternalError when Mesh_3 produces no tets.
#include "mesh/meshes.h"

namespace hexsweep {

TetMesh tetrahedralize_mesh3(const SurfaceMesh& surface, double h, double feature_angle_deg = 60);

}  // namespace hexsweep
