#pragma once
// The hexes of one bifurcation (paper §5.1, Fig. 6): the layout W of the
// disk before a split (or after a merge) is cut along n - 1 of its columns
// i = s_1 < ... < s_n-1 into the layouts of the n disks on the other side.
//
// Part m (0-based, in order along W's i) has resolution (s_m+1 - s_m, n_v,
// n_ring); its quads are W's quads between the cuts, except the ring patch on
// each side that faces a neighbour part (side 1 towards part m + 1, side 3
// towards part m - 1): that "crotch" ring has no counterpart in W. Between
// two parts stands the saddle patch ("arch") of the cut s: an n_v x n_ring
// quad grid whose bottom row is W's column s (pushed back into W's branch by
// half a layer, which removes the degenerate straight corners the paper
// mentions), whose sides are W's ring columns at s (ending on the surface at
// R0 and R1), and whose top row lies on the surface where rays from the
// column along the sweep leave the volume (the separatrix across the saddle).
// Interior points: Coons interpolation of the four sides.
//
// Hexes (`layers` = K of them along the sweep): each W quad is joined to its
// part quad through K - 1 interpolated layers (the cut columns are doubled, so
// the two sheets above a cut belong to different parts), and each crotch quad
// of a part is joined to the arch quad it faces. The result is conforming:
// the crotch stacks share their sides with the neighbouring W-to-part stacks
// and their bottoms (the arch) with the crotch stack of the other part. The
// surface points R0, R1 become valence-6 boundary nodes as in the paper.
//
// Valence-5 variant (paper §5, Fig. 8; `bridge` > 0): the parts are cut
// `bridge` columns apart, s_L = s and s_R = s + bridge. Every W column from
// s_L to s_R gets an arch (their top rows spread over the web between the
// parts), the crotch stacks of the two parts face the outermost arches, and
// the hexes between consecutive arches form a bridge block whose bottom is
// W's strip between the cuts (inner quads and both ring strips) and whose top
// is the web. Each valence-6 node R0 (R1) splits into two valence-5 nodes,
// one per outermost arch. W's n_u is then the parts' sum plus `bridge` per cut.
// Node order follows layer k -> k + 1 from W; the caller orients the whole mesh
// consistently afterwards (orient_hexes.h).
#include <array>
#include <vector>

#include "geometry/surface_projector.h"
#include "skeleton2d/layout_topology.h"

namespace hexsweep {

struct JunctionLayout {
  LayoutResolution resolution;  // in the junction's numbering
  std::vector<int> vertex;      // layout vertex id (that numbering) -> mesh vertex id
};

struct JunctionSpec {
  JunctionLayout whole;
  std::vector<int> whole_inward;     // per whole vertex: the mesh vertex one layer into W's branch
  std::vector<JunctionLayout> parts; // along W's i; n_v and n_ring equal W's, n_u summing to W's
  int layers = 1;
  int bridge = 0;  // W columns between the two parts at each cut: 0 basic, >= 1 valence-5 (Fig. 8)
};

// A saddle patch ("arch") as add_junction built it. grid(r, i) is the mesh
// vertex at ring row r = 0..n_ring (0: W's column s, pushed back into W's
// branch; n_ring: on the surface, the separatrix across the saddle) and
// column i = 0..n_v (0 and n_v: W's ring columns, ending at R0 and R1).
// cut: between parts cut and cut + 1; arch: 0 in the basic style, 0..bridge
// across the bridge in the valence-5 one. event: set by the caller
// (branching_sweep: the index into its events; -1 here).
struct SaddlePatch {
  int event = -1, cut = 0, arch = 0;
  Eigen::MatrixXi grid;
};

struct JunctionStats {
  int hexes = 0, crotch_hexes = 0, bridge_hexes = 0, new_vertices = 0, ray_misses = 0;
};

// Appends the junction's new vertices to V (moving W's cut columns back by half
// a layer) and its hexes to H and hex_patch (7: W-to-part stacks, 8: crotch
// stacks, 9: bridges), and, when `saddle_patches` is not null, its saddle
// patches (cut by cut, arch by arch) to it. Preconditions: the mesh vertex ids
// in `spec` index V; `projector` built on the closed surface. Throws
// InternalError on inconsistent sizes.
JunctionStats add_junction(const JunctionSpec& spec, const SurfaceProjector& projector, std::vector<Vec3>& V,
                           std::vector<std::array<int, 8>>& H, std::vector<int>& hex_patch,
                           std::vector<SaddlePatch>* saddle_patches = nullptr);

}  // namespace hexsweep
