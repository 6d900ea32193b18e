#include "spline/spline_eval.h"

#include <tbb/parallel_for.h>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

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

// x and J from the homogeneous sums (value and first derivatives of (w x, w)).
Vec3 jacobian_from_sums(const Eigen::Vector4d& A, const Eigen::Vector4d& Au, const Eigen::Vector4d& Av,
                        const Eigen::Vector4d& Aw, Eigen::Matrix3d& J) {
  const double w = A[3];
  const Vec3 x = A.head<3>() / w;
  J.col(0) = (Au.head<3>() - Au[3] * x) / w;
  J.col(1) = (Av.head<3>() - Av[3] * x) / w;
  J.col(2) = (Aw.head<3>() - Aw[3] * x) / w;
  return x;
}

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
  return jacobian_from_sums(A, Au, Av, Aw, J);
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

namespace {

// The homogeneous sums of one grid point (jacobian_sum's loop): term (a, b, c)
// adds (nn * n2) c, (dn * n2) c, (nd * n2) c and (nn * d2) c to A, Au, Av, Aw,
// in the order c, b, a. Sum[0..15] = A, Au, Av, Aw.
struct GridTerms {
  const Eigen::Vector4d* C;  // control point (i, j, k) of the span's first corner at C[0]
  int stride_j, stride_k, p0, p1, p2;
  const double *nn, *dn, *nd, *n2, *d2;
};

void accumulate_plain(const GridTerms& g, double* sum) {
  Eigen::Vector4d A = Eigen::Vector4d::Zero(), Au = A, Av = A, Aw = A;
  const int m0 = g.p0 + 1;
  for (int c = 0; c <= g.p2; ++c) {
    const double n2 = g.n2[c], d2 = g.d2[c];
    for (int b = 0; b <= g.p1; ++b) {
      const Eigen::Vector4d* row = g.C + c * g.stride_k + b * g.stride_j;
      const int t0 = m0 * b;
      for (int a = 0; a <= g.p0; ++a) {
        const Eigen::Vector4d& cp = row[a];
        const int t = t0 + a;
        A += (g.nn[t] * n2) * cp;
        Au += (g.dn[t] * n2) * cp;
        Av += (g.nd[t] * n2) * cp;
        Aw += (g.nn[t] * d2) * cp;
      }
    }
  }
  for (int m = 0; m < 4; ++m) sum[m] = A[m], sum[4 + m] = Au[m], sum[8 + m] = Av[m], sum[12 + m] = Aw[m];
}

#if defined(__GNUC__) && defined(__x86_64__)
// The same sums four lanes at a time. AVX multiplies and adds (no FMA: no
// contraction is possible) are IEEE operations per lane: the same bits as
// accumulate_plain, about twice as fast where the CPU has AVX.
__attribute__((target("avx"))) void accumulate_avx(const GridTerms& g, double* sum) {
  __m256d A = _mm256_setzero_pd(), Au = A, Av = A, Aw = A;
  const int m0 = g.p0 + 1;
  for (int c = 0; c <= g.p2; ++c) {
    const double n2 = g.n2[c], d2 = g.d2[c];
    for (int b = 0; b <= g.p1; ++b) {
      const double* row = g.C[c * g.stride_k + b * g.stride_j].data();
      const int t0 = m0 * b;
      for (int a = 0; a <= g.p0; ++a) {
        const __m256d cp = _mm256_loadu_pd(row + 4 * a);
        const int t = t0 + a;
        A = _mm256_add_pd(A, _mm256_mul_pd(_mm256_set1_pd(g.nn[t] * n2), cp));
        Au = _mm256_add_pd(Au, _mm256_mul_pd(_mm256_set1_pd(g.dn[t] * n2), cp));
        Av = _mm256_add_pd(Av, _mm256_mul_pd(_mm256_set1_pd(g.nd[t] * n2), cp));
        Aw = _mm256_add_pd(Aw, _mm256_mul_pd(_mm256_set1_pd(g.nn[t] * d2), cp));
      }
    }
  }
  _mm256_storeu_pd(sum, A);
  _mm256_storeu_pd(sum + 4, Au);
  _mm256_storeu_pd(sum + 8, Av);
  _mm256_storeu_pd(sum + 12, Aw);
}
#endif

using Accumulate = void (*)(const GridTerms&, double*);
Accumulate pick_accumulate() {
#if defined(__GNUC__) && defined(__x86_64__)
  if (__builtin_cpu_supports("avx")) return accumulate_avx;
#endif
  return accumulate_plain;
}

}  // namespace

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
  const Accumulate accumulate = pick_accumulate();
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
      const GridTerms g{
          &C[size_t(base)], stride_j,       stride_k,           p0, p1, p2, nn.data(), dn.data(),
          nd.data(),        w.value.data(), w.derivative.data()};
      double sum[16];
      accumulate(g, sum);
      Eigen::Matrix3d J;
      jacobian_from_sums(Eigen::Vector4d(sum), Eigen::Vector4d(sum + 4), Eigen::Vector4d(sum + 8),
                         Eigen::Vector4d(sum + 12), J);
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
