#pragma once
// Resolution along the sweep (paper §6, "we merge hex elements that are in two
// neighboring levels to keep an approximate regular aspect ratio"): the dense
// chain of slice layouts is parameterised by arc length and resampled at
// n_W + 1 equally spaced positions, interpolating between neighbouring layouts,
// so layers are evenly thick in space even where u crowds or spreads, and
// thinner where the slices' cells shrink (graded_arc_length).
#include <vector>

#include "skeleton2d/slice_layout.h"

namespace hexsweep {

// Mean distance between corresponding vertices of two layouts of one numbering:
// the arc-length increment of the sweep between them.
double layout_distance(const SliceLayout& a, const SliceLayout& b);

// Mean length of the quad edges of a layout (its in-slice element size).
double mean_layout_edge(const SliceLayout& layout);

// Cumulative arc length per layout of an ordered chain (first entry 0).
std::vector<double> chain_arc_length(const std::vector<SliceLayout>& chain);

// Arc length graded by the in-slice size: where a layout's cells are smaller
// than 1/1.5 of the chain's mean size h (a tip, where the slices shrink to a
// point), the arc length counts h / (1.5 h_local) times, so equally spaced
// samples of it give layers at most 1.5 times thicker than the cells are wide
// there; elsewhere it is the arc length itself. Without this, the last layers at a tip stay as thick
// as in the middle of the sweep while their cells shrink, and fold.
std::vector<double> graded_arc_length(const std::vector<SliceLayout>& chain);

// Number of layers giving layer thickness ~ scale * mean in-slice edge length
// (averaged over the chain; graded_arc_length where the cells are smaller); at
// least 1. Precondition: chain not empty.
int default_layer_count(const std::vector<SliceLayout>& chain, double scale = 1.0);

// n_w + 1 layouts at equal graded arc-length spacing (above) from the first to the last layout
// of `chain`, each a linear blend of the two chain layouts around it (V, uv,
// corners and value). The first and last are copies of the chain's ends.
// Preconditions: chain not empty, one resolution, n_w >= 1.
std::vector<SliceLayout> resample_layouts(const std::vector<SliceLayout>& chain, int n_w);

}  // namespace hexsweep
