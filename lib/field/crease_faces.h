#pragma once
// Faces of a surface bounded by its creases: the regions a CAD model's flat
// (or gently curved) end faces are, for the `face` selector (docs/config.md)
// and the automatic "end faces" design (sweep/automatic_candidates.h).
//
//   crease_face(surface, triangle, feature_angle) -> triangle ids
//     The triangles reachable from `triangle` across edges whose dihedral
//     angle (between the two triangles' normals, 0 on a flat surface) is at
//     most feature_angle degrees. On a box it is one side; on a smooth
//     surface with no crease, every triangle of the component.
//   nearest_triangle(surface, point) -> the triangle closest to `point`
//     (exact point-triangle distance; ties: lowest id), -1 without triangles.
//   crease_faces_at(surface, vertex, feature_angle) -> the distinct crease
//     faces of the triangles around `vertex` (one at a smooth vertex, three at
//     a box corner), each as sorted triangle ids.
//   (triangle_area, triangles_area: mesh/triangle_adjacency.h, included here.)
//   distance_to_triangle(surface, triangle, point) -> exact distance.
//
// Preconditions: an edge-manifold triangle surface (validated input);
// 0 < feature_angle < 180. Degenerate triangles (zero normal) join no face
// but their own.
#include <vector>

#include "mesh/meshes.h"
#include "mesh/triangle_adjacency.h"

namespace hexsweep {

std::vector<int> crease_face(const SurfaceMesh& surface, int triangle, double feature_angle_deg);

int nearest_triangle(const SurfaceMesh& surface, const Vec3& point);

std::vector<std::vector<int>> crease_faces_at(const SurfaceMesh& surface, int vertex,
                                              double feature_angle_deg);

double distance_to_triangle(const SurfaceMesh& surface, int triangle, const Vec3& point);

}  // namespace hexsweep
