#include "skeleton2d/corners.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "mesh/error.h"

namespace hexsweep {
namespace {

// Kept medial vertices along the path from end point a to end point b.
std::vector<int> path_between(const MedialAxis& m, int a, int b) {
  std::vector<int> path{a};
  int prev = -1, cur = a;
  while (cur != b) {
    int next = -1;
    for (int w : m.adjacency[size_t(cur)])
      if (m.kept[size_t(w)] && w != prev) next = w;
    if (next < 0) return {};
    prev = cur;
    cur = next;
    path.push_back(cur);
    if (path.size() > m.kept.size()) return {};
  }
  return path;
}

// The two feet shared by consecutive medial vertices u and w (their common edge).
bool shared_feet(const MedialAxis& m, int u, int w, int& f0, int& f1) {
  int found[2], c = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (m.feet(u, i) == m.feet(w, j) && c < 2) found[c++] = m.feet(u, i);
  if (c != 2) return false;
  f0 = found[0];
  f1 = found[1];
  return true;
}

// Trace along `path` (from its first vertex) until the separation angle of the
// feet of the current medial vertex exceeds `angle`; returns the index in path
// and the two feet, or -1.
int trace(const MedialAxis& m, const std::vector<int>& path, double angle, double min_radius, int& f0,
          int& f1) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    int a, b;
    if (!shared_feet(m, path[i], path[i + 1], a, b)) return -1;
    if (m.radius(path[i]) < min_radius) continue;
    const Vec2 c = m.centre.row(path[i]).transpose();
    const Vec2 da = m.samples.row(a).transpose() - c, db = m.samples.row(b).transpose() - c;
    const double ang = std::atan2(std::abs(cross2(da, db)), da.dot(db));
    if (ang > angle) {
      f0 = a;
      f1 = b;
      return int(i);
    }
  }
  return -1;
}

}  // namespace

SliceCorners extract_corners(const BoundaryCurve& curve, const CornerConfig& cfg, MedialAxis* axis_out) {
  MedialAxis m = medial_axis(curve, cfg.medial);
  SliceCorners out;
  out.end_points = int(m.end_points.size());
  out.branch_points = int(m.branch_points.size());
  out.max_radius = m.radius.size() ? m.radius.maxCoeff() : 0;

  // PCA of the kept medial vertices (direction), and of the kept vertices whose
  // radius is within lambda_radius_fraction of the largest (roundness lambda).
  auto pca = [&](double rmin, Vec2* dir) {
    std::vector<int> kept;
    for (int v = 0; v < int(m.kept.size()); ++v)
      if (m.kept[size_t(v)] && m.radius(v) >= rmin) kept.push_back(v);
    Vec2 mean = Vec2::Zero();
    for (int v : kept) mean += m.centre.row(v).transpose();
    mean /= double(std::max<size_t>(1, kept.size()));
    Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
    for (int v : kept) {
      const Vec2 d = m.centre.row(v).transpose() - mean;
      C += d * d.transpose();
    }
    C /= double(std::max<size_t>(1, kept.size()));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    if (dir) *dir = es.eigenvectors().col(1).normalized();
    return Eigen::Vector2d(std::max(es.eigenvalues()(1), 0.0), std::max(es.eigenvalues()(0), 0.0));
  };
  pca(-1, &out.axis);
  const Eigen::Vector2d l = pca(cfg.lambda_radius_fraction * out.max_radius, nullptr);
  // Regularised ratio: an axis that collapsed to a few points near the centre
  // (round slice) must read as round, not as a perfect line.
  const double sigma2 = std::pow(cfg.lambda_regularisation * out.max_radius, 2);
  out.lambda = (l(0) + sigma2) > 0 ? std::min(1e6, std::sqrt((l(0) + sigma2) / std::max(l(1) + sigma2, 1e-300))) : 1.0;

  const double min_gap = cfg.min_gap_ratio * curve.length();
  const double angle = cfg.separation_angle_deg * M_PI / 180.0;
  bool done = false;
  if (m.end_points.size() == 2 && out.lambda >= cfg.epsilon) {
    const std::vector<int> path = path_between(m, m.end_points[0], m.end_points[1]);
    std::vector<int> rev(path.rbegin(), path.rend());
    int a0, a1, b0, b1;
    const double rmin = cfg.min_radius_fraction * out.max_radius;
    const int ia = path.empty() ? -1 : trace(m, path, angle, rmin, a0, a1);
    const int ib = path.empty() ? -1 : trace(m, rev, angle, rmin, b0, b1);
    if (ia >= 0 && ib >= 0 && ia < int(path.size()) - 1 - ib) {
      const int f[4] = {a0, a1, b0, b1};
      for (int k = 0; k < 4; ++k) out.p[size_t(k)] = point_at_arc(curve, m.sample_s(f[k]));
      sort_ccw(out.p);
      std::array<double, 4> s;
      for (int k = 0; k < 4; ++k) s[size_t(k)] = out.p[size_t(k)].s;
      if (cyclic_order_ok(curve, s, min_gap)) {
        out.rule = "two-ends";
        done = true;
      }
    }
  }
  if (!done) {
    // Bounding box of the slice in the frame (v, v^perp), its corners CCW.
    const Vec2 v = out.axis, w(-v.y(), v.x());
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int i = 0; i < curve.size(); ++i) {
      const Vec2 x = curve.uv.row(i).transpose();
      const double a = x.dot(v), b = x.dot(w);
      lo[0] = std::min(lo[0], a), hi[0] = std::max(hi[0], a);
      lo[1] = std::min(lo[1], b), hi[1] = std::max(hi[1], b);
    }
    const Vec2 box[4] = {lo[0] * v + lo[1] * w, hi[0] * v + lo[1] * w, hi[0] * v + hi[1] * w,
                         lo[0] * v + hi[1] * w};
    for (int k = 0; k < 4; ++k) out.p[size_t(k)] = closest_point_uv(curve, box[k]);
    sort_ccw(out.p);
    std::array<double, 4> s;
    for (int k = 0; k < 4; ++k) s[size_t(k)] = out.p[size_t(k)].s;
    if (!cyclic_order_ok(curve, s, min_gap)) {
      // Degenerate box (e.g. a long thin slice): spread from the first corner by arc length.
      const double s0 = out.p[0].s;
      for (int k = 0; k < 4; ++k) out.p[size_t(k)] = point_at_arc(curve, s0 + k * curve.length() / 4);
      sort_ccw(out.p);
      out.rule = "arc-spread";
    } else {
      out.rule = "pca-box";
    }
  }
  if (axis_out) *axis_out = std::move(m);
  return out;
}

}  // namespace hexsweep
