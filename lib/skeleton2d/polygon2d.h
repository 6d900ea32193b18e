#pragma once
// Small exact 2D polygon/polyline helpers used by the skeleton stage.
//
//   closest_on_segment(p, a, b, &t)   closest point of segment ab to p (t in [0,1])
//   signed_area(P)                    shoelace area of a closed polygon (CCW > 0)
//   point_in_polygon(P, x)            even-odd test, closed polygon rows of P
//   polyline_arc(P, closed)           cumulative arc length (size n+1 if closed, n if open)
//   sample_polyline(P, arc, s)        point at arc length s (no wrap; clamp)
//   resample_polyline(P, closed, m)   m+1 (open) or m (closed) points at equal arc length
//   SegmentGrid                       bucket grid answering exact distance/closest point to
//                                     a set of segments (the slice boundary) in ~O(1)
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

inline Vec2 closest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b, double* t_out = nullptr) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0 ? (p - a).dot(ab) / l2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  if (t_out) *t_out = t;
  return a + t * ab;
}

inline Vec3 closest_on_segment3(const Vec3& p, const Vec3& a, const Vec3& b, double* t_out = nullptr) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0 ? (p - a).dot(ab) / l2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  if (t_out) *t_out = t;
  return a + t * ab;
}

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const Eigen::MatrixX2d& P);
bool point_in_polygon(const Eigen::MatrixX2d& P, const Vec2& x);
Eigen::VectorXd polyline_arc(const Eigen::MatrixX2d& P, bool closed);
// Point at arc length s along an open polyline (or a closed one when arc has n+1 entries).
Vec2 sample_polyline(const Eigen::MatrixX2d& P, const Eigen::VectorXd& arc, double s);
Eigen::MatrixX2d resample_polyline(const Eigen::MatrixX2d& P, bool closed, int m);

// Segments (a_k, b_k) in a uniform bucket grid; queries return the exact closest
// point over all segments.
class SegmentGrid {
 public:
  SegmentGrid() = default;
  // Closed polygon P: segments (P_k, P_k+1 mod n).
  explicit SegmentGrid(const Eigen::MatrixX2d& closed_polygon);
  // Distance from x to the nearest segment; its index and parameter if asked.
  double closest(const Vec2& x, int* segment = nullptr, double* t = nullptr, Vec2* foot = nullptr) const;

 private:
  Eigen::MatrixX2d P_;
  Vec2 lo_ = Vec2::Zero();
  double h_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, items_;
  int n_ = 0;
};

}  // namespace hexsweep
