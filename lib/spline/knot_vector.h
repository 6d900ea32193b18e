#pragma once
// Clamped knot vectors and the B-spline basis (Cox-de Boor), any degree.
//
// All functions take a KnotVector (multipatch.h): degree p, knots U of size n+p+1,
// clamped (first/last knot repeated p+1 times). Parameters outside [U_p, U_n]
// are clamped to the domain.
#include <vector>

#include "spline/multipatch.h"

namespace hexsweep {

// Index s of the knot span [U_s, U_{s+1}) containing t, p <= s <= n-1 (the last
// non-empty span for t = U_n). Precondition: kv clamped with n >= p+1.
int find_span(const KnotVector& kv, double t);

// The p+1 non-zero basis functions N_{s-p..s}(t) and their derivatives up to
// order `nd`: ders[k][r] = d^k/dt^k N_{s-p+r}(t), k = 0..nd (orders above p are 0).
// Returns the span s. (Cox-de Boor triangle with derivatives, Piegl-Tiller A2.3.)
int basis_derivatives(const KnotVector& kv, double t, int nd, std::vector<std::vector<double>>& ders);

// Basis values only (ders[0] of the above), written to N (size p+1); returns s.
int basis_functions(const KnotVector& kv, double t, std::vector<double>& N);

// Clamped knot vector of degree p with n control points on [0,1] with uniform
// interior knots. Precondition: n >= p+1.
KnotVector uniform_knots(int degree, int n);

// Clamped knot vector of degree p with n control points for least-squares fitting
// data at increasing parameters `params` (params[0] = 0, back() = 1) by the
// averaging rule of Piegl-Tiller (9.68-9.69), so every span holds data.
// Precondition: n >= p+1, params.size() >= 2.
KnotVector fitting_knots(int degree, int n, const std::vector<double>& params);

// The same basis on the reversed parameter t' = 1 - t (knots 1 - U, reversed).
KnotVector reversed(const KnotVector& kv);

// Distinct knots U_p < ... < U_n: the element breaks (size = elements + 1).
std::vector<double> breaks(const KnotVector& kv);

// Sample parameters: every break plus k - 1 uniformly spaced points inside every
// element, increasing (k * elements + 1 values). Precondition: k >= 1.
std::vector<double> element_samples(const KnotVector& kv, int k);

// Greville abscissae (averages of p consecutive interior knots), one per basis function.
std::vector<double> greville(const KnotVector& kv);

// Dense collocation matrix B(r, i) = N_i(t_r).
Eigen::MatrixXd collocation_matrix(const KnotVector& kv, const std::vector<double>& t);

// Throws ConfigError unless kv is a valid clamped knot vector.
void check_knot_vector(const KnotVector& kv);

}  // namespace hexsweep
