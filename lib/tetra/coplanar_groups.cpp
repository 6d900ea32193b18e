#include "tetra/coplanar_groups.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace hexsweep {

Eigen::VectorXi coplanar_groups(const SurfaceMesh& surface, double tolerance) {
  const Eigen::Index nf = surface.F.rows();
  const double eps = tolerance * bounding_box_diagonal(surface.V);
  // TetGen merges two same-marker facets only when their dihedral angle is at
  // least 179.9 degrees (its -p facet_ang_tol). Within 0.05 degrees of the
  // first triangle's normal, any two neighbours are within 0.1 of each other,
  // so TetGen merges every group it is given. A sliver whose corners are in
  // the plane to rounding but whose normal is not (CGAL's mpi_triang: 12
  // degrees) stays out: given the same marker, TetGen refined it for minutes.
  const double min_cos = std::cos(0.05 * M_PI / 180.0);

  // Triangles across each undirected edge: sort (edge, triangle) pairs.
  std::vector<std::pair<std::pair<int, int>, int>> edges;
  edges.reserve(size_t(3 * nf));
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = surface.F(f, k), b = surface.F(f, (k + 1) % 3);
      edges.push_back({{std::min(a, b), std::max(a, b)}, int(f)});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(nf));
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    for (size_t p = i; p < j; ++p)
      for (size_t q = i; q < j; ++q)
        if (p != q) neighbours[size_t(edges[p].second)].push_back(edges[q].second);
    i = j;
  }

  auto normal = [&](Eigen::Index f) -> Vec3 {
    const Vec3 a = surface.V.row(surface.F(f, 0)), b = surface.V.row(surface.F(f, 1)),
               c = surface.V.row(surface.F(f, 2));
    const Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
  };

  Eigen::VectorXi group = Eigen::VectorXi::Constant(nf, -1);
  int n_groups = 0;
  std::vector<int> stack;
  for (Eigen::Index seed = 0; seed < nf; ++seed) {
    if (group[seed] >= 0) continue;
    const int g = n_groups++;
    group[seed] = g;
    const Vec3 n = normal(seed);
    if (n.isZero()) continue;
    const Vec3 origin = surface.V.row(surface.F(seed, 0));
    stack.assign(1, int(seed));
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int h : neighbours[size_t(f)]) {
        if (group[h] >= 0 || normal(h).dot(n) < min_cos) continue;
        bool in_plane = true;
        for (int k = 0; k < 3 && in_plane; ++k)
          in_plane = std::abs((surface.V.row(surface.F(h, k)).transpose() - origin).dot(n)) <= eps;
        if (!in_plane) continue;
        group[h] = g;
        stack.push_back(h);
      }
    }
  }
  return group;
}

double flat_face_share(const Eigen::VectorXi& groups) {
  if (groups.size() == 0) return 0;
  std::vector<int> size(static_cast<size_t>(groups.maxCoeff() + 1), 0);
  for (Eigen::Index f = 0; f < groups.size(); ++f) ++size[size_t(groups[f])];
  double shared = 0;
  for (Eigen::Index f = 0; f < groups.size(); ++f) shared += size[size_t(groups[f])] > 1;
  return shared / double(groups.size());
}

}  // namespace hexsweep
