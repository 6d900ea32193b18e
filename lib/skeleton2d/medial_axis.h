#pragma once
// Medial axis of a flattened slice (paper §4.1).
//
// The boundary is resampled densely at equal arc length (optionally smoothed a
// few rounds, which denoises the axis as the paper's smooth-curve fit does),
// and a constrained Delaunay triangulation of the sample polygon is built
// (CGAL, inside the .cpp only). Each interior triangle is a medial vertex: the
// centre of its circumcircle (the inscribed circle touching the boundary at its
// three corners, the foot points), with that radius. Triangles sharing a
// non-boundary edge are adjacent; for a simple polygon this graph is a tree.
//
// Pruning (paper: area rule): a branch runs from an end point (a triangle with
// two boundary edges) to the nearest branch point (degree 3). The region it
// cuts off is exactly the union of the triangles of that branch, plus whatever
// was pruned from it before. Repeatedly the smallest branch whose region has
// area < prune_area_ratio * slice area is removed.
//
//   MedialAxis medial_axis(const BoundaryCurve&, const MedialAxisConfig&)
//   Precondition: curve from boundary_curve() (simple CCW polygon).
#include <vector>

#include "skeleton2d/boundary_curve.h"

namespace hexsweep {

struct MedialAxisConfig {
  int samples = 256;              // boundary samples (equal uv arc length)
  int smoothing_rounds = 2;       // Laplacian rounds on the samples before the triangulation
  double prune_area_ratio = 0.1;  // the paper's 1/10
};

struct MedialAxis {
  Eigen::MatrixX2d samples;  // boundary samples (possibly smoothed), CCW
  Eigen::VectorXd sample_s;  // their arc parameter on the original boundary curve
  // One row per medial vertex (interior triangle).
  Eigen::MatrixX2d centre;
  Eigen::VectorXd radius;
  Eigen::MatrixX3i feet;     // sample ids of the triangle's corners
  Eigen::VectorXd area;      // triangle area
  std::vector<std::vector<int>> adjacency;  // over all medial vertices (the full tree)
  std::vector<char> kept;    // 1 if the vertex survives pruning
  std::vector<int> end_points, branch_points;  // of the kept tree
  int pruned_branches = 0;
  double total_area = 0;
  // Kept degree of vertex v.
  int degree(int v) const;
};

MedialAxis medial_axis(const BoundaryCurve& curve, const MedialAxisConfig& config);

}  // namespace hexsweep
