#pragma once
// Bezier extraction: every knot span box of a spline volume as a tensor-product
// (rational) Bernstein-Bezier net, by knot insertion to full multiplicity.
#include <array>
#include <vector>

#include "spline/multipatch.h"

namespace hexsweep {

struct BezierElement {
  std::array<int, 3> degree{{0, 0, 0}};
  std::array<int, 3> element{{0, 0, 0}};  // element index per direction
  std::array<double, 3> lo{{0, 0, 0}}, hi{{1, 1, 1}};  // parameter box
  Eigen::MatrixX3d net;    // (p0+1)(p1+1)(p2+1) points, index i + (p0+1)(j + (p1+1) k)
  Eigen::VectorXd weights;  // empty unless the volume is rational
  int index(int i, int j, int k) const { return i + (degree[0] + 1) * (j + (degree[1] + 1) * k); }
};

// The same volume with every interior break raised to multiplicity = degree
// (exact knot insertion). Its control net is the Bezier net of all elements with
// the points on element boundaries shared: element (e0, e1, e2)'s point (i, j, k)
// is index(e0 p0 + i, e1 p1 + j, e2 p2 + k); weights stay empty unless rational.
// Precondition: check_volume(volume) passes.
SplineVolume bezier_refinement(const SplineVolume& volume);

// All elements, direction u fastest (element (e0, e1, e2) at e0 + n0 (e1 + n1 e2)).
// Precondition: check_volume(volume) passes.
std::vector<BezierElement> extract_bezier_elements(const SplineVolume& volume);

// Point of a Bezier element at local coordinates s in [0,1]^3 (de Casteljau-free
// Bernstein sum; rational when weights are set).
Vec3 evaluate_bezier(const BezierElement& element, const Vec3& s);

}  // namespace hexsweep
