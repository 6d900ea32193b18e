#pragma once
// Trivariate tensor-product polynomials in Bernstein form on [0,1]^3: exact
// products (for det J), derivatives and de Casteljau subdivision. Used to bound
// the Jacobian determinant of Bezier elements (certification).
#include <array>
#include <cstddef>
#include <vector>

namespace hexsweep {
using std::size_t;

struct Bernstein3 {
  std::array<int, 3> degree{{0, 0, 0}};
  std::vector<double> c;  // (d0+1)(d1+1)(d2+1) coefficients, first index fastest
  int index(int i, int j, int k) const { return i + (degree[0] + 1) * (j + (degree[1] + 1) * k); }
  int count(int d) const { return degree[size_t(d)] + 1; }
  static Bernstein3 zero(const std::array<int, 3>& degree);
};

// Exact product: degrees add, h_{I+J} = sum f_I g_J prod_d C(m_d,i_d) C(n_d,j_d) / C(m_d+n_d,i_d+j_d).
Bernstein3 product(const Bernstein3& f, const Bernstein3& g);

// f + s * g; degrees must be equal (throws InternalError otherwise).
void add_scaled(Bernstein3& f, const Bernstein3& g, double s);

// Derivative with respect to local coordinate d on [0,1] (degree drops by one;
// a degree-0 direction gives the zero polynomial of degree 0).
Bernstein3 derivative(const Bernstein3& f, int d);

// Split at s = 1/2 along direction d into the halves [0,1/2] and [1/2,1], each
// reparameterised to [0,1] (de Casteljau).
void subdivide(const Bernstein3& f, int d, Bernstein3& left, Bernstein3& right);

// Value at local coordinates s in [0,1]^3.
double evaluate(const Bernstein3& f, const std::array<double, 3>& s);

}  // namespace hexsweep
