#pragma once
// Inner structure of a flattened slice (paper §4.3): distance field to the
// boundary, its iso-contour at d = ratio * d_m, and the inner corners q_j.
//
// - Distance: exact Euclidean distance to the boundary polygon (uv), signed
//   (negative outside), sampled on a regular grid over the slice's bounding box;
//   d_m is its maximum.
// - Contour: marching squares at level d (the region {dist >= d} is on the left,
//   so the loop is CCW; the region has no holes on a disk). If it has several
//   loops (dumbbell), d is lowered by `lower_factor` until it is one loop, and
//   `lowered` is set.
// - Inner corners: from each boundary corner p_j follow the distance gradient
//   (x - foot(x)) / |x - foot(x)|, starting along the inward normal, until
//   dist = d (bisection on the last step); the point is snapped to the contour.
//   The traced path is the connector p_j -> q_j. If the q_j do not keep the p_j's
//   cyclic order, they are replaced by the contour points at the same
//   arc-length fractions as the p_j (q_rule "fraction").
// - Pointed sides: a side of Q (the contour between consecutive q_j) that
//   bulges out like a V, as the offset of a thin lens tip does, is replaced by
//   its chord (InnerConfig::max_side_sagitta); `contour` and `q_s` then
//   describe the straightened loop. (A rounded end, e.g. of a 2:1 ellipse,
//   stays: straightening it made the twisted bar's cap hexes worse.)
//
//   InnerStructure inner_structure(curve, corners, config)
//   Precondition: corners CCW on curve (as from match_corner_chains).
#include <array>
#include <string>

#include "skeleton2d/boundary_curve.h"

namespace hexsweep {

struct InnerConfig {
  double ratio = 1.0 / 3.0;   // d = ratio * d_m (paper: 1/3)
  double lower_factor = 0.85; // d <- d * lower_factor while the contour splits
  int grid = 64;              // grid cells along the longer side of the bounding box
  // A side of Q (contour piece between two inner corners) that bulges out
  // more than this x its chord, and turns by more than 90 degrees within a
  // quarter of its length (a V, not a rounded end), is replaced by the chord
  // (0: never). Thin lens tips give V-shaped sides (sagitta 0.5-3); quarter
  // arcs of round slices have 0.21.
  double max_side_sagitta = 0.35;
};

struct InnerStructure {
  double d_max = 0, d = 0;
  bool lowered = false;
  Eigen::MatrixX2d contour;     // closed CCW loop (uv), no repeated end point
  Eigen::VectorXd contour_arc;  // cumulative arc (size n + 1)
  std::array<double, 4> q_s{};  // arc parameter of q_j on the contour
  std::array<Vec2, 4> q;        // q_j (uv)
  std::array<Eigen::MatrixX2d, 4> connector;  // polyline p_j -> q_j (uv)
  std::string q_rule = "gradient";  // or "fraction"
  int straightened_sides = 0;       // sides of Q replaced by their chord (max_side_sagitta)
};

InnerStructure inner_structure(const BoundaryCurve& curve, const std::array<BoundaryPoint, 4>& corners,
                               const InnerConfig& config);

// Point at arc parameter s (mod length) on a closed polyline with its arc table.
Vec2 loop_point(const Eigen::MatrixX2d& P, const Eigen::VectorXd& arc, double s);
// The piece of a closed polyline from s0 to s1 (CCW, endpoints included).
Eigen::MatrixX2d loop_piece(const Eigen::MatrixX2d& P, const Eigen::VectorXd& arc, double s0, double s1);

}  // namespace hexsweep
