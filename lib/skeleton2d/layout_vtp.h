#pragma once
// VTK poly data output of slice layouts (for `hexsweep slices ... --layout`).
//
//   write_layouts_vtp(dir, layouts, stats, slices)
//     dir/layout_<level>_<component>.vtp per layout: the quads (cell data
//       "patch" 0..4, "kind" 3), the four boundary corners p_c and inner corners
//       q_c as vertex cells ("kind" 0 / 1, "corner" c), and, when stats and
//       slices are given, the kept medial axis as lines ("kind" 2) mapped to 3D;
//       point data "label" = (patch, i, j) from layout_topology (-1 for medial
//       points), "uv" = flattened coordinates.
//     dir/<corners_file> (needs stats; default corners.vtp): the four corner chains as polylines over
//       the slices, raw (per-slice extraction) and smoothed (after matching and
//       SVDSA); cell data "chain" 0..3 and "smoothed" 0/1.
//   dir must exist. Files are written atomically (OutputError on failure).
#include <string>
#include <vector>

#include "skeleton2d/build_layouts.h"

namespace hexsweep {

void write_layouts_vtp(const std::string& dir, const std::vector<SliceLayout>& layouts,
                       const LayoutStats* stats = nullptr,
                       const std::vector<SliceComponent>* slices = nullptr,
                       const std::string& corners_file = "corners.vtp");

}  // namespace hexsweep
