#pragma once
// The boundary of a flattened disk slice as a closed polyline in uv with its 3D
// image (boundary edges are slice edges, so uv and 3D correspond linearly
// along every boundary edge).
//
//   boundary_curve(slice)            Precondition: slice.is_disk, uv filled, boundary_loops[0]
//                                    CCW in uv. Throws TopologyError otherwise.
//   point_at_arc(curve, s)           BoundaryPoint at uv arc length s (taken modulo length)
//   closest_point_uv(curve, x)       closest boundary point to a uv point (exact)
//   closest_point_3d(curve, X)       closest boundary point to a 3D point (exact, O(n))
//   arc_between(curve, s0, s1)       CCW arc length from s0 to s1, in [0, length)
//   cyclic_order_ok(curve, s[4])     the four parameters run strictly CCW, each gap >= min_gap
#include <array>
#include <vector>

#include "mesh/meshes.h"
#include "skeleton2d/polygon2d.h"
#include "slice/slice.h"

namespace hexsweep {

struct BoundaryCurve {
  Eigen::MatrixX2d uv;     // n loop vertices in order, CCW
  Eigen::MatrixX3d xyz;    // their 3D positions
  Eigen::VectorXi vertex;  // slice vertex ids
  Eigen::VectorXd arc;     // n + 1 cumulative uv arc lengths, arc(n) = length
  SegmentGrid grid;        // for exact uv distance queries
  double length() const { return arc(arc.size() - 1); }
  int size() const { return int(uv.rows()); }
};

// A point on the boundary: on edge (edge, edge + 1 mod n) at parameter t.
struct BoundaryPoint {
  int edge = 0;
  double t = 0;
  double s = 0;  // uv arc length from loop vertex 0
  Vec2 uv = Vec2::Zero();
  Vec3 xyz = Vec3::Zero();
};

BoundaryCurve boundary_curve(const SliceComponent& slice);
BoundaryPoint boundary_point(const BoundaryCurve& c, int edge, double t);
BoundaryPoint point_at_arc(const BoundaryCurve& c, double s);
BoundaryPoint closest_point_uv(const BoundaryCurve& c, const Vec2& x);
BoundaryPoint closest_point_3d(const BoundaryCurve& c, const Vec3& X);
// Same, searching only edges within `window` of edge `hint` (cyclically); for
// small moves such as SVDSA re-projection.
BoundaryPoint closest_point_3d_near(const BoundaryCurve& c, const Vec3& X, int hint, int window);
double arc_between(const BoundaryCurve& c, double s0, double s1);
bool cyclic_order_ok(const BoundaryCurve& c, const std::array<double, 4>& s, double min_gap);
// Sorts four boundary points by their parameter s (CCW from loop vertex 0).
void sort_ccw(std::array<BoundaryPoint, 4>& p);
// uv polyline of the boundary from s0 to s1 (CCW), endpoints included.
Eigen::MatrixX2d boundary_piece_uv(const BoundaryCurve& c, double s0, double s1);

}  // namespace hexsweep
