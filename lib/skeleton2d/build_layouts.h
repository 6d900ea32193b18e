#pragma once
// Stage 6-7 entry point: the quad layouts of all disk slices of one sweep.
//
//   std::vector<SliceLayout> build_layouts(sweep, config, stats)
//     sweep: the disk slices of ONE sweep ordered by u (one disk per level, as
//     from extract_level_sets + flatten, components picked by the caller).
//     1. per slice, in parallel (TBB): boundary curve, medial axis, Algorithm 1;
//     2. resolution: config.resolution if set (n_u > 0), else
//        choose_layout_resolution(sweep, config.target_edge);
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
#include "slice/slice.h"

namespace hexsweep {

struct LayoutConfig {
  CornerConfig corners;     // medial axis + Algorithm 1
  ChainConfig chains;       // epsilon, SVDSA rounds
  FivePatchConfig patches;  // contour ratio, patch maps
  LayoutResolution resolution{0, 0, 0};  // n_u = 0: choose from target_edge
  double target_edge = 0;   // 3D cell size for the automatic resolution (<= 0: automatic)
  bool keep_diagnostics = true;  // fill LayoutStats::slices / chains
  // A slice whose five-patch layout cannot be built (a patch boundary that
  // intersects itself on a very non-convex slice) is dropped from the result
  // and listed in LayoutStats::dropped, as long as at most a tenth of the
  // slices and no more than 3 consecutive ones fail: the dense slices are
  // resampled into hex layers anyway. false: any failure throws.
  bool drop_failed_slices = true;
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
  int two_ends = 0, pca_box = 0, matched_previous = 0;
  int contour_lowered = 0;
  int folded_quads = 0, degenerate_quads_3d = 0, flipped_map_triangles = 0;
  double min_quad_area_uv = 0;
  double seconds_corners = 0, seconds_matching = 0, seconds_layouts = 0;
  std::vector<DroppedSlice> dropped;   // slices left out of the result (drop_failed_slices)
};

LayoutResolution choose_layout_resolution(const std::vector<SliceComponent>& slices, double target_edge);

// The drop_failed_slices rule: slices whose layout failed (nonzero entries, in
// sweep order) may be left out when they are at most a tenth of all slices, no
// more than 3 in a row, and not all of them.
bool can_leave_out(const std::vector<char>& failed);

std::vector<SliceLayout> build_layouts(const std::vector<SliceComponent>& sweep, const LayoutConfig& config,
                                       LayoutStats* stats = nullptr);

}  // namespace hexsweep
