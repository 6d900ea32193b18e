#pragma once
// The same five-patch layout numbered from another corner.
//
//   SliceLayout rotate_layout(layout, q)
//     The layout with corner p_q as its new p_0 (q = 0..3, taken mod 4): new
//     corners p'_c = p_(c+q), resolution (n_v, n_u) for odd q. Positions,
//     quads and orientation are unchanged; only the numbering moves. A
//     bifurcation splits a layout along its columns (constant i), so a layout
//     that must split across its rows is first rotated by one quarter.
//   std::vector<int> rotated_vertex_ids(resolution, q)
//     new id -> old id for that renumbering.
#include <vector>

#include "skeleton2d/slice_layout.h"

namespace hexsweep {

std::vector<int> rotated_vertex_ids(const LayoutResolution& resolution, int q);
SliceLayout rotate_layout(const SliceLayout& layout, int q);

}  // namespace hexsweep
