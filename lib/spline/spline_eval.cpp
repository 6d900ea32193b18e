#include "spline/spline_eval.h"

#include <tbb/parallel_for.h>

#include <vector>

#include "mesh/error.h"
#include "spline/knot_vector.h"

namespace hexsweep {

BasisAt basis_at(const KnotVector& basis, double t) {
  thread_local std::vector<std::vector<double>> D;
  BasisAt b;
  b.span = basis_derivatives(basis, t, 1, D);
  b.value = D[0];
  b.derivative = D[1];
  return b;
}

namespace {

// The Jacobian sum over the (p+1)^3 control points of the spans; N[d] / dN[d]
// point at degree+1 basis values / derivatives of direction d.
Vec3 jacobian_sum(const SplineVolume& vol, const int s[3], const double* const N[3], const double* const dN[3],
                  Eigen::Matrix3d& J) {
  int p[3];
  for (int d = 0; d < 3; ++d) p[d] = vol.basis[size_t(d)].degree;
  // Homogeneous sums: value and the three first derivatives of (w x, w).
  Eigen::Vector4d A = Eigen::Vector4d::Zero(), Au = A, Av = A, Aw = A;
  const bool rat = vol.rational();
  for (int k = 0; k <= p[2]; ++k)
    for (int j = 0; j <= p[1]; ++j)
      for (int i = 0; i <= p[0]; ++i) {
        const int id = vol.index(s[0] - p[0] + i, s[1] - p[1] + j, s[2] - p[2] + k);
        const double wt = rat ? vol.weights[id] : 1.0;
        Eigen::Vector4d c;
        c << wt * vol.control_points.row(id).transpose(), wt;
        const double n0 = N[0][i], n1 = N[1][j], n2 = N[2][k];
        const double d0 = dN[0][i], d1 = dN[1][j], d2 = dN[2][k];
        A += (n0 * n1 * n2) * c;
        Au += (d0 * n1 * n2) * c;
        Av += (n0 * d1 * n2) * c;
        Aw += (n0 * n1 * d2) * c;
      }
  const double w = A[3];
  const Vec3 x = A.head<3>() / w;
  J.col(0) = (Au.head<3>() - Au[3] * x) / w;
  J.col(1) = (Av.head<3>() - Av[3] * x) / w;
  J.col(2) = (Aw.head<3>() - Aw[3] * x) / w;
  return x;
}

}  // namespace

Vec3 evaluate_jacobian(const SplineVolume& vol, const Vec3& uvw, Eigen::Matrix3d& J) {
  thread_local std::vector<std::vector<double>> D[3];
  int s[3];
  const double *N[3], *dN[3];
  for (int d = 0; d < 3; ++d) {
    s[d] = basis_derivatives(vol.basis[size_t(d)], uvw[d], 1, D[d]);
    N[d] = D[d][0].data();
    dN[d] = D[d][1].data();
  }
  return jacobian_sum(vol, s, N, dN, J);
}

Vec3 evaluate_jacobian(const SplineVolume& vol, const BasisAt& u, const BasisAt& v, const BasisAt& w,
                       Eigen::Matrix3d& J) {
  const int s[3] = {u.span, v.span, w.span};
  const double* N[3] = {u.value.data(), v.value.data(), w.value.data()};
  const double* dN[3] = {u.derivative.data(), v.derivative.data(), w.derivative.data()};
  return jacobian_sum(vol, s, N, dN, J);
}

void evaluate_jacobian_grid(const SplineVolume& vol, const std::array<std::vector<BasisAt>, 3>& basis,
                            const std::function<void(int, int, int, const Eigen::Matrix3d&)>& visit) {
  const int p0 = vol.basis[0].degree, p1 = vol.basis[1].degree, p2 = vol.basis[2].degree;
  const bool rat = vol.rational();
  // c = (w x, w) per control point, as jacobian_sum forms it (1.0 * x == x).
  const Eigen::Index n = vol.control_points.rows();
  std::vector<Eigen::Vector4d> C(static_cast<size_t>(n));
  for (Eigen::Index id = 0; id < n; ++id) {
    const double wt = rat ? vol.weights[id] : 1.0;
    C[size_t(id)] << wt * vol.control_points.row(id).transpose(), wt;
  }
  const int ni = int(basis[0].size()), nj = int(basis[1].size()), nk = int(basis[2].size());
  const int m0 = p0 + 1, m01 = (p0 + 1) * (p1 + 1);
  const int stride_j = vol.count(0), stride_k = vol.count(0) * vol.count(1);
  tbb::parallel_for(0, ni * nj, [&](int column) {
    const int i = column % ni, j = column / ni;
    const BasisAt &u = basis[0][size_t(i)], &v = basis[1][size_t(j)];
    // jacobian_sum's weights are (a * b) * c left to right: the products of
    // the first two factors are the same for every k.
    std::vector<double> nn(static_cast<size_t>(m01)), dn(nn), nd(nn);
    for (int b = 0; b <= p1; ++b)
      for (int a = 0; a <= p0; ++a) {
        const size_t t = size_t(a + m0 * b);
        nn[t] = u.value[size_t(a)] * v.value[size_t(b)];
        dn[t] = u.derivative[size_t(a)] * v.value[size_t(b)];
        nd[t] = u.value[size_t(a)] * v.derivative[size_t(b)];
      }
    for (int k = 0; k < nk; ++k) {
      const BasisAt& w = basis[2][size_t(k)];
      const int base = vol.index(u.span - p0, v.span - p1, w.span - p2);
      Eigen::Vector4d A = Eigen::Vector4d::Zero(), Au = A, Av = A, Aw = A;
      for (int c = 0; c <= p2; ++c) {
        const double n2 = w.value[size_t(c)], d2 = w.derivative[size_t(c)];
        for (int b = 0; b <= p1; ++b) {
          const Eigen::Vector4d* row = &C[size_t(base + c * stride_k + b * stride_j)];
          const size_t t0 = size_t(m0 * b);
          for (int a = 0; a <= p0; ++a) {
            const Eigen::Vector4d& cp = row[a];
            const size_t t = t0 + size_t(a);
            A += (nn[t] * n2) * cp;
            Au += (dn[t] * n2) * cp;
            Av += (nd[t] * n2) * cp;
            Aw += (nn[t] * d2) * cp;
          }
        }
      }
      const double wsum = A[3];
      const Vec3 x = A.head<3>() / wsum;
      Eigen::Matrix3d J;
      J.col(0) = (Au.head<3>() - Au[3] * x) / wsum;
      J.col(1) = (Av.head<3>() - Av[3] * x) / wsum;
      J.col(2) = (Aw.head<3>() - Aw[3] * x) / wsum;
      visit(i, j, k, J);
    }
  });
}

Vec3 evaluate(const SplineVolume& vol, const Vec3& uvw) {
  thread_local std::vector<double> N[3];
  int s[3], p[3];
  for (int d = 0; d < 3; ++d) {
    p[d] = vol.basis[size_t(d)].degree;
    s[d] = basis_functions(vol.basis[size_t(d)], uvw[d], N[d]);
  }
  Eigen::Vector4d A = Eigen::Vector4d::Zero();
  const bool rat = vol.rational();
  for (int k = 0; k <= p[2]; ++k)
    for (int j = 0; j <= p[1]; ++j)
      for (int i = 0; i <= p[0]; ++i) {
        const int id = vol.index(s[0] - p[0] + i, s[1] - p[1] + j, s[2] - p[2] + k);
        const double wt = rat ? vol.weights[id] : 1.0;
        const double b = N[0][size_t(i)] * N[1][size_t(j)] * N[2][size_t(k)] * wt;
        A.head<3>() += b * vol.control_points.row(id).transpose();
        A[3] += b;
      }
  return A.head<3>() / A[3];
}

void check_volume(const SplineVolume& vol) {
  for (int d = 0; d < 3; ++d) check_knot_vector(vol.basis[size_t(d)]);
  const Eigen::Index n = Eigen::Index(vol.count(0)) * vol.count(1) * vol.count(2);
  if (vol.control_points.rows() != n) throw ConfigError("spline volume: control point count does not match knots");
  if (vol.rational()) {
    if (vol.weights.size() != n) throw ConfigError("spline volume: weight count does not match control points");
    if (!(vol.weights.array() > 0).all()) throw ConfigError("spline volume: non-positive weight");
  }
  if (!vol.control_points.allFinite()) throw ConfigError("spline volume: non-finite control point");
}

}  // namespace hexsweep
