#pragma once
// Resolves the sweep config's selectors to Dirichlet vertex sets of the tet mesh.
#include <string>
#include <vector>

#include "field/cut_tets.h"
#include "field/sweep_config.h"
#include "mesh/meshes.h"

namespace hexsweep {

struct SweepConstraints {
  std::vector<int> min_vertices, max_vertices;  // tet-vertex ids, sorted, disjoint
  // Automatic default only: the tet vertices at the two ends of the geodesic
  // diameter of each boundary component (else empty).
  std::vector<int> diameter_ends;
  std::string description;  // one line for logs/summary
  // One line per min/max patch trimmed to its outer cap (trim_regions.h).
  std::vector<std::string> notes;
};

// Selects tet-mesh vertices for one selector. Input-surface vertices are chosen
// by the selector's rule (input numbering) and mapped by tet.input_vertex; for
// ball and halfspace, tet-mesh boundary vertices (vertex_surface_triangle >= 0,
// e.g. TetGen's surface Steiner points) in the region are added too, so a
// region is resolved at tet resolution. "all" intersects its children's tet
// vertex sets. Throws ConfigError (naming config.source and the selector path)
// for out-of-range vertex indices. Result sorted and unique.
// `file_vertex` (optional): for every vertex of `surface`, its row in the input
// file (ValidatedSurface::input_vertex), for when validation renumbered the
// vertices; "vertices" selectors use file rows. Empty: identity.
std::vector<int> select_tet_vertices(const Selector& selector, const SurfaceMesh& surface,
                                     const TetMesh& tet, const std::string& source,
                                     const Eigen::VectorXi& file_vertex = Eigen::VectorXi());

// Resolves the whole config. Automatic default (config.automatic()): on every
// connected component of the tet mesh's boundary surface (its boundary faces:
// the input surface at tet resolution), two Dijkstra passes along edges (from
// the component's first vertex to the farthest vertex a, from a to the farthest
// vertex b) give the geodesic diameter a-b; the minimum is the set of boundary
// vertices within geodesic distance config.automatic_radius (default 2%) of the bounding-box diagonal of a (a
// connected patch, always including a), the maximum likewise around b.
// Then, with config.trim_regions, every min and max patch that bulges more
// than 1.5 times the disk its rim spans is trimmed to its largest outer cap
// within 1.1 times (field/trim_regions.h), and `notes` says so.
// Throws ConfigError when a selector selects no vertex, when min and max share a
// vertex, or when a connected component of the tet mesh lacks a min or a max
// vertex (u would be constant or undefined there).
// `cuts` (cut_tets.h, on this `tet`): each cut's low side joins the minimum and
// its high side the maximum; a volume component that then lacks one of them
// is reported as a cut that does not separate a handle when a cut touches it.
SweepConstraints resolve_constraints(const SweepConfig& config, const SurfaceMesh& surface,
                                     const TetMesh& tet, const Eigen::VectorXi& file_vertex = Eigen::VectorXi(),
                                     const std::vector<CutSide>& cuts = {});

// Geodesic distances along the edges of `surface` from `sources` (Dijkstra);
// unreachable vertices get +infinity.
std::vector<double> surface_edge_distances(const SurfaceMesh& surface, const std::vector<int>& sources);

}  // namespace hexsweep
