#include "skeleton2d/polygon2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexsweep {

double signed_area(const Eigen::MatrixX2d& P) {
  double a = 0;
  const int n = int(P.rows());
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    a += P(i, 0) * P(j, 1) - P(j, 0) * P(i, 1);
  }
  return 0.5 * a;
}

bool point_in_polygon(const Eigen::MatrixX2d& P, const Vec2& x) {
  bool in = false;
  const int n = int(P.rows());
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const double yi = P(i, 1), yj = P(j, 1);
    if ((yi > x.y()) != (yj > x.y())) {
      const double xc = P(j, 0) + (x.y() - yj) * (P(i, 0) - P(j, 0)) / (yi - yj);
      if (x.x() < xc) in = !in;
    }
  }
  return in;
}

Eigen::VectorXd polyline_arc(const Eigen::MatrixX2d& P, bool closed) {
  const int n = int(P.rows());
  const int m = closed ? n + 1 : n;
  Eigen::VectorXd arc(std::max(m, 1));
  arc(0) = 0;
  for (int i = 1; i < m; ++i) arc(i) = arc(i - 1) + (P.row(i % n) - P.row(i - 1)).norm();
  return arc;
}

Vec2 sample_polyline(const Eigen::MatrixX2d& P, const Eigen::VectorXd& arc, double s) {
  const int n = int(P.rows());
  const int m = int(arc.size());
  if (s <= 0) return P.row(0).transpose();
  if (s >= arc(m - 1)) return P.row((m - 1) % n).transpose();
  const int k = int(std::upper_bound(arc.data(), arc.data() + m, s) - arc.data()) - 1;
  const double len = arc(k + 1) - arc(k);
  const double t = len > 0 ? (s - arc(k)) / len : 0;
  return (1 - t) * P.row(k).transpose() + t * P.row((k + 1) % n).transpose();
}

Eigen::MatrixX2d resample_polyline(const Eigen::MatrixX2d& P, bool closed, int m) {
  const Eigen::VectorXd arc = polyline_arc(P, closed);
  const double L = arc(arc.size() - 1);
  const int rows = closed ? m : m + 1;
  Eigen::MatrixX2d R(rows, 2);
  for (int i = 0; i < rows; ++i) R.row(i) = sample_polyline(P, arc, L * double(i) / m).transpose();
  if (!closed) R.row(m) = P.row(P.rows() - 1);
  return R;
}

SegmentGrid::SegmentGrid(const Eigen::MatrixX2d& P) : P_(P), n_(int(P.rows())) {
  const Vec2 lo = P.colwise().minCoeff().transpose(), hi = P.colwise().maxCoeff().transpose();
  const Vec2 ext = (hi - lo).cwiseMax(1e-12);
  // About one segment per cell on average.
  const double cells = std::max(1.0, double(n_));
  h_ = std::sqrt(ext.x() * ext.y() / cells);
  h_ = std::max(h_, std::max(ext.x(), ext.y()) / 256.0);
  lo_ = lo - Vec2::Constant(1e-9 + 1e-9 * ext.maxCoeff());
  nx_ = std::max(1, int(std::ceil(ext.x() / h_)) + 1);
  ny_ = std::max(1, int(std::ceil(ext.y() / h_)) + 1);
  std::vector<std::vector<int>> cell(size_t(nx_) * size_t(ny_));
  for (int k = 0; k < n_; ++k) {
    const Vec2 a = P.row(k).transpose(), b = P.row((k + 1) % n_).transpose();
    const int x0 = std::clamp(int((std::min(a.x(), b.x()) - lo_.x()) / h_), 0, nx_ - 1);
    const int x1 = std::clamp(int((std::max(a.x(), b.x()) - lo_.x()) / h_), 0, nx_ - 1);
    const int y0 = std::clamp(int((std::min(a.y(), b.y()) - lo_.y()) / h_), 0, ny_ - 1);
    const int y1 = std::clamp(int((std::max(a.y(), b.y()) - lo_.y()) / h_), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cell[size_t(y) * nx_ + x].push_back(k);
  }
  start_.assign(cell.size() + 1, 0);
  for (size_t c = 0; c < cell.size(); ++c) start_[c + 1] = start_[c] + int(cell[c].size());
  items_.reserve(size_t(start_.back()));
  for (auto& c : cell) items_.insert(items_.end(), c.begin(), c.end());
}

double SegmentGrid::closest(const Vec2& x, int* segment, double* t, Vec2* foot) const {
  double best = std::numeric_limits<double>::infinity();
  int best_k = -1;
  double best_t = 0;
  Vec2 best_f = x;
  const int cx = std::clamp(int((x.x() - lo_.x()) / h_), 0, nx_ - 1);
  const int cy = std::clamp(int((x.y() - lo_.y()) / h_), 0, ny_ - 1);
  // Distance from x to the outside of the grid box (so rings beyond it are empty).
  const int rmax = std::max(nx_, ny_);
  for (int r = 0; r <= rmax; ++r) {
    // Every segment outside ring r is at least (r) * h away minus the offset inside the cell.
    if (best_k >= 0 && best < (r - 1) * h_) break;
    for (int y = cy - r; y <= cy + r; ++y) {
      if (y < 0 || y >= ny_) continue;
      const bool edge_row = (y == cy - r || y == cy + r);
      for (int xx = cx - r; xx <= cx + r; xx += edge_row ? 1 : 2 * std::max(r, 1)) {
        if (xx < 0 || xx >= nx_) continue;
        const size_t c = size_t(y) * nx_ + xx;
        for (int q = start_[c]; q < start_[c + 1]; ++q) {
          const int k = items_[size_t(q)];
          double tt;
          const Vec2 f = closest_on_segment(x, P_.row(k).transpose(), P_.row((k + 1) % n_).transpose(), &tt);
          const double d = (f - x).norm();
          if (d < best) {
            best = d;
            best_k = k;
            best_t = tt;
            best_f = f;
          }
        }
        if (r == 0) break;
      }
    }
  }
  if (segment) *segment = best_k;
  if (t) *t = best_t;
  if (foot) *foot = best_f;
  return best;
}

}  // namespace hexsweep
