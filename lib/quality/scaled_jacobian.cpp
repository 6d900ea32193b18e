// Verdict's hex scaled Jacobian (V_HexMetric.cpp, hex_scaled_jacobian), re-derived
// from its definition:
//   - 9 frames: the principal-axes frame at the centre (sums of the four edges
//     along each parametric direction) and the 8 corner frames (the three edges
//     leaving each corner, ordered as hex_topology::corner_frames);
//   - per frame det[e1 e2 e3] / (|e1| |e2| |e3|), the determinant of the
//     normalised frame; the result is the minimum over the 9 frames.
// Two documented departures from Verdict, both on degenerate input only:
//   - Verdict returns VERDICT_DBL_MAX (1e30) as soon as a frame has an edge
//     vector with squared length <= VERDICT_DBL_MIN (1e-30); we return 0
//     ("degenerate"), so a collapsed hex counts as inverted instead of as perfect.
//   - the minimum is clamped to [-1, 1] (it can exceed 1 by one rounding unit).
#include "quality/scaled_jacobian.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/error.h"

namespace hexsweep {

namespace {
constexpr double verdict_dbl_min = 1.0e-30;

// Normalised determinant of one frame; false when an edge is (numerically) zero.
bool frame_value(const Vec3& e1, const Vec3& e2, const Vec3& e3, double& value) {
  const double l1 = e1.squaredNorm(), l2 = e2.squaredNorm(), l3 = e3.squaredNorm();
  if (l1 <= verdict_dbl_min || l2 <= verdict_dbl_min || l3 <= verdict_dbl_min) return false;
  value = e1.dot(e2.cross(e3)) / std::sqrt(l1 * l2 * l3);
  return true;
}
}  // namespace

double hex_scaled_jacobian(const std::array<Vec3, 8>& p) {
  // Principal axes at the centre (Verdict's calc_hex_efg(1..3)).
  const Vec3 x1 = (p[1] + p[2] + p[5] + p[6]) - (p[0] + p[3] + p[4] + p[7]);
  const Vec3 x2 = (p[2] + p[3] + p[6] + p[7]) - (p[0] + p[1] + p[4] + p[5]);
  const Vec3 x3 = (p[4] + p[5] + p[6] + p[7]) - (p[0] + p[1] + p[2] + p[3]);
  double best = 0.0;
  if (!frame_value(x1, x2, x3, best)) return 0.0;
  for (int c = 0; c < 8; ++c) {
    const auto& f = hex_topology::corner_frames[c];
    double v = 0.0;
    if (!frame_value(p[f[0]] - p[c], p[f[1]] - p[c], p[f[2]] - p[c], v)) return 0.0;
    best = std::min(best, v);
  }
  if (std::isnan(best)) return 0.0;
  return std::clamp(best, -1.0, 1.0);
}

Eigen::VectorXd scaled_jacobians(const HexMesh& mesh) {
  const Eigen::Index n = mesh.H.rows(), nv = mesh.V.rows();
  for (Eigen::Index h = 0; h < n; ++h)
    for (int k = 0; k < 8; ++k)
      if (mesh.H(h, k) < 0 || mesh.H(h, k) >= nv)
        throw InputError("mesh", "hex " + std::to_string(h) + " refers to vertex " +
                                     std::to_string(mesh.H(h, k)) + " of " + std::to_string(nv));
  Eigen::VectorXd sj(n);
  tbb::parallel_for(Eigen::Index(0), n, [&](Eigen::Index h) {
    std::array<Vec3, 8> p;
    for (int k = 0; k < 8; ++k) p[size_t(k)] = mesh.V.row(mesh.H(h, k)).transpose();
    sj[h] = hex_scaled_jacobian(p);
  });
  return sj;
}

QualitySummary summarize_quality(const Eigen::VectorXd& values, std::vector<double> bin_edges) {
  QualitySummary s;
  if (bin_edges.empty()) {
    bin_edges.push_back(-1.0);
    for (int k = 0; k <= 10; ++k) bin_edges.push_back(k / 10.0);
  }
  for (size_t k = 1; k < bin_edges.size(); ++k)
    if (!(bin_edges[k] > bin_edges[k - 1])) throw ConfigError("histogram bin edges must increase");
  s.bin_edges = bin_edges;
  s.histogram.assign(bin_edges.size() - 1, 0);
  const Eigen::Index n = values.size();
  if (n == 0) return s;
  s.min = values.minCoeff();
  s.mean = values.mean();
  for (Eigen::Index e = 0; e < n; ++e) {
    const double v = values[e];
    if (v <= 0.0) ++s.inverted;
    // Bins are (edge_k, edge_k+1] except the first, which includes its lower edge,
    // so with the default edges the first bin [-1, 0] is exactly the inverted or
    // degenerate elements; values outside all bins go to the nearest end bin.
    auto it = std::lower_bound(bin_edges.begin(), bin_edges.end(), v);
    long bin = long(it - bin_edges.begin()) - 1;
    bin = std::clamp(bin, 0L, long(s.histogram.size()) - 1);
    ++s.histogram[size_t(bin)];
  }
  std::vector<int> order(static_cast<size_t>(n));
  for (Eigen::Index e = 0; e < n; ++e) order[size_t(e)] = int(e);
  const size_t worst = std::min<size_t>(10, order.size());
  std::partial_sort(order.begin(), order.begin() + long(worst), order.end(), [&](int a, int b) {
    return values[a] < values[b] || (values[a] == values[b] && a < b);
  });
  s.worst.assign(order.begin(), order.begin() + long(worst));
  return s;
}

}  // namespace hexsweep
