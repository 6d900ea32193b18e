#include "spline/refine.h"

#include <Eigen/LU>
#include <utility>
#include <vector>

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
    const int s = find_span(out, t);
    // Boehm on the rows of R (O(n * n_old) per knot, no dense step matrix):
    // rows <= s-p stay, rows s-p+1..s blend neighbours, rows > s shift by one.
    Eigen::MatrixXd Rn(n + 1, R.cols());
    Rn.topRows(s - p + 1) = R.topRows(s - p + 1);
    for (int i = s - p + 1; i <= s; ++i) {
      const double a = (t - U[size_t(i)]) / (U[size_t(i + p)] - U[size_t(i)]);
      Rn.row(i) = a * R.row(i) + (1.0 - a) * R.row(i - 1);
    }
    Rn.bottomRows(n - s) = R.bottomRows(n - s);
    R.swap(Rn);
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
  // Non-zeros of R per row (refinement matrices are banded).
  std::vector<std::vector<std::pair<int, double>>> nz(static_cast<size_t>(m[d]));
  for (int r = 0; r < m[d]; ++r)
    for (int c = 0; c < n[d]; ++c)
      if (R(r, c) != 0.0) nz[size_t(r)].emplace_back(c, R(r, c));
  for (int ib = 0; ib < n[b]; ++ib)
    for (int ia = 0; ia < n[a]; ++ia) {
      const int base_old = ia * stride_old[a] + ib * stride_old[b];
      const int base_new = ia * stride_new[a] + ib * stride_new[b];
      for (int r = 0; r < m[d]; ++r)
        for (const auto& nzc : nz[size_t(r)]) {
          const int c = nzc.first;
          const double coef = nzc.second;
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
