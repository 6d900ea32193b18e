#pragma once
// Evaluation of tensor-product B-spline / NURBS volumes (multipatch.h):
// points, first derivatives and the Jacobian matrix.
#include <array>
#include <functional>
#include <vector>

#include "spline/multipatch.h"

namespace hexsweep {

// x(u, v, w). Parameters outside the domain are clamped.
Vec3 evaluate(const SplineVolume& volume, const Vec3& uvw);

// x(u, v, w) and J = [dx/du dx/dv dx/dw] (columns), rational when weights are set.
Vec3 evaluate_jacobian(const SplineVolume& volume, const Vec3& uvw, Eigen::Matrix3d& J);

// The non-zero basis functions and first derivatives of one direction at one
// parameter (basis_derivatives with one derivative): tabulate them once per
// parameter value when a tensor grid of points is evaluated.
struct BasisAt {
  int span = 0;
  std::vector<double> value, derivative;  // degree + 1 each
};
BasisAt basis_at(const KnotVector& basis, double t);

// evaluate_jacobian with the basis of each direction given; the same
// arithmetic, so the same bits as evaluate_jacobian at (u, v, w).
Vec3 evaluate_jacobian(const SplineVolume& volume, const BasisAt& u, const BasisAt& v, const BasisAt& w,
                       Eigen::Matrix3d& J);

// J at every point (i, j, k) of a tensor grid whose bases per direction are
// tabulated (basis[d][i]): the same bits as evaluate_jacobian at each point, at
// a fraction of the work (homogeneous control points gathered once, the basis
// products of the first two directions formed once per (i, j) column).
// `visit(i, j, k, J)` is called exactly once per point, concurrently (TBB) for
// different points.
void evaluate_jacobian_grid(const SplineVolume& volume, const std::array<std::vector<BasisAt>, 3>& basis,
                            const std::function<void(int i, int j, int k, const Eigen::Matrix3d& J)>& visit);

// Parameter domain [lo, hi] of direction d.
inline double domain_lo(const SplineVolume& v, int d) {
  const auto& kv = v.basis[size_t(d)];
  return kv.knots[size_t(kv.degree)];
}
inline double domain_hi(const SplineVolume& v, int d) {
  const auto& kv = v.basis[size_t(d)];
  return kv.knots[size_t(kv.size())];
}

// The parameter at normalized coordinates t in [0,1]^3 of the domain.
inline Vec3 domain_point(const SplineVolume& v, const Vec3& t) {
  Vec3 uvw;
  for (int d = 0; d < 3; ++d) uvw[d] = domain_lo(v, d) + t[d] * (domain_hi(v, d) - domain_lo(v, d));
  return uvw;
}

// Throws ConfigError unless knots, control point and weight counts are consistent
// and weights (if any) are positive.
void check_volume(const SplineVolume& volume);

}  // namespace hexsweep
