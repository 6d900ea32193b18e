#pragma once
// A sweep that closes on itself around a cut (docs/config.md, "cuts"): the
// slices run from one side of the cut disk around the handle to its other
// side, so the last layout and the first lie on either side of one disk.
//
//   int closing_rotation(first, last)
//     The quarter turn q (0..3) for which rotate_layout(first, q) best meets
//     `last` corner for corner: the smallest sum of distances between the
//     boundary corners p_c of `last` and p_(c+q) of `first`. The corners are
//     carried slice by slice around the loop, so they may come back turned.
//   SweepHexes assemble_closed_chain(chain, config)
//     The hexes of the chain closed into a ring: the first layout, renumbered
//     by closing_rotation, is appended after the last (the last layouts within
//     about t / 0.3 cells of the end left out, t the amount the corners come
//     back turned, so the resampled layers take the turn over several layers
//     rather than all in one), the chain is resampled
//     and joined as an open chain (assemble_chain with both ends open: no
//     caps, no padding), and the last layer's vertices are merged into the
//     first layer's (positions averaged; they coincide up to the in-slice
//     smoothing), so the result is one conforming mesh without a seam.
//     seam_faces are the quads of the merged layer (the cut) and of the layers
//     a third and two thirds round, block boundaries for compute_base_complex:
//     a block closed on itself would have its first and last grid layers on
//     the same vertices (faces with coincident corners), and with two seams two
//     block edges would join the same two corners, which MFEM's NURBS topology
//     (edges identified by their end vertices) cannot hold; so each ring of the
//     layout is three cuboid blocks. seam_rotation is the quarter turns.
//     Needs n_w >= 6 (else ConfigError).
//   Throws TopologyError when the rotation swaps n_u and n_v of a layout with
//   n_u != n_v (the caller rebuilds the layouts with n_u = n_v), or for a chain
//   of fewer than two layouts.
#include <vector>

#include "skeleton2d/slice_layout.h"
#include "sweep/assemble_hexes.h"

namespace hexsweep {

int closing_rotation(const SliceLayout& first, const SliceLayout& last);

SweepHexes assemble_closed_chain(std::vector<SliceLayout> chain, const AssembleConfig& config = {});

}  // namespace hexsweep
