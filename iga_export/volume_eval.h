#pragma once
// Point and first-derivative evaluation of a (rational) tensor B-spline volume by
// Cox-de Boor recursion. Small and independent of lib/spline so the readers,
// writers and `hexsweep check` can evaluate third-party files; the fitter's own
// evaluator lives in lib/spline.
#include <Eigen/Core>

#include "spline/multipatch.h"

namespace hexsweep::iga {

struct VolumeSample {
  Vec3 x = Vec3::Zero();
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();  // columns dx/du, dx/dv, dx/dw
};

// Index s of the knot span [t_s, t_{s+1}) holding t (the last non-empty span for
// t at the upper end). t is clamped to the domain [t_p, t_n].
int find_span(const KnotVector& kv, double t);

// Values (row 0) and first derivatives (row 1) of the p+1 basis functions that
// are non-zero on span s at t (NURBS Book A2.3, first derivatives only).
Eigen::Matrix<double, 2, Eigen::Dynamic> basis_and_derivative(const KnotVector& kv, int span, double t);

// Parameter domain [knots[p], knots[n]] per direction.
Vec3 domain_lower(const SplineVolume& volume);
Vec3 domain_upper(const SplineVolume& volume);

// x(u,v,w) and its Jacobian at a point of the parameter domain (clamped into it).
// Precondition: volume passes volume_problem().
VolumeSample evaluate_volume(const SplineVolume& volume, const Vec3& uvw);

// Same with parameters normalized to [0,1]^3 over the domain.
VolumeSample evaluate_volume_normalized(const SplineVolume& volume, const Vec3& t);

}  // namespace hexsweep::iga
