#pragma once
// Per-triangle facts of a triangle surface that several stages need: which
// triangles share an edge with each one, unit normals, areas.
//
//   triangle_neighbours(surface) -> per triangle, the other triangles sharing
//     one of its edges (at a non-manifold edge, every one of them; on a
//     validated surface exactly one per edge, none at a boundary edge),
//     in edge order k = (k, k+1).
//   unit_triangle_normals(surface) -> per triangle, (b - a) x (c - a)
//     normalised; zero for a degenerate triangle.
//   triangle_area(surface, triangle), triangles_area(surface, triangles),
//   surface_area(surface) -> areas.
//
// Preconditions: F indexes V. Orientation is the surface's own.
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

std::vector<std::vector<int>> triangle_neighbours(const SurfaceMesh& surface);

std::vector<Vec3> unit_triangle_normals(const SurfaceMesh& surface);

double triangle_area(const SurfaceMesh& surface, int triangle);

double triangles_area(const SurfaceMesh& surface, const std::vector<int>& triangles);

double surface_area(const SurfaceMesh& surface);

}  // namespace hexsweep
