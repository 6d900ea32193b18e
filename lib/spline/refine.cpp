#include "spline/refine.h"

#include <Eigen/LU>

#include "mesh/error.h"
#include "spline/knot_vector.h"

namespace hexsweep {

Eigen::MatrixXd knot_insertion_matrix(const KnotVector& kv, const std::vector<double>& insert, KnotVector& out) {
  const int p = kv.degree;
  out = kv;
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(kv.size(), kv.size());
  for (double t : insert) {
    const auto& U = out.knots;
    const int n = out.size();
    if (!(t > U[size_t(p)] && t < U[size_t(n)])) throw ConfigError("knot insertion: knot outside the open domain");
    int s = find_span(out, t);
    Eigen::MatrixXd step = Eigen::MatrixXd::Zero(n + 1, n);
    for (int i = 0; i <= n; ++i) {
      if (i <= s - p) {
        step(i, i) = 1.0;
      } else if (i >= s + 1) {
        step(i, i - 1) = 1.0;
      } else {
        const double a = (t - U[size_t(i)]) / (U[size_t(i + p)] - U[size_t(i)]);
        step(i, i) = a;
        step(i, i - 1) = 1.0 - a;
      }
    }
    R = step * R;
    out.knots.insert(out.knots.begin() + s + 1, t);
  }
  return R;
}

Eigen::MatrixXd degree_elevation_matrix(const KnotVector& kv, int times, KnotVector& out) {
  if (times < 0) throw ConfigError("degree elevation: negative count");
  out.degree = kv.degree + times;
  out.knots.clear();
  for (size_t i = 0; i < kv.knots.size();) {
    size_t j = i;
    while (j < kv.knots.size() && kv.knots[j] == kv.knots[i]) ++j;
    for (size_t r = 0; r < j - i + size_t(times); ++r) out.knots.push_back(kv.knots[i]);
    i = j;
  }
  const std::vector<double> g = greville(out);
  const Eigen::MatrixXd Bn = collocation_matrix(out, g), Bo = collocation_matrix(kv, g);
  return Bn.partialPivLu().solve(Bo);
}

SplineVolume apply_direction_matrix(const SplineVolume& vol, int d, const Eigen::MatrixXd& R,
                                    const KnotVector& kv_new) {
  const int n[3] = {vol.count(0), vol.count(1), vol.count(2)};
  if (R.cols() != n[d] || R.rows() != kv_new.size()) throw InternalError("apply_direction_matrix: size mismatch");
  SplineVolume out;
  out.basis = vol.basis;
  out.basis[size_t(d)] = kv_new;
  const bool rat = vol.rational();
  const int m[3] = {out.count(0), out.count(1), out.count(2)};
  out.control_points.setZero(Eigen::Index(m[0]) * m[1] * m[2], 3);
  Eigen::VectorXd hw;
  if (rat) hw.setZero(out.control_points.rows());
  const int stride_old[3] = {1, n[0], n[0] * n[1]}, stride_new[3] = {1, m[0], m[0] * m[1]};
  const int a = (d + 1) % 3, b = (d + 2) % 3;
  for (int ib = 0; ib < n[b]; ++ib)
    for (int ia = 0; ia < n[a]; ++ia) {
      const int base_old = ia * stride_old[a] + ib * stride_old[b];
      const int base_new = ia * stride_new[a] + ib * stride_new[b];
      for (int r = 0; r < m[d]; ++r)
        for (int c = 0; c < n[d]; ++c) {
          const double coef = R(r, c);
          if (coef == 0.0) continue;
          const int io = base_old + c * stride_old[d], in = base_new + r * stride_new[d];
          const double wt = rat ? vol.weights[io] : 1.0;
          out.control_points.row(in) += (coef * wt) * vol.control_points.row(io);
          if (rat) hw[in] += coef * wt;
        }
    }
  if (rat) {
    for (Eigen::Index i = 0; i < hw.size(); ++i) out.control_points.row(i) /= hw[i];
    out.weights = hw;
  }
  return out;
}

SplineVolume insert_knots(const SplineVolume& vol, int d, const std::vector<double>& knots) {
  KnotVector kv;
  const Eigen::MatrixXd R = knot_insertion_matrix(vol.basis[size_t(d)], knots, kv);
  return apply_direction_matrix(vol, d, R, kv);
}

SplineVolume elevate_degree(const SplineVolume& vol, int d, int times) {
  KnotVector kv;
  const Eigen::MatrixXd R = degree_elevation_matrix(vol.basis[size_t(d)], times, kv);
  return apply_direction_matrix(vol, d, R, kv);
}

}  // namespace hexsweep
