#pragma once
// Synthetic flattened disk slices for skeleton2d tests: a star-shaped polygon
// r(theta) triangulated on a polar grid (centre fan + quads split in two), uv =
// the 2D coordinates, V = lift(uv) (a smooth graph over the plane), boundary
// loop = the outer ring, counter-clockwise. `rotate` shifts the angular
// sampling (a different triangulation of the same shape).
#include <cmath>
#include <functional>

#include "slice/slice.h"

namespace hexsweep::test {

inline SliceComponent star_slice(const std::function<double(double)>& radius, int around = 96, int rings = 12,
                                 const std::function<Vec3(const Vec2&)>& lift = {}, int level = 0,
                                 double value = 0, const Vec2& centre = Vec2::Zero(), double rotate = 0) {
  SliceComponent s;
  s.level = level;
  s.component = 0;
  s.value = value;
  const int nv = 1 + around * rings;
  s.uv.resize(nv, 2);
  s.uv.row(0) = centre.transpose();
  for (int r = 1; r <= rings; ++r)
    for (int k = 0; k < around; ++k) {
      // `rotate` only moves where the boundary is sampled, not the shape.
      const double ph = 2 * M_PI * k / around + rotate;
      const double rr = radius(ph) * double(r) / rings;
      s.uv.row(1 + (r - 1) * around + k) = (centre + rr * Vec2(std::cos(ph), std::sin(ph))).transpose();
    }
  auto id = [&](int r, int k) { return r == 0 ? 0 : 1 + (r - 1) * around + ((k % around) + around) % around; };
  std::vector<Eigen::Vector3i> tris;
  for (int k = 0; k < around; ++k) tris.emplace_back(0, id(1, k), id(1, k + 1));
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < around; ++k) {
      tris.emplace_back(id(r, k), id(r + 1, k), id(r + 1, k + 1));
      tris.emplace_back(id(r, k), id(r + 1, k + 1), id(r, k + 1));
    }
  s.F.resize(int(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i) s.F.row(int(i)) = tris[i].transpose();
  s.V.resize(nv, 3);
  for (int i = 0; i < nv; ++i) {
    const Vec2 x = s.uv.row(i).transpose();
    s.V.row(i) = lift ? lift(x).transpose() : Vec3(x.x(), x.y(), value).transpose();
  }
  s.edge = Eigen::MatrixX2i::Zero(nv, 2);
  s.t = Eigen::VectorXd::Zero(nv);
  s.tet = Eigen::VectorXi::Zero(s.F.rows());
  std::vector<int> loop;
  for (int k = 0; k < around; ++k) loop.push_back(id(rings, k));
  s.boundary_loops = {loop};
  s.is_disk = true;
  s.flattening = "synthetic";
  return s;
}

inline SliceComponent ellipse_slice(double a, double b, int around = 96, int rings = 12, double z = 0,
                                    int level = 0, double rotate = 0) {
  return star_slice([a, b](double th) { return a * b / std::hypot(b * std::cos(th), a * std::sin(th)); },
                    around, rings, [z](const Vec2& x) { return Vec3(x.x(), x.y(), z); }, level, z,
                    Vec2::Zero(), rotate);
}

// Peanut / dumbbell: two lobes along x joined by a neck of relative width `neck`.
inline SliceComponent dumbbell_slice(double neck = 0.45, int around = 160, int rings = 16) {
  return star_slice(
      [neck](double th) {
        const double c = std::cos(th), s = std::sin(th);
        return 2.0 * (neck + (1 - neck) * c * c) / std::sqrt(c * c + 0.6 * s * s) * 0.8;
      },
      around, rings,
      [](const Vec2& x) { return Vec3(x.x(), x.y(), 0.15 * std::sin(x.x()) + 0.1 * x.y() * x.y()); });
}

}  // namespace hexsweep::test
