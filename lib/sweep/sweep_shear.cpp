#include "sweep/sweep_shear.h"

#include <algorithm>
#include <cmath>

namespace hexsweep {

SweepShear sweep_shear(const HexMesh& mesh, const Eigen::VectorXi& hex_layer, int n_layers) {
  SweepShear s;
  n_layers = std::max(n_layers, hex_layer.size() ? hex_layer.maxCoeff() + 1 : 0);
  s.layer_mean_deg.assign(size_t(std::max(0, n_layers)), 0.0);
  std::vector<long> edges(s.layer_mean_deg.size(), 0);
  const double deg = 180.0 / std::acos(-1.0);
  long total = 0;
  for (Eigen::Index h = 0; h < mesh.H.rows(); ++h) {
    Vec3 p[8];
    for (int c = 0; c < 8; ++c) p[c] = mesh.V.row(mesh.H(h, c)).transpose();
    const Vec3 n = (p[2] - p[0]).cross(p[3] - p[1]);
    const int l = h < hex_layer.size() ? hex_layer[h] : -1;
    if (!(n.norm() > 0)) continue;
    for (int k = 0; k < 4; ++k) {
      const Vec3 e = p[k + 4] - p[k];
      if (!(e.norm() > 0)) continue;
      const double a = std::acos(std::clamp(e.dot(n) / (e.norm() * n.norm()), -1.0, 1.0)) * deg;
      s.mean_deg += a;
      s.max_deg = std::max(s.max_deg, a);
      ++total;
      if (l >= 0 && size_t(l) < edges.size()) {
        s.layer_mean_deg[size_t(l)] += a;
        ++edges[size_t(l)];
      }
    }
  }
  if (total > 0) s.mean_deg /= double(total);
  for (size_t l = 0; l < edges.size(); ++l)
    if (edges[l] > 0) s.layer_mean_deg[l] /= double(edges[l]);
  return s;
}

}  // namespace hexsweep
