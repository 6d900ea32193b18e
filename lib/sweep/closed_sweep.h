#pragma once
// A sweep that closes on itself around a cut (docs/config.md, "cuts"): the
// slices run from one side of the cut disk around the handle to its other
// side, so the last layout and the first lie on either side of one disk.
//
//   int closing_rotation(first, last)
//     The quarter turn q (0..3) for which the first layout's corners,
//     renumbered from p_q, best meet the last layout's corner for corner: the
//     smallest sum of distances between the corners c_k of `last` and
//     c_(k+q) of `first`. The corners are carried slice by slice around the
//     loop, so they may come back turned.
//   void append_closing_layout(chain, closing, config)
//     Appends `closing` (the layout the chain closes onto, already renumbered
//     by closing_rotation) after the last layout of `chain`, whose resolution
//     it must have. The corners come back a little off where they started:
//     the last layout meets `closing` turned by some amount t (beyond the step
//     between consecutive slices). Joined directly, one hex layer would take
//     all of that twist; instead the last layouts within about t / 0.3 cells
//     of the end are left out (never more than half the chain), so the
//     resampled layers blend it in, each shearing by at most about 0.3 of a
//     cell.
//   std::vector<int> merge_vertices(hexes, from, to)
//     Vertex from[k] of hexes.mesh becomes to[k] (positions averaged: the two
//     copies coincide up to the in-slice smoothing), the `from` vertices are
//     removed and the rest renumbered in order; returns old id -> new id
//     (-1 for removed ones). vertex_label and corner_vertices follow (labels
//     of `to` are kept). Preconditions: from and to of one size, no vertex in
//     both, the from ids distinct.
//   SweepHexes assemble_closed_chain(chain, config)
//     The hexes of one chain closed into a ring: the first layout, renumbered
//     by closing_rotation, is appended after the last (append_closing_layout),
//     the chain is joined as an open chain (assemble_chain with both ends
//     open: no caps, no padding), and the last layer's vertices are merged
//     into the first layer's, so the result is one conforming mesh without a
//     seam. seam_faces are the quads of the merged layer (the cut) and of the
//     layers a third and two thirds round, block boundaries for
//     compute_base_complex: a block closed on itself would have its first and
//     last grid layers on the same vertices (faces with coincident corners),
//     and with two seams two block edges would join the same two corners,
//     which MFEM's NURBS topology (edges identified by their end vertices)
//     cannot hold; so each ring of the layout is three cuboid blocks.
//     seam_rotation is the quarter turns. Needs n_w >= 6 (else ConfigError).
//   Throws TopologyError when the rotation swaps n_u and n_v of a layout with
//   n_u != n_v (the caller rebuilds the layouts with n_u = n_v), or for a chain
//   of fewer than two layouts.
// Branching sweeps with cuts close the same way between two branches
// (branching_sweep.h).
#include <array>
#include <vector>

#include "skeleton2d/slice_layout.h"
#include "sweep/assemble_hexes.h"

namespace hexsweep {

int closing_rotation(const std::array<Vec3, 4>& first, const std::array<Vec3, 4>& last);

void append_closing_layout(std::vector<SliceLayout>& chain, SliceLayout closing,
                           const AssembleConfig& config);

std::vector<int> merge_vertices(SweepHexes& hexes, const std::vector<int>& from, const std::vector<int>& to);

SweepHexes assemble_closed_chain(std::vector<SliceLayout> chain, const AssembleConfig& config = {});

}  // namespace hexsweep
