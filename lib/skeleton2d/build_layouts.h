#pragma once
// Stage 6-7 entry point: the quad layouts of all disk slices of one sweep.
//
//   std::vector<SliceLayout> build_layouts(sweep, config, stats)
//     sweep: the disk slices of ONE sweep ordered by u (one disk per level, as
//     from extract_level_sets + flatten, components picked by the caller).
//     1. per slice, in parallel (TBB): boundary curve, medial axis, Algorithm 1;
//     2. resolution: config.resolution if set (n_u > 0), else
//        choose_layout_resolution(sweep, config.target_edge) for the matching
//        and, after it, resolution_from_corners on the matched corners;
//     3. sequential matching along the sweep + SVDSA (corner_chains.h);
//     4. per slice, in parallel: inner structure + five-patch layout.
//     Every returned layout has the same resolution (identical connectivity);
//     quad k of layout i and quad k of layout i+1 form hex k of that layer.
//   Throws TopologyError naming the slice when a slice is not a flattened disk
//   or a patch cannot be built (beyond what drop_failed_slices allows; then
//   the result has fewer layouts than `sweep`, each naming its slice in `level`).
//
//   LayoutResolution choose_layout_resolution(slices, target_edge)
//     Roughly square cells of edge target_edge (3D): each slice is modelled as a
//     rectangle a x b with the slice's 3D perimeter and area; the ring depth is
//     d ~ b / 6 (the d_m / 3 contour of a rectangle), n_u ~ (a - d) / h,
//     n_v ~ (b - d) / h, n_ring ~ d / h, using the median a, b over the slices.
//     n_u >= n_v always. target_edge <= 0: sqrt(median area) / 8.
#include <string>
#include <vector>

#include "skeleton2d/corner_chains.h"
#include "skeleton2d/corners.h"
#include "skeleton2d/five_patch_layout.h"
#include "skeleton2d/slice_layout.h"
#include "skeleton2d/transport_layout.h"
#include "slice/slice.h"

