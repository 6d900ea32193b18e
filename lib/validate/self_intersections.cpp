#include "validate/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <vector>

#include "mesh/error.h"

namespace hexsweep {

bool surface_self_intersects(const SurfaceMesh& m, std::pair<int, int>* pair) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  namespace PMP = CGAL::Polygon_mesh_processing;
  Mesh sm;
  std::vector<Mesh::Vertex_index> vi;
  vi.reserve(size_t(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) vi.push_back(sm.add_vertex(K::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    // Face indices in `sm` equal rows of m.F because faces are added in order.
    if (sm.add_face(vi[size_t(m.F(f, 0))], vi[size_t(m.F(f, 1))], vi[size_t(m.F(f, 2))]) == Mesh::null_face())
      throw InternalError("self-intersection test: face " + std::to_string(f) + " is not manifold");
  }
  if (!PMP::does_self_intersect(sm)) return false;
  if (pair) {
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> hits;
    PMP::self_intersections(sm, std::back_inserter(hits));
    if (!hits.empty()) *pair = {int(hits[0].first), int(hits[0].second)};
  }
  return true;
}

}  // namespace hexsweep
