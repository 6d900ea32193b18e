#pragma once
// CGAL self-intersection test behind a plain interface (CGAL stays in the .cpp).
#include <utility>

#include "mesh/meshes.h"

namespace hexsweep {

// Precondition: `m` is a manifold, consistently oriented triangle mesh.
// Returns true if two faces intersect other than in a shared edge or vertex;
// then `pair` (if given) receives one intersecting pair of face indices.
bool surface_self_intersects(const SurfaceMesh& m, std::pair<int, int>* pair = nullptr);

}  // namespace hexsweep
