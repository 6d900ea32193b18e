#include "iga_export/volume_eval.h"

#include <algorithm>

namespace hexsweep::iga {

int find_span(const KnotVector& kv, double t) {
  const int p = kv.degree, n = kv.size();
  const auto& k = kv.knots;
  t = std::clamp(t, k[size_t(p)], k[size_t(n)]);
  if (t >= k[size_t(n)]) {
    int s = n - 1;
    while (s > p && k[size_t(s)] == k[size_t(s + 1)]) --s;
    return s;
  }
  // Largest s in [p, n-1] with k[s] <= t.
  const auto it = std::upper_bound(k.begin() + p, k.begin() + n, t);
  return int(it - k.begin()) - 1;
}

Eigen::Matrix<double, 2, Eigen::Dynamic> basis_and_derivative(const KnotVector& kv, int s, double t) {
  const int p = kv.degree;
  const auto& k = kv.knots;
  t = std::clamp(t, k[size_t(p)], k[size_t(kv.size())]);
  // ndu: upper triangle basis values, lower triangle knot differences (A2.3).
  Eigen::MatrixXd ndu(p + 1, p + 1);
  Eigen::VectorXd left(p + 1), right(p + 1);
  ndu(0, 0) = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - k[size_t(s + 1 - j)];
    right[j] = k[size_t(s + j)] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu(j, r) = right[r + 1] + left[j - r];
      const double temp = ndu(r, j - 1) / ndu(j, r);
      ndu(r, j) = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu(j, j) = saved;
  }
  Eigen::Matrix<double, 2, Eigen::Dynamic> out(2, p + 1);
  for (int j = 0; j <= p; ++j) out(0, j) = ndu(j, p);
  // First derivative: N'_{s-p+r,p} = p (N_{r-1,p-1}/(k_{..}) - N_{r,p-1}/(...)).
  for (int r = 0; r <= p; ++r) {
    double d = 0.0;
    if (r >= 1) d += ndu(r - 1, p - 1) / ndu(p, r - 1);
    if (r <= p - 1) d -= ndu(r, p - 1) / ndu(p, r);
    out(1, r) = p * d;
  }
  return out;
}

Vec3 domain_lower(const SplineVolume& v) {
  Vec3 a;
  for (int d = 0; d < 3; ++d) a[d] = v.basis[size_t(d)].knots[size_t(v.basis[size_t(d)].degree)];
  return a;
}

Vec3 domain_upper(const SplineVolume& v) {
  Vec3 b;
  for (int d = 0; d < 3; ++d) b[d] = v.basis[size_t(d)].knots[size_t(v.count(d))];
  return b;
}

VolumeSample evaluate_volume(const SplineVolume& v, const Vec3& uvw) {
  int span[3];
  Eigen::Matrix<double, 2, Eigen::Dynamic> B[3];
  for (int d = 0; d < 3; ++d) {
    span[d] = find_span(v.basis[size_t(d)], uvw[d]);
    B[d] = basis_and_derivative(v.basis[size_t(d)], span[d], uvw[d]);
  }
  const int p0 = v.basis[0].degree, p1 = v.basis[1].degree, p2 = v.basis[2].degree;
  // Homogeneous sums: A = sum N w P, W = sum N w, and their three partials.
  Eigen::Vector4d A = Eigen::Vector4d::Zero();
  Eigen::Matrix4d dA = Eigen::Matrix4d::Zero();  // column d: partial along direction d
  const bool rational = v.rational();
  for (int c = 0; c <= p2; ++c) {
    const int k = span[2] - p2 + c;
    for (int b = 0; b <= p1; ++b) {
      const int j = span[1] - p1 + b;
      for (int a = 0; a <= p0; ++a) {
        const int i = span[0] - p0 + a;
        const int idx = v.index(i, j, k);
        const double w = rational ? v.weights[idx] : 1.0;
        Eigen::Vector4d h;
        h << w * v.control_points.row(idx).transpose(), w;
        const double n = B[0](0, a) * B[1](0, b) * B[2](0, c);
        A += n * h;
        dA.col(0) += B[0](1, a) * B[1](0, b) * B[2](0, c) * h;
        dA.col(1) += B[0](0, a) * B[1](1, b) * B[2](0, c) * h;
        dA.col(2) += B[0](0, a) * B[1](0, b) * B[2](1, c) * h;
      }
    }
  }
  VolumeSample s;
  s.x = A.head<3>() / A[3];
  for (int d = 0; d < 3; ++d) s.jacobian.col(d) = (dA.col(d).head<3>() - s.x * dA(3, d)) / A[3];
  return s;
}

VolumeSample evaluate_volume_normalized(const SplineVolume& v, const Vec3& t) {
  const Vec3 a = domain_lower(v), b = domain_upper(v);
  return evaluate_volume(v, a + t.cwiseProduct(b - a));
}

}  // namespace hexsweep::iga
