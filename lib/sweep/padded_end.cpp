#include "sweep/padded_end.h"

#include <algorithm>
#include <cmath>

#include "mesh/error.h"

namespace hexsweep {

double end_rim_angle(const std::vector<SliceLayout>& layers, int end, double scale) {
  if (layers.size() < 2) throw InternalError("end_rim_angle: need two layers");
  const LayoutTopology topo = layout_topology(layers.front().resolution);
  for (const SliceLayout& l : layers)
    if (l.V.rows() != topo.vertex_count) throw InternalError("end_rim_angle: layouts do not match their resolution");
  const int nr = topo.resolution.n_ring, nl = int(layers.size());
  const int e = end == 0 ? 0 : nl - 1, step = end == 0 ? 1 : -1;
  const SliceLayout& E = layers[size_t(e)];
  const double pi = std::acos(-1.0);
  std::vector<double> angles;
  for (int k = 0; k < topo.loop_length(); ++k) {
    const Vec3 rim = E.V.row(topo.ring_id(nr, k)).transpose();
    Vec3 cap = Vec3::Zero(), wall = Vec3::Zero();
    for (int r = nr - 1; r >= 0; --r) {
      cap = E.V.row(topo.ring_id(r, k)).transpose() - rim;
      if (cap.norm() >= scale) break;
    }
    for (int l = e + step; l >= 0 && l < nl; l += step) {
      wall = layers[size_t(l)].V.row(topo.ring_id(nr, k)).transpose() - rim;
      if (wall.norm() >= scale) break;
    }
    const double len = cap.norm() * wall.norm();
    angles.push_back(len > 0 ? std::acos(std::clamp(cap.dot(wall) / len, -1.0, 1.0)) * 180.0 / pi : 180.0);
  }
  std::nth_element(angles.begin(), angles.begin() + long(angles.size() / 2), angles.end());
  return angles[angles.size() / 2];
}

Vec3 layout_point(const SliceLayout& layout, const LayoutTopology& topo, double x, double y) {
  const int nu = topo.resolution.n_u, nv = topo.resolution.n_v, nr = topo.resolution.n_ring;
  auto P = [&](int id) { return Vec3(layout.V.row(id).transpose()); };
  auto cell = [](double s, int n, double& f) {
    const int i = std::clamp(int(std::floor(s)), 0, n - 1);
    f = std::clamp(s - i, 0.0, 1.0);
    return i;
  };
  if (x >= 0 && x <= nu && y >= 0 && y <= nv) {
    double fx, fy;
    const int i = cell(x, nu, fx), j = cell(y, nv, fy);
    return (1 - fx) * (1 - fy) * P(topo.inner_id(i, j)) + fx * (1 - fy) * P(topo.inner_id(i + 1, j)) +
           fx * fy * P(topo.inner_id(i + 1, j + 1)) + (1 - fx) * fy * P(topo.inner_id(i, j + 1));
  }
  // Outside Q: the side whose offset square is reached first, the ring
  // coordinate rho (distance outside Q in the max norm) and the position along
  // that side's ring loop, as a fraction of the side, scaled to its cells.
  const double d[4] = {-y, x - nu, y - nv, -x};
  const int side = int(std::max_element(d, d + 4) - d);
  const double rho = std::min(double(nr), d[side]);
  const int n_side = side % 2 == 0 ? nu : nv;
  double along = 0;
  switch (side) {
    case 0: along = (x + rho) / (nu + 2 * rho) * nu; break;
    case 1: along = (y + rho) / (nv + 2 * rho) * nv; break;
    case 2: along = (nu + rho - x) / (nu + 2 * rho) * nu; break;
    default: along = (nv + rho - y) / (nv + 2 * rho) * nv; break;
  }
  double fr, fa;
  const int r = cell(rho, nr, fr), a = cell(along, n_side, fa);
  const int k = topo.corner_offset[size_t(side)] + a;
  return (1 - fr) * (1 - fa) * P(topo.ring_id(r, k)) + (1 - fr) * fa * P(topo.ring_id(r, k + 1)) +
         fr * (1 - fa) * P(topo.ring_id(r + 1, k)) + fr * fa * P(topo.ring_id(r + 1, k + 1));
}

Eigen::MatrixX3d end_block_disk(const SliceLayout& layer, const LayoutTopology& topo, int t) {
  const int nu = topo.resolution.n_u, nv = topo.resolution.n_v;
  if (t < 0 || t > topo.resolution.n_ring) throw InternalError("end_block_disk: disk beyond the ring");
  Eigen::MatrixX3d D((nu + 1) * (nv + 1), 3);
  for (int b = 0; b <= nv; ++b)
    for (int a = 0; a <= nu; ++a) {
      const double x = -t + a * double(nu + 2 * t) / nu, y = -t + b * double(nv + 2 * t) / nv;
      D.row(topo.inner_id(a, b)) = layout_point(layer, topo, x, y).transpose();
    }
  // The perimeter must be ring t exactly (shared vertices), not up to rounding.
  for (int k = 0; k < topo.loop_length(); ++k) D.row(topo.perimeter[size_t(k)]) = layer.V.row(topo.ring_id(t, k));
  return D;
}

}  // namespace hexsweep
