#pragma once
// Level sets of the sweep field by marching tetrahedra (paper §3.2).
#include <vector>

#include <Eigen/Core>

#include "mesh/meshes.h"
#include "slice/slice.h"

namespace hexsweep {

// The N uniform iso values (k + 0.5) / N, k = 0..N-1: evenly spaced, strictly
// inside (0, 1), so no level passes through a Dirichlet vertex (u = 0 or 1).
std::vector<double> uniform_level_values(int n);

// `values` (sorted) with every value closer than `margin` to one of `avoid`
// moved to that value +- margin, on the side it was on: a slice that passes
// just above or below a saddle cuts the tets around the saddle, which still
// join the disks that separate there, so the sweep graph would see them as
// joined across the slab next to it. Values stay sorted; a value pushed
// into another's neighbourhood is pushed on until it is clear or passes 1.
std::vector<double> level_values_clear_of(std::vector<double> values, const std::vector<double>& avoid,
                                          double margin);

// The levels a sweep uses: the n uniform values kept a third of their spacing
// clear of every saddle value (level_values_clear_of).
std::vector<double> sweep_level_values(int n, const std::vector<double>& saddle_values);

// Extracts the level sets u = values[k] (values sorted ascending), in parallel
// over levels (TBB). A level that lies within 1e-6 of some vertex value is moved
// by a multiple of 2.5e-6 (at most 5e-5) to the nearest tie-free value, so no
// slice has near-degenerate triangles; LevelSet::value is the value used.
// Tie-breaking: a tet vertex counts as above the level iff
// u >= value (the symbolic perturbation value - epsilon); a tet is cut iff it has
// vertices on both sides. Each cut tet gives one triangle (1|3 split) or two
// (2|2 split, the shorter diagonal); slice vertices are shared per tet edge, so
// each level set is a conforming triangle mesh.
// Per slice vertex: edge = (below, above) tet vertices, t in (0, 1],
// V = (1 - t) X(below) + t X(above). Per triangle: the tet it came from.
// Triangles are oriented so their normal points along grad u (towards the
// above vertices). Each level set is split into connected components (numbered
// by their first triangle in tet order); per component the boundary loops are
// traced along the triangles' orientation, longest first, and is_disk set (one
// loop and Euler characteristic 1). No flattening here (flatten.h).
std::vector<LevelSet> extract_level_sets(const TetMesh& tet, const Eigen::VectorXd& u,
                                         const std::vector<double>& values);

// Convenience: extract_level_sets(tet, u, uniform_level_values(n)).
std::vector<LevelSet> extract_level_sets(const TetMesh& tet, const Eigen::VectorXd& u, int n);

// Throws TopologyError for the first non-disk component: the message names the
// slice index, its value, the component's centroid, its boundary loops and Euler
// characteristic, and suggests other constraints or --allow-holes.
void require_disk_slices(const std::vector<LevelSet>& levels);

// Euler characteristic V - E + F of a component.
int euler_characteristic(const SliceComponent& c);

}  // namespace hexsweep
