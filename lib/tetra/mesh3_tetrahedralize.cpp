// tetrahedralize_mesh3: CGAL Mesh_3 on a Surface_mesh polyhedral domain.
#include "tetra/mesh3_tetrahedralize.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <unordered_map>
#include <vector>

#include "mesh/error.h"

namespace hexsweep {

TetMesh tetrahedralize_mesh3(const SurfaceMesh& surface, double h, double feature_angle_deg) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Polyhedron = CGAL::Surface_mesh<K::Point_3>;
  using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K, Polyhedron>;
  using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
  using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
  using Criteria = CGAL::Mesh_criteria_3<Tr>;

  Polyhedron poly;
  std::vector<Polyhedron::Vertex_index> vs;
  for (Eigen::Index i = 0; i < surface.V.rows(); ++i)
    vs.push_back(poly.add_vertex(K::Point_3(surface.V(i, 0), surface.V(i, 1), surface.V(i, 2))));
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f)
    poly.add_face(vs[size_t(surface.F(f, 0))], vs[size_t(surface.F(f, 1))], vs[size_t(surface.F(f, 2))]);

  Domain domain(poly);
  domain.detect_features(feature_angle_deg);
  namespace p = CGAL::parameters;
  const Criteria criteria(p::edge_size = h, p::facet_angle = 25, p::facet_size = h, p::facet_distance = h / 10,
                          p::cell_radius_edge_ratio = 3, p::cell_size = h);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, p::no_perturb(), p::no_exude());

  TetMesh m;
  std::unordered_map<Tr::Vertex_handle, int> id;
  std::vector<Vec3> points;
  auto index = [&](Tr::Vertex_handle v) {
    const auto [it, fresh] = id.emplace(v, int(points.size()));
    if (fresh) points.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()),
                                   CGAL::to_double(v->point().z()));
    return it->second;
  };
  std::vector<Eigen::Vector4i> tets;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    tets.emplace_back(index(c->vertex(0)), index(c->vertex(1)), index(c->vertex(2)), index(c->vertex(3)));
  if (tets.empty()) throw InternalError("CGAL Mesh_3 produced no tetrahedra");
  // Boundary faces: facets between a cell of the complex and one outside it,
  // oriented away from the inside cell.
  std::vector<Eigen::Vector3i> faces;
  for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    Tr::Cell_handle c = f->first;
    int i = f->second;
    if (!c3t3.is_in_complex(c)) {
      const Tr::Facet mirror = c3t3.triangulation().mirror_facet(*f);
      c = mirror.first;
      i = mirror.second;
    }
    if (!c3t3.is_in_complex(c)) continue;  // a facet between two outside cells: not ours
    faces.emplace_back(index(c->vertex((i + 1) & 3)), index(c->vertex((i + 2) & 3)), index(c->vertex((i + 3) & 3)));
    const int opposite = index(c->vertex(i));
    Eigen::Vector3i& face = faces.back();
    // Orientation by the opposite (inside) vertex, with the coordinates we return.
    const Vec3 a = points[size_t(face[0])], b = points[size_t(face[1])], cc = points[size_t(face[2])];
    if ((b - a).cross(cc - a).dot(points[size_t(opposite)] - a) > 0) std::swap(face[1], face[2]);
  }
  m.V.resize(Eigen::Index(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) m.V.row(Eigen::Index(i)) = points[i];
  m.T.resize(Eigen::Index(tets.size()), 4);
  for (size_t t = 0; t < tets.size(); ++t) {
    Eigen::Vector4i q = tets[t];
    if (tet_volume(m.V.row(q[0]), m.V.row(q[1]), m.V.row(q[2]), m.V.row(q[3])) < 0) std::swap(q[2], q[3]);
    m.T.row(Eigen::Index(t)) = q;
  }
  m.boundary_faces.resize(Eigen::Index(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) m.boundary_faces.row(Eigen::Index(i)) = faces[i];
  return m;
}

}  // namespace hexsweep
