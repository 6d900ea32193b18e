#pragma once
// Bezier extraction of a tensor (rational) B-spline volume by knot insertion:
// every interior knot is raised to multiplicity = degree, after which each knot
// span is one (rational) Bezier hexahedron whose control points are rows of the
// refined net. Used by the VTK writer; exact (up to rounding).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "spline/multipatch.h"

namespace hexsweep::iga {

struct BezierNet {
  std::array<int, 3> degree{{1, 1, 1}};
  std::array<int, 3> elements{{0, 0, 0}};   // knot spans per direction
  std::array<int, 3> count{{0, 0, 0}};      // refined control points per direction = degree*elements+1
  std::array<std::vector<double>, 3> breaks; // distinct knots per direction (elements+1 values)
  Eigen::MatrixX3d points;                  // Cartesian, row i + count0*(j + count1*k)
  Eigen::VectorXd weights;                  // one per point (1 for polynomial volumes)
  // Point row of Bezier control point (a,b,c) of element (e0,e1,e2).
  int row(int e0, int e1, int e2, int a, int b, int c) const {
    return (e0 * degree[0] + a) + count[0] * ((e1 * degree[1] + b) + count[1] * (e2 * degree[2] + c));
  }
};

// Precondition: volume passes volume_problem().
BezierNet bezier_extraction(const SplineVolume& volume);

}  // namespace hexsweep::iga
