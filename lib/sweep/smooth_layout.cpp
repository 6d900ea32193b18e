#include "sweep/smooth_layout.h"

#include <algorithm>
#include <vector>

#include "mesh/error.h"

namespace hexsweep {

double smooth_layout(SliceLayout& layout, int iterations, double relaxation) {
  const LayoutTopology topo = layout_topology(layout.resolution);
  const int n = topo.vertex_count;
  if (layout.V.rows() != n) throw InternalError("smooth_layout: layout does not match its resolution");
  std::vector<std::vector<int>> nb(static_cast<size_t>(n));
  std::vector<std::vector<int>> quads_of(static_cast<size_t>(n));
  for (int q = 0; q < topo.quads.rows(); ++q)
    for (int c = 0; c < 4; ++c) {
      const int a = topo.quads(q, c), b = topo.quads(q, (c + 1) % 4);
      nb[size_t(a)].push_back(b);
      nb[size_t(b)].push_back(a);
      quads_of[size_t(a)].push_back(q);
    }
  for (auto& l : nb) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  std::vector<char> fixed(size_t(n), 0);
  for (int v : topo.boundary_loop) fixed[size_t(v)] = 1;
  const Eigen::MatrixX3d start = layout.V;
  Eigen::MatrixX3d next = layout.V;
  for (int it = 0; it < iterations; ++it) {
    for (int v = 0; v < n; ++v) {
      if (fixed[size_t(v)]) continue;
      Vec3 m = Vec3::Zero();
      for (int w : nb[size_t(v)]) m += layout.V.row(w).transpose();
      m /= double(nb[size_t(v)].size());
      Vec3 normal = Vec3::Zero();
      for (int q : quads_of[size_t(v)]) {
        const Vec3 p0 = layout.V.row(topo.quads(q, 0)), p1 = layout.V.row(topo.quads(q, 1));
        const Vec3 p2 = layout.V.row(topo.quads(q, 2)), p3 = layout.V.row(topo.quads(q, 3));
        normal += (p2 - p0).cross(p3 - p1);
      }
      Vec3 d = relaxation * (m - layout.V.row(v).transpose());
      if (normal.norm() > 0) {
        normal.normalize();
        d -= d.dot(normal) * normal;
      }
      next.row(v) = layout.V.row(v) + d.transpose();
    }
    layout.V = next;  // Jacobi: symmetric, order independent
  }
  for (size_t c = 0; c < 4; ++c) layout.inner_corners[c] = layout.V.row(topo.inner_corner[c]).transpose();
  return (layout.V - start).rowwise().norm().maxCoeff();
}

}  // namespace hexsweep
