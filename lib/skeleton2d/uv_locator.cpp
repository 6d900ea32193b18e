#include "skeleton2d/uv_locator.h"

#include <algorithm>
#include <cmath>

namespace hexsweep {

UvLocator::UvLocator(const SliceComponent& s) : s_(&s) {
  const Vec2 lo = s.uv.colwise().minCoeff().transpose(), hi = s.uv.colwise().maxCoeff().transpose();
  const Vec2 ext = (hi - lo).cwiseMax(1e-12);
  const double cells = std::max(1.0, double(s.F.rows()) / 2);
  h_ = std::sqrt(ext.x() * ext.y() / cells);
  h_ = std::max(h_, ext.maxCoeff() / 512);
  lo_ = lo;
  nx_ = int(ext.x() / h_) + 1;
  ny_ = int(ext.y() / h_) + 1;
  std::vector<std::vector<int>> cell(size_t(nx_) * ny_);
  for (int f = 0; f < s.F.rows(); ++f) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int k = 0; k < 3; ++k) {
      const int v = s.F(f, k);
      x0 = std::min(x0, s.uv(v, 0)), x1 = std::max(x1, s.uv(v, 0));
      y0 = std::min(y0, s.uv(v, 1)), y1 = std::max(y1, s.uv(v, 1));
    }
    const int i0 = std::clamp(int((x0 - lo_.x()) / h_), 0, nx_ - 1), i1 = std::clamp(int((x1 - lo_.x()) / h_), 0, nx_ - 1);
    const int j0 = std::clamp(int((y0 - lo_.y()) / h_), 0, ny_ - 1), j1 = std::clamp(int((y1 - lo_.y()) / h_), 0, ny_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cell[size_t(j) * nx_ + i].push_back(f);
  }
  start_.assign(cell.size() + 1, 0);
  for (size_t c = 0; c < cell.size(); ++c) start_[c + 1] = start_[c] + int(cell[c].size());
  for (auto& c : cell) items_.insert(items_.end(), c.begin(), c.end());
}

bool UvLocator::bary_of(int f, const Vec2& x, Eigen::Vector3d& l) const {
  const Vec2 a = s_->uv.row(s_->F(f, 0)).transpose(), b = s_->uv.row(s_->F(f, 1)).transpose(),
             c = s_->uv.row(s_->F(f, 2)).transpose();
  auto cr = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double area = cr(b - a, c - a);
  if (area == 0) return false;
  l(0) = cr(b - x, c - x) / area;
  l(1) = cr(c - x, a - x) / area;
  l(2) = 1 - l(0) - l(1);
  return true;
}

int UvLocator::locate(const Vec2& x, Eigen::Vector3d* bary) const {
  const int ci = std::clamp(int((x.x() - lo_.x()) / h_), 0, nx_ - 1);
  const int cj = std::clamp(int((x.y() - lo_.y()) / h_), 0, ny_ - 1);
  int best = -1;
  double best_min = -1e300;
  Eigen::Vector3d bl = Eigen::Vector3d::Constant(1.0 / 3), l;
  for (int r = 0; r <= std::max(nx_, ny_); ++r) {
    for (int j = cj - r; j <= cj + r; ++j)
      for (int i = ci - r; i <= ci + r; ++i) {
        if (std::max(std::abs(i - ci), std::abs(j - cj)) != r) continue;
        if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
        const size_t c = size_t(j) * nx_ + i;
        for (int q = start_[c]; q < start_[c + 1]; ++q) {
          const int f = items_[size_t(q)];
          if (!bary_of(f, x, l)) continue;
          const double m = l.minCoeff();
          if (m > best_min) best_min = m, best = f, bl = l;
        }
      }
    if (best >= 0 && (best_min >= -1e-12 || r >= 2)) break;
  }
  if (best < 0) best = 0;
  bl = bl.cwiseMax(0.0);
  bl /= bl.sum();
  if (bary) *bary = bl;
  return best;
}

Vec3 UvLocator::to_3d(const Vec2& x) const {
  Eigen::Vector3d l;
  const int f = locate(x, &l);
  return l(0) * s_->V.row(s_->F(f, 0)).transpose() + l(1) * s_->V.row(s_->F(f, 1)).transpose() +
         l(2) * s_->V.row(s_->F(f, 2)).transpose();
}

}  // namespace hexsweep