namespace hexsweep {

struct LayoutConfig {
  CornerConfig corners;     // medial axis + Algorithm 1
  ChainConfig chains;       // epsilon, SVDSA rounds
  FivePatchConfig patches;  // contour ratio, patch maps
  LayoutResolution resolution{0, 0, 0};  // n_u = 0: choose from target_edge
  double target_edge = 0;   // 3D cell size for the automatic resolution (<= 0: automatic)
  // With an automatic resolution: cells along side 0/2 (n_u) or 1/3 (n_v) of
  // the layout given by the user (0: automatic); a given n_v scales the ring
  // depth n_ring with it.
  int override_u = 0, override_v = 0;
  bool keep_diagnostics = true;  // fill LayoutStats::slices / chains
  // A slice whose five-patch layout cannot be built (a patch boundary that
  // intersects itself on a very non-convex slice) is dropped from the result
  // and listed in LayoutStats::dropped, as long as at most a tenth of the
  // slices and no more than 3 consecutive ones fail: the dense slices are
  // resampled into hex layers anyway. false: any failure throws.
  bool drop_failed_slices = true;
  // How the layouts of consecutive slices are related (transport_layout.h):
  //  independent: each slice gets its own five-patch layout; a slice whose
  //    layout fails gets its neighbour's carried onto it instead (and is left
  //    out only when that fails too);
  //  transported: the five-patch layout of the slice nearest the middle of the
  //    sweep is carried slice by slice to both ends, so consecutive layouts
  //    agree by construction (a slice the carry fails on gets its own layout,
  //    and the carry restarts from it).
  enum class Mode { independent, transported } mode = Mode::independent;
};

struct DroppedSlice {
  int level = -1;      // SliceComponent::level
  std::string reason;  // the error the layout gave
};

struct LayoutStats {
  LayoutResolution resolution;
  CornerChains chains;                 // raw / matched / smoothed corners
  std::vector<SliceCorners> corners;   // per-slice Algorithm 1 output
  std::vector<MedialAxis> medial;      // per-slice medial axes (if keep_diagnostics)
  std::vector<SliceLayoutInfo> slices; // per-slice layout checks
  int two_ends = 0, pca_box = 0, matched_previous = 0;  // pca_box counts "arc-spread" too
  int contour_lowered = 0;
  int folded_quads = 0, degenerate_quads_3d = 0, flipped_map_triangles = 0;
  double min_quad_area_uv = 0;
  double seconds_corners = 0, seconds_matching = 0, seconds_layouts = 0;
  std::vector<DroppedSlice> dropped;   // slices left out of the result (drop_failed_slices)
  std::vector<int> repaired;           // levels whose own layout failed and were carried from a neighbour
  int transported = 0;                 // layouts carried from their neighbour (either mode)
};

LayoutResolution choose_layout_resolution(const std::vector<SliceComponent>& slices, double target_edge);

// 3D area of a slice's triangles.
double slice_area(const SliceComponent& slice);

// Median slice_area over the components that are not degenerate (at least
// 1e-6 x the largest): the default cell size is its square root over the
// cells across. CGAL's camel (repaired, an extremity design) had three
// branches of 125-178 components of about 1e-12 square units (sides of 1e-6,
// against 0.03 for a leg); as part of the median they made the edge 6e-7 and
// the layouts 22190 x 59387 cells, and the run crashed allocating them.
// 0 for no slices.
double median_slice_area(const std::vector<SliceComponent>& slices);

//   LayoutResolution resolution_from_corners(curves, corners, target_edge)
//     Square cells of edge target_edge from the layout's own sides: per slice
//     the 3D arc lengths of the four boundary sides between the matched
//     corners; s_u = median of (side 0 + side 2) / 2, s_v likewise for sides
//     1 and 3, ring depth d = min(s_u, s_v) / 6, n_u ~ (s_u - d) / h,
//     n_v ~ (s_v - d) / h, n_ring ~ d / h. Unlike the rectangle model of
//     choose_layout_resolution (which reads a 2:1 ellipse as a square) this
//     sees the sides the cells are laid along. n_v may exceed n_u.
LayoutResolution resolution_from_corners(const std::vector<BoundaryCurve>& curves,
                                         const std::vector<std::array<BoundaryPoint, 4>>& corners, double target_edge);

// 3D arc lengths of the four boundary sides p_c -> p_c+1 (CCW).
std::array<double, 4> side_lengths_3d(const BoundaryCurve& curve, const std::array<BoundaryPoint, 4>& corners);

// The drop_failed_slices rule: slices whose layout failed (nonzero entries, in
// sweep order) may be left out when they are at most a tenth of all slices, no
// more than 3 in a row, and not all of them.
bool can_leave_out(const std::vector<char>& failed);

std::vector<SliceLayout> build_layouts(const std::vector<SliceComponent>& sweep, const LayoutConfig& config,
                                       LayoutStats* stats = nullptr);

// build_layouts in its two phases, for sweeps whose resolution is decided
// elsewhere (a branching sweep's sizes must agree across its bifurcations):
//   match_sweep_corners: steps 1 and 3 (boundary curves, Algorithm 1, matching
//     and SVDSA); fills stats.corners, medial, chains, seconds_corners/matching;
//   sweep_resolution: step 2 (config.resolution if set, else from the matched
//     corners with cell size sweep_cell_size);
//   layouts_from_corners: step 4 with the given resolution, and the repair or
//     leave-out of failed slices; fills the rest of corners.stats.
struct SweepCorners {
  std::vector<BoundaryCurve> curves;  // per slice
  LayoutStats stats;
};
SweepCorners match_sweep_corners(const std::vector<SliceComponent>& sweep, const LayoutConfig& config);
double sweep_cell_size(const std::vector<SliceComponent>& sweep, const LayoutConfig& config);
LayoutResolution sweep_resolution(const std::vector<SliceComponent>& sweep, const SweepCorners& corners,
                                  const LayoutConfig& config);
std::vector<SliceLayout> layouts_from_corners(const std::vector<SliceComponent>& sweep, SweepCorners& corners,
                                              const LayoutResolution& resolution, const LayoutConfig& config);

}  // namespace hexsweep
