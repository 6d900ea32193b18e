#include "tetra/coplanar_groups.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mesh/triangle_adjacency.h"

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

  const std::vector<std::vector<int>> neighbours = triangle_neighbours(surface);
  const std::vector<Vec3> normal = unit_triangle_normals(surface);

  Eigen::VectorXi group = Eigen::VectorXi::Constant(nf, -1);
  int n_groups = 0;
  std::vector<int> stack;
  for (Eigen::Index seed = 0; seed < nf; ++seed) {
    if (group[seed] >= 0) continue;
    const int g = n_groups++;
    group[seed] = g;
    const Vec3 n = normal[size_t(seed)];
    if (n.isZero()) continue;
    const Vec3 origin = surface.V.row(surface.F(seed, 0));
    stack.assign(1, int(seed));
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int h : neighbours[size_t(f)]) {
        if (group[h] >= 0 || normal[size_t(h)].dot(n) < min_cos) continue;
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
