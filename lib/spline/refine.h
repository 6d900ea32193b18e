#pragma once
// Exact refinement of spline volumes: knot insertion (Boehm) and degree
// elevation, both as linear maps on the control net of one direction, so they
// apply to NURBS in homogeneous coordinates unchanged.
#include "spline/multipatch.h"

namespace hexsweep {

// Matrix R (n_new x n_old) with new control points = R * old control points when
// the knots `insert` (sorted, inside the domain) are inserted into kv one by one
// (Boehm's algorithm). `out` receives the refined knot vector.
Eigen::MatrixXd knot_insertion_matrix(const KnotVector& kv, const std::vector<double>& insert, KnotVector& out);

// Matrix R and knot vector `out` for raising the degree by `times`: every distinct
// knot's multiplicity grows by `times`. The old space is contained in the new one,
// so R is computed exactly by interpolating the old basis at the new Greville points.
Eigen::MatrixXd degree_elevation_matrix(const KnotVector& kv, int times, KnotVector& out);

// Applies R along direction d and replaces basis[d] by `kv_new` (homogeneous for NURBS).
SplineVolume apply_direction_matrix(const SplineVolume& volume, int d, const Eigen::MatrixXd& R,
                                    const KnotVector& kv_new);

// Convenience wrappers.
SplineVolume insert_knots(const SplineVolume& volume, int d, const std::vector<double>& knots);
SplineVolume elevate_degree(const SplineVolume& volume, int d, int times = 1);

}  // namespace hexsweep
