#pragma once
// Algorithm 1 (paper §4.1) for one slice: four boundary corners from the
// simplified medial axis.
//
// - Two end points left and lambda >= epsilon: trace from each end point inward
//   along the axis until the angle between the two foot points of the current
//   medial vertex (the two ends of the triangle edge the trace leaves through,
//   one on each side of the axis) exceeds separation_angle and its inscribed
//   radius is at least min_radius_fraction of the largest; those foot points
//   are the corners (rule "two-ends"). Deviation (docs/layout.md): the paper
//   has no radius condition; on a tapering end (a 15:1 lens) its trace stops
//   a hair from the tip, where the slice is thinner than the inner ring.
// - Otherwise (more end points, a nearly circular slice whose axis is a blob, or
//   a trace that fails): PCA of the kept medial vertices gives the dominant
//   direction v; the corners are the boundary points closest to the four corners
//   of the slice's bounding box in the frame (v, v^perp) (rule "pca-box");
//   when those fold (a thin slice: they collapse in pairs), four points
//   spread by arc length from the first (rule "arc-spread").
//   Deviation from the paper, documented in docs/layout.md: for lambda < epsilon
//   the paper's two-ends rule is replaced later by matching anyway; on the first
//   slice the box gives four evenly spread corners on round slices.
// lambda = sqrt(lambda1 / lambda2). Deviation (docs/layout.md): the PCA for
// lambda uses only the kept medial vertices whose radius is >= 90% of the
// largest, and sigma^2 (sigma = 10% of the largest radius) is added to both
// eigenvalues. A near-circular polygon's pruned axis is a diameter made of two
// vertex spokes (their radii fall to 0), which would read as "elongated"; its
// central part (large radii) is a small blob, which reads as round. Elongated
// slices keep a long central part. The direction v uses all kept vertices.
//
//   SliceCorners extract_corners(const BoundaryCurve&, const CornerConfig&, MedialAxis* axis_out)
//   Output corners are sorted CCW by their boundary parameter s.
#include <array>
#include <string>

#include "skeleton2d/boundary_curve.h"
#include "skeleton2d/medial_axis.h"

namespace hexsweep {

struct CornerConfig {
  MedialAxisConfig medial;
  double separation_angle_deg = 120;  // the paper's 120 degrees
  double epsilon = 1.5;               // lambda below which the slice is "round" (paper: 1.5)
  double min_gap_ratio = 0.04;        // corners at least this fraction of the perimeter apart
  double lambda_regularisation = 0.1;  // sigma = this * largest inscribed radius is added to both
                                       // PCA deviations: lambda = sqrt((l1+s^2)/(l2+s^2))
  double lambda_radius_fraction = 0.9; // lambda uses medial vertices with radius >= this * max
  // The two-ends trace also passes medial vertices whose inscribed radius is
  // below this x the largest (0: the paper's rule). A tapering end (a lens or
  // ellipse tip, an ear) is thinner than the ring of the inner structure
  // there (ratio 1/3 of the largest distance): corners in it send their
  // connectors along the axis, almost parallel to the wall.
  double min_radius_fraction = 0.6;
};

struct SliceCorners {
  std::array<BoundaryPoint, 4> p;  // CCW
  double lambda = 1;
  Vec2 axis = Vec2::UnitX();       // dominant PCA direction (uv)
  std::string rule;                // "two-ends", "pca-box" or "arc-spread"
  int end_points = 0;              // of the simplified medial axis
  int branch_points = 0;
  double max_radius = 0;           // largest inscribed circle radius (uv)
};

SliceCorners extract_corners(const BoundaryCurve& curve, const CornerConfig& config,
                             MedialAxis* axis_out = nullptr);

}  // namespace hexsweep
