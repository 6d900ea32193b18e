#pragma once
// A coarser copy of a closed surface for tetrahedralisation (CGAL edge
// collapse; CGAL headers stay in simplify_surface.cpp).
//
// Input:  a validated surface (closed, manifold, outward, no self-intersections),
//         the edge length to coarsen to and a distance bound.
// Output: the simplified surface, or std::nullopt when simplifying did not give
//         a surface that is still closed, manifold and free of self-intersections
//         (then the caller keeps the original).
// Edges shorter than `target_edge` are collapsed, shortest first, to their
// midpoint, unless the new vertex would lie farther than `max_distance` from the
// original surface (closest-point distance on an AABB tree) or a face normal would turn by
// more than 90 degrees (Bounded_normal_change_filter). The bound is on
// vertices: a face between them may cut a chord through a curved part, by
// about edge^2 / (8 x radius of curvature).
#include <optional>

#include "mesh/meshes.h"

namespace hexsweep {

std::optional<SurfaceMesh> simplify_surface(const SurfaceMesh& surface, double target_edge, double max_distance);

}  // namespace hexsweep
