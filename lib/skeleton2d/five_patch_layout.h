#pragma once
// The five-patch quad layout of one flattened disk slice (paper §4.3, §6),
// numbered by layout_topology(resolution) (see layout_topology.h).
//
// Given the four (matched, smoothed) boundary corners p_c:
// - inner structure (inner_structure.h): contour at d = ratio d_m, q_c, connectors;
// - boundary ring (r = n_ring): boundary piece p_c -> p_c+1 at equal arc length
//   (n_u cells for c = 0, 2, n_v for c = 1, 3); 3D exactly on the slice boundary;
// - perimeter (r = 0): contour piece q_c -> q_c+1 at the same fractions;
// - connectors (k = k_c): p_c -> q_c at equal arc length;
// - patch interiors: Floater mean value map of each patch onto its rectangle
//   (patch_map.h): Q onto [0,n_u] x [0,n_v], ring patch c+1 onto
//   [0, n_side] x [0, n_ring] (x along the boundary from corner c, y = n_ring - r);
// - quality-monotone smoothing of all non-boundary vertices in uv (see
//   FivePatchConfig::smoothing_rounds); boundary vertices never move;
// - every uv point goes to 3D through the flattening (uv_locator.h).
// Shared sides and corners are the same vertices by construction.
//
//   SliceLayout five_patch_layout(slice, curve, corners, resolution, config, info)
//   Throws TopologyError when a patch cannot be built (e.g. self-intersecting sides).
#include <array>
#include <vector>

#include "skeleton2d/boundary_curve.h"
#include "skeleton2d/inner_structure.h"
#include "skeleton2d/patch_map.h"
#include "skeleton2d/slice_layout.h"

namespace hexsweep {

struct FivePatchConfig {
  InnerConfig inner;
  double patch_spacing_ratio = 1.0 / 48;  // patch triangulation edge / patch perimeter
  // Quality-monotone smoothing rounds in uv after the patch maps (0: off). The
  // contour is smooth, so Q's corners q_c start at ~180 degrees (three quads
  // share q_c: ideally ~120 each); each vertex not on the slice boundary moves to
  // its neighbours' average (Gauss-Seidel, or half of that step) only if the
  // smallest corner sine of its quads does not decrease.
  int smoothing_rounds = 10;
};

// Per-slice diagnostics of the layout.
struct SliceLayoutInfo {
  InnerStructure inner;
  double min_quad_area_uv = 0;      // smallest signed quad area (uv); > 0 means no fold
  double min_corner_cross_uv = 0;   // smallest corner cross product over quads, relative to
                                    // the quad's area (> 0: every quad convex)
  double min_corner_sine_uv = 0;    // smallest sine of a quad corner angle (uv), after smoothing
  double min_corner_sine_before = 0;  // the same before smoothing
  int folded_quads = 0;             // signed uv area <= 0
  int degenerate_quads_3d = 0;      // 3D area below 1e-12 * (slice size)^2
  int flipped_map_triangles = 0;    // over the five patch maps (should be 0)
  int unlocated_points = 0;
};

SliceLayout five_patch_layout(const SliceComponent& slice, const BoundaryCurve& curve,
                              const std::array<BoundaryPoint, 4>& corners, const LayoutResolution& resolution,
                              const FivePatchConfig& config, SliceLayoutInfo* info = nullptr);

// Quality-monotone smoothing of a layout in uv: each vertex not `fixed` moves
// to its quad neighbours' average (or half / a quarter of the way) only if the
// smallest corner sine of its quads does not decrease; `rounds` Gauss-Seidel sweeps.
void smooth_layout_uv(const LayoutTopology& T, Eigen::MatrixX2d& uv, const std::vector<char>& fixed, int rounds);

// The boundary ring (r = n_ring) of layout L: side c from corner p_c to p_c+1
// at equal arc length (n_u cells for c = 0, 2, n_v for c = 1, 3), uv and 3D
// exactly on the slice boundary; marks those vertices in on_boundary.
void place_boundary_ring(const BoundaryCurve& curve, const std::array<BoundaryPoint, 4>& p, const LayoutTopology& T,
                         SliceLayout& L, std::vector<char>& on_boundary);

// Quad checks on a finished layout (uv signed areas and 3D areas).
void check_layout_quads(const SliceLayout& layout, SliceLayoutInfo& info);

}  // namespace hexsweep
