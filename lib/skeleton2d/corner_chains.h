#pragma once
// Corner matching along the sweep and SVDSA smoothing (paper §4.2, Algorithms 1-2).
//
// Matching is sequential over the slices of one sweep (ordered by u):
// - slice 0: its own corners; if long_side_first, cyclically shifted by one when
//   needed so that pieces p0->p1 and p2->p3 are the longer pair (they get n_u cells).
// - slice i > 0 with lambda_i < epsilon, or whose own corners are the
//   arc-length spread ("arc-spread": the two-ends trace failed and the box
//   corners folded): the boundary points (3D) closest to the previous slice's
//   corners (rule "matched-previous"), if they keep a valid CCW cyclic order;
//   otherwise as below. (On a thin lens the spread puts two corners mid-side,
//   a diamond that shears every cell.)
// - otherwise: its own corners, cyclically shifted to minimise the total 3D
//   distance to the previous corners (orientation is fixed by CCW, so a shift is
//   the only freedom: no swaps, no twist jumps beyond the nearest shift).
// SVDSA: each of the four chains is the control polygon of a clamped cubic
// B-spline over the slice index; every round evaluates the spline at the Greville
// abscissae and re-projects onto the slice boundary (closest 3D boundary point).
// A round never breaks a slice's cyclic order (the slice keeps its old corners
// for that round if it would).
//
//   CornerChains match_corner_chains(curves, corners, config)
//   Precondition: curves.size() == corners.size() >= 1, same slice order.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "skeleton2d/boundary_curve.h"
#include "skeleton2d/corners.h"

namespace hexsweep {

struct ChainConfig {
  double epsilon = 1.5;        // paper's epsilon
  int smoothing_rounds = 100;  // paper's n
  bool long_side_first = true; // slice 0: pieces 0 and 2 the longer pair
  double min_gap_ratio = 0.04; // minimum corner separation (fraction of perimeter)
  // Slice 0's corners given (rule "inherited"): the boundary points closest to
  // these 3D points, in this CCW order; long_side_first is then ignored and the
  // corners stay fixed through SVDSA. A branch that starts at a bifurcation
  // inherits its first corners from the layout it splits from or merges into.
  // When the four closest points do not run CCW, the slice's own corners are
  // used instead, cyclically shifted to lie nearest the given points (rule
  // "inherited-turn").
  std::optional<std::array<Vec3, 4>> first_corners;
};

struct CornerChains {
  // Per slice, corners c = 0..3 (CCW, chain c).
  std::vector<std::array<BoundaryPoint, 4>> raw;       // per-slice extraction, after the cyclic shift
  std::vector<std::array<BoundaryPoint, 4>> matched;   // after matching
  std::vector<std::array<BoundaryPoint, 4>> smoothed;  // after SVDSA
  std::vector<std::string> rule;      // "two-ends", "pca-box", "arc-spread" or "matched-previous"
  double total_variation_before = 0;  // sum over chains of sum_i |P_{i+1} - P_i| (3D), matched
  double total_variation_after = 0;   // the same after smoothing
  double roughness_before = 0;        // sum over chains of sum_i |P_{i+1} - 2 P_i + P_{i-1}|
  double roughness_after = 0;
  int order_rejections = 0;           // projections refused because they broke cyclic order
};

CornerChains match_corner_chains(const std::vector<BoundaryCurve>& curves,
                                 const std::vector<SliceCorners>& corners, const ChainConfig& config);

// Total variation / roughness of chains (as defined above).
double chains_total_variation(const std::vector<std::array<BoundaryPoint, 4>>& chains);
double chains_roughness(const std::vector<std::array<BoundaryPoint, 4>>& chains);

}  // namespace hexsweep
