#pragma once
// A slice layout carried from one slice to the next instead of computed anew
// (robust core, issue 12): consecutive layouts then agree by construction,
// and a slice whose own five-patch layout fails still gets one.
//
//   SliceLayout transport_layout(from, slice, curve, corners, config, info)
//     from:    a finished layout on a neighbouring slice (same sweep);
//     slice, curve: the flattened disk slice to carry it to and its boundary;
//     corners: the slice's four boundary corners p_c (matched along the sweep).
//   1. every vertex of `from` goes to the closest point of `slice` (the flow of
//      grad u between close level sets is normal to them), read in the slice's
//      flattened domain uv;
//   2. the boundary ring is placed on the slice boundary between the corners
//      exactly as five_patch_layout places it (place_boundary_ring);
//   3. the boundary's displacement (2 minus 1) is spread over the interior by a
//      harmonic (graph Laplacian) interpolation on the layout's quad graph, so
//      the interior follows the new boundary without folding where the change
//      is small;
//   4. quality-monotone smoothing in uv (smooth_layout_uv), then 3D through
//      the flattening.
//   Throws TopologyError when the carried layout folds (a quad with signed uv
//   area <= 0): the two slices are too different to carry one onto the other.
#include <array>

#include "skeleton2d/boundary_curve.h"
#include "skeleton2d/five_patch_layout.h"
#include "skeleton2d/slice_layout.h"

namespace hexsweep {

SliceLayout transport_layout(const SliceLayout& from, const SliceComponent& slice, const BoundaryCurve& curve,
                             const std::array<BoundaryPoint, 4>& corners, const FivePatchConfig& config,
                             SliceLayoutInfo* info = nullptr);

}  // namespace hexsweep
