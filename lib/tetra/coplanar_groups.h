#pragma once
// coplanar_groups(): the flat faces of a triangle surface, as sets of
// edge-connected triangles lying in one plane.
//
// Why: TetGen makes every edge between two facets with different markers a
// segment it must keep and refine. Given one marker per triangle, a CAD
// tessellation (long, thin fan triangles on flat faces) turns into thousands of
// segments meeting at tiny angles, and quality refinement (-q) then runs for
// minutes or never ends (CGAL's rotor_small, turbine, cheese). One marker per
// flat face lets TetGen merge the face into one facet, so only real creases
// and curved-surface edges stay segments.
#include <Eigen/Core>

#include "mesh/meshes.h"

namespace hexsweep {

// Input: a surface (any orientation, may be open). `tolerance` is relative to
// the bounding-box diagonal.
// Output: group id per triangle, 0..n_groups-1, numbered in order of each
// group's first triangle. A triangle joins a neighbour's group (across a
// shared edge) when all three of its corners lie within tolerance x diagonal
// of the plane of the group's first triangle and its normal is within 0.05
// degrees of that triangle's. The default tolerance holds the flat faces of
// files written with six decimals (CGAL's rotor_small); measuring against the first triangle's plane (not the
// neighbour's) keeps a gently curved surface from chaining into one "flat" group. Degenerate triangles (no
// normal) stay groups of their own.
Eigen::VectorXi coplanar_groups(const SurfaceMesh& surface, double tolerance = 1e-6);

// The share (0..1) of the triangles whose coplanar group has two or more:
// high on a CAD tessellation (CGAL's u.off 0.55, rotor_small 0.94), near 0 on
// a scan of a smooth shape (the hand, femur and dino of the data sets:
// 0-0.01). `groups` as coplanar_groups returns them.
double flat_face_share(const Eigen::VectorXi& groups);

}  // namespace hexsweep
