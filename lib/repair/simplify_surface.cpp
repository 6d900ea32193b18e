// simplify_surface: CGAL Surface_mesh_simplification on a Surface_mesh copy.
#include "repair/simplify_surface.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>

#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <vector>

namespace hexsweep {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

// Midpoint placement rejected farther than the bound from the original
// surface. CGAL's Bounded_distance_placement tests a sphere against the
// triangles with exact predicates, which fall back to exact arithmetic on
// nearly every collapse of a flat region (4 minutes for an 86k-triangle
// model); a floating-point closest-point distance is plenty for a bound.
struct Near_midpoint {
  const Tree* tree;
  double max_squared;
  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const {
    const boost::optional<typename Profile::Point> p =
        CGAL::Surface_mesh_simplification::Midpoint_placement<Mesh>()(profile);
    if (p && tree->squared_distance(*p) > max_squared) return boost::none;
    return p;
  }
};

}  // namespace

std::optional<SurfaceMesh> simplify_surface(const SurfaceMesh& surface, double target_edge, double max_distance) {
  namespace SMS = CGAL::Surface_mesh_simplification;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vs;
  vs.reserve(size_t(surface.V.rows()));
  for (Eigen::Index i = 0; i < surface.V.rows(); ++i)
    vs.push_back(mesh.add_vertex(K::Point_3(surface.V(i, 0), surface.V(i, 1), surface.V(i, 2))));
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f)
    if (mesh.add_face(vs[size_t(surface.F(f, 0))], vs[size_t(surface.F(f, 1))], vs[size_t(surface.F(f, 2))]) ==
        Mesh::null_face())
      return std::nullopt;  // not manifold: the caller's precondition failed
  if (!CGAL::is_closed(mesh)) return std::nullopt;

  SMS::Edge_length_stop_predicate<double> stop(target_edge);
  // A bound on the new vertices' distance (CGAL's Polyhedral_envelope_filter
  // bounds whole triangles but took minutes on a 25k-triangle test shape).
  const Mesh original = mesh;
  Tree tree(faces(original).first, faces(original).second, original);
  tree.accelerate_distance_queries();
  const Near_midpoint placement{&tree, max_distance * max_distance};
  SMS::Bounded_normal_change_filter<> filter;
  SMS::edge_collapse(mesh, stop,
                     CGAL::parameters::get_cost(SMS::Edge_length_cost<Mesh>()).get_placement(placement).filter(filter));
  mesh.collect_garbage();
  if (!CGAL::is_closed(mesh) || mesh.number_of_faces() < 4 || CGAL::Polygon_mesh_processing::does_self_intersect(mesh))
    return std::nullopt;

  SurfaceMesh out;
  out.V.resize(Eigen::Index(mesh.number_of_vertices()), 3);
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const K::Point_3& p = mesh.point(v);
    out.V.row(Eigen::Index(v.idx())) << p.x(), p.y(), p.z();
  }
  out.F.resize(Eigen::Index(mesh.number_of_faces()), 3);
  for (Mesh::Face_index f : mesh.faces()) {
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) out.F(Eigen::Index(f.idx()), k++) = int(v.idx());
  }
  return out;
}

}  // namespace hexsweep
