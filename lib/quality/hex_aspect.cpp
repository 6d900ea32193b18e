#include "quality/hex_aspect.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexsweep {

double hex_aspect_ratio(const Vec3* p) {
  const double a = ((p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7])).norm();
  const double b = ((p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5])).norm();
  const double c = ((p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3])).norm();
  const double lo = std::min({a, b, c}), hi = std::max({a, b, c});
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

double hex_edge_ratio(const Vec3* p) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const auto& e : hex_topology::edges) {
    const double l = (p[e[1]] - p[e[0]]).norm();
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

AspectSummary summarize_aspect(const HexMesh& mesh) {
  AspectSummary s;
  long n = 0;
  for (Eigen::Index h = 0; h < mesh.H.rows(); ++h) {
    Vec3 p[8];
    for (int c = 0; c < 8; ++c) p[c] = mesh.V.row(mesh.H(h, c)).transpose();
    s.edge_ratio_max = std::max(s.edge_ratio_max, hex_edge_ratio(p));
    const double r = hex_aspect_ratio(p);
    if (!std::isfinite(r)) {
      ++s.degenerate;
      continue;
    }
    s.mean += r;
    s.max = std::max(s.max, r);
    ++n;
  }
  if (n > 0) s.mean /= double(n);
  if (s.degenerate > 0) s.max = std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace hexsweep
