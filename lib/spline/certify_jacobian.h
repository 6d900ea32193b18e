#pragma once
// Proof of det J > 0 for a spline volume (DESIGN.md, "Patch validity").
//
// Every Bezier element's det J is computed exactly as a trivariate Bernstein
// polynomial: degree 3p-1 per direction for a polynomial patch of degree p
// (x_u . (x_v x x_w) from Bernstein products of the derivative nets), and for
// NURBS the 4x4 homogeneous determinant det[Q Q_u Q_v Q_w] = -w^4 det J
// (degree 4p-1). All coefficients positive proves det J > 0 on the element
// (convex hull property). Undecided elements are split by de Casteljau up to
// `max_depth` times; a corner coefficient <= 0 is a true value of det J and,
// after re-evaluation with the spline itself, gives a "negative" witness.
#include <string>

#include "spline/bernstein.h"
#include "spline/bezier_extraction.h"
#include "spline/multipatch.h"

namespace hexsweep {

struct CertifyConfig {
  int max_depth = 12;                 // binary splits per element (cycling u, v, w)
  double relative_tolerance = 1e-12;  // coefficients must exceed this * max|coefficient|
  // Stop at the first element that is not certified: the status is then still
  // "certified" exactly when every element is, but the other figures cover only
  // the elements checked (for fits that will refit an uncertified patch anyway).
  bool stop_at_failure = false;
};

struct JacobianCertificate {
  std::string status = "unchecked";  // "certified", "negative", "undecided"
  double min_det_bound = 0;          // lower bound of det J over the volume (exact arithmetic up to rounding)
  Vec3 negative_point = Vec3::Zero();  // parameter point with det J <= 0 ("negative")
  double negative_value = 0;
  int elements = 0;
  int subdivided_elements = 0;  // elements that needed de Casteljau splits
  int undecided_elements = 0;
};

// det J of one Bezier element as a Bernstein polynomial D on local s in [0,1]^3:
// det J(x(s)) = D(s) / (h w(s)^4) with h the product of the element's parameter
// widths (w = 1 for polynomial elements). scale_pos / scale_neg are the factors
// turning min D into a lower bound of det J when min D is positive / negative.
Bernstein3 element_jacobian_determinant(const BezierElement& element, double& scale_pos, double& scale_neg);

// Precondition: check_volume(volume) passes. Parallel over elements.
JacobianCertificate certify_jacobian(const SplineVolume& volume, const CertifyConfig& config = {});

// Scaled Jacobian det J / (|x_u| |x_v| |x_w|) sampled at (p_d + 1) Gauss-Legendre
// points per direction in every element. min, mean, and the parameter point of the minimum.
void scaled_jacobian_gauss(const SplineVolume& volume, double& min, double& mean, Vec3* argmin = nullptr);

// n-point Gauss-Legendre nodes on [0,1] (weights not needed here).
std::vector<double> gauss_legendre_nodes(int n);

}  // namespace hexsweep
