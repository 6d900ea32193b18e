// repair_surface: the polygon-soup steps work on index arrays (they must accept
// the non-manifold soups validation rejects); the rest on a CGAL Surface_mesh.
// Every Polygon Mesh Processing include of the project's repair is here.
#include "repair/repair_surface.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace hexsweep {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;
using Key = std::array<double, 3>;

Key key_of(const Point& p) { return {p.x(), p.y(), p.z()}; }

// a is b read backwards (same vertices, other orientation), up to rotation.
bool is_reversed(const Polygon& a, const Polygon& b) {
  if (a.size() != b.size() || a.empty()) return false;
  const size_t n = a.size();
  for (size_t s = 0; s < n; ++s) {
    bool same = true;
    for (size_t i = 0; i < n && same; ++i) same = a[i] == b[(s + n - i) % n];
    if (same) return true;
  }
  return false;
}

double diagonal(const std::vector<Point>& pts) {
  if (pts.empty()) return 0;
  Key lo = key_of(pts[0]), hi = lo;
  for (const Point& p : pts)
    for (int d = 0; d < 3; ++d) lo[size_t(d)] = std::min(lo[size_t(d)], p[d]), hi[size_t(d)] = std::max(hi[size_t(d)], p[d]);
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

void plural(std::ostringstream& s, bool& first, long n, const char* one, const char* many) {
  if (n == 0) return;
  s << (first ? "" : ", ") << n << " " << (n == 1 ? one : many);
  first = false;
}

}  // namespace

RepairResult repair_surface(const SurfaceMesh& soup, const RepairOptions& opt) {
  RepairResult out;
  RepairCounts& c = out.counts;
  std::vector<Point> points;
  points.reserve(size_t(soup.V.rows()));
  for (Eigen::Index i = 0; i < soup.V.rows(); ++i) points.emplace_back(soup.V(i, 0), soup.V(i, 1), soup.V(i, 2));
  // Position -> first input row: how output vertices find their input row
  // (positions are unique after step 1; created vertices have none).
  std::map<Key, int> row_of;
  for (size_t i = 0; i < points.size(); ++i) row_of.emplace(key_of(points[i]), int(i));
  std::vector<Polygon> polygons;
  polygons.reserve(size_t(soup.F.rows()));
  for (Eigen::Index f = 0; f < soup.F.rows(); ++f) {
    Polygon p(3);
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      ok = ok && soup.F(f, k) >= 0 && soup.F(f, k) < soup.V.rows();
      p[size_t(k)] = size_t(std::max(0, soup.F(f, k)));
    }
    if (ok) polygons.push_back(p);  // read_surface already rejects bad indices
  }

  // 1-2. Soup clean-up.
  c.merged_vertices = long(PMP::merge_duplicate_points_in_polygon_soup(points, polygons));
  {
    std::vector<Polygon> kept;
    kept.reserve(polygons.size());
    for (const Polygon& p : polygons)
      if (p[0] == p[1] || p[1] == p[2] || p[0] == p[2]) ++c.degenerate_faces;
      else kept.push_back(p);
    polygons.swap(kept);
  }
  c.duplicate_faces = long(PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons));
  c.unreferenced_vertices = long(PMP::remove_isolated_points_in_polygon_soup(points, polygons));

  // 3. Orientation, then a halfedge mesh.
  const std::vector<Polygon> before = polygons;
  const size_t points_before = points.size();
  PMP::orient_polygon_soup(points, polygons);
  c.split_vertices = long(points.size() - points_before);
  for (size_t i = 0; i < polygons.size() && i < before.size(); ++i)
    if (is_reversed(polygons[i], before[i])) ++c.reoriented_faces;
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);

  // 4. Stitch.
  c.stitched_edges = long(PMP::stitch_borders(mesh));

  // 5. Degenerate and needle faces.
  {
    // Counted as the faces that had the defect before and have none after
    // (CGAL fixes some by flipping an edge, so the face count may not change).
    auto count = [&](auto&& is_bad) {
      long n = 0;
      for (Mesh::Face_index f : mesh.faces()) n += is_bad(f) ? 1 : 0;
      return n;
    };
    auto degenerate = [&](Mesh::Face_index f) { return PMP::is_degenerate_triangle_face(f, mesh); };
    const long d0 = count(degenerate);
    if (d0 > 0) {
      PMP::remove_degenerate_faces(mesh);
      mesh.collect_garbage();
      c.degenerate_faces += std::max(0L, d0 - count(degenerate));
    }
    const double cos_cap = std::cos(opt.cap_angle_deg * M_PI / 180.0);
    auto needle = [&](Mesh::Face_index f) {
      return PMP::is_needle_triangle_face(f, mesh, opt.needle_ratio) != Mesh::null_halfedge() ||
             PMP::is_cap_triangle_face(f, mesh, cos_cap) != Mesh::null_halfedge();
    };
    const long n0 = count(needle);
    if (n0 > 0) {
      PMP::experimental::remove_almost_degenerate_faces(mesh, cos_cap, opt.needle_ratio,
                                                        std::numeric_limits<double>::max());
      mesh.collect_garbage();
      c.needle_faces = std::max(0L, n0 - count(needle));
    }
  }

  // 6. Small holes.
  {
    const double diag = diagonal(points);
    std::vector<Mesh::Halfedge_index> borders;
    PMP::extract_boundary_cycles(mesh, std::back_inserter(borders));
    for (Mesh::Halfedge_index h : borders) {
      int edges = 0;
      double length = 0;
      for (Mesh::Halfedge_index e : CGAL::halfedges_around_face(h, mesh)) {
        ++edges;
        length += std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(e)), mesh.point(mesh.target(e))));
      }
      if (edges > opt.max_hole_edges || length > opt.max_hole_perimeter * diag) {
        ++c.open_holes;
        continue;
      }
      std::vector<Mesh::Face_index> new_faces;
      std::vector<Mesh::Vertex_index> new_vertices;
      PMP::triangulate_refine_and_fair_hole(mesh, h, std::back_inserter(new_faces), std::back_inserter(new_vertices));
      if (new_faces.empty()) {
        ++c.open_holes;
        continue;
      }
      ++c.filled_holes;
      c.hole_faces += long(new_faces.size());
    }
  }

  // 7. Self-intersections (only on a closed mesh: the experimental remover
  // needs consistent local patches, and an open one is rejected anyway).
  if (opt.self_intersections && CGAL::is_closed(mesh) && CGAL::is_triangle_mesh(mesh)) {
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(mesh, std::back_inserter(pairs));
    c.self_intersecting_pairs = long(pairs.size());
    if (!pairs.empty()) {
      // Local re-meshing first (keeps the rest of the surface as it is); when
      // that leaves some, autorefine along the intersection curves and keep
      // the outer hull of the pieces (a fold or a part poking through).
      // Both are experimental and throw where they give up (CGAL's pinched
      // corner_poly.off: "Non-handled triple intersection of input
      // triangles"): the surface is then kept as it was before that step and
      // validation names the intersection (exit 2, not an internal error).
      Mesh copy = mesh;
      try {
        PMP::experimental::remove_self_intersections(mesh, CGAL::parameters::preserve_genus(false));
      } catch (const std::exception&) {
        mesh = copy;
      }
      mesh.collect_garbage();
      c.self_intersections_removed = !PMP::does_self_intersect(mesh);
      if (!c.self_intersections_removed) {
        try {
          if (PMP::experimental::autorefine_and_remove_self_intersections(copy) && !PMP::does_self_intersect(copy)) {
            mesh = std::move(copy);
            mesh.collect_garbage();
            c.self_intersections_removed = true;
          }
        } catch (const std::exception&) {
        }
      }
    }
  }

  mesh.collect_garbage();
  out.mesh.V.resize(Eigen::Index(mesh.number_of_vertices()), 3);
  out.input_row.resize(Eigen::Index(mesh.number_of_vertices()));
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    const Eigen::Index i = Eigen::Index(v.idx());
    out.mesh.V.row(i) << p.x(), p.y(), p.z();
    const auto it = row_of.find(key_of(p));
    out.input_row[i] = it == row_of.end() ? -1 : it->second;
  }
  out.mesh.F.resize(Eigen::Index(mesh.number_of_faces()), 3);
  Eigen::Index row = 0;
  for (Mesh::Face_index f : mesh.faces()) {
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) out.mesh.F(row, k) = int(v.idx());
      ++k;
    }
    if (k == 3) ++row;  // every face is a triangle (the soup was); be safe anyway
  }
  out.mesh.F.conservativeResize(row, 3);
  return out;
}

std::string describe_repairs(const RepairCounts& c) {
  std::ostringstream s;
  bool first = true;
  plural(s, first, c.merged_vertices, "duplicate vertex merged", "duplicate vertices merged");
  plural(s, first, c.duplicate_faces, "duplicate face removed", "duplicate faces removed");
  plural(s, first, c.degenerate_faces, "degenerate face removed", "degenerate faces removed");
  plural(s, first, c.unreferenced_vertices, "unreferenced vertex removed", "unreferenced vertices removed");
  plural(s, first, c.reoriented_faces, "face reoriented", "faces reoriented");
  plural(s, first, c.split_vertices, "non-manifold vertex split", "non-manifold vertices split");
  plural(s, first, c.stitched_edges, "border edge pair stitched", "border edge pairs stitched");
  plural(s, first, c.needle_faces, "needle/cap face removed", "needle/cap faces removed");
  if (c.filled_holes > 0) {
    s << (first ? "" : ", ") << c.filled_holes << (c.filled_holes == 1 ? " hole" : " holes") << " filled ("
      << c.hole_faces << " triangles)";
    first = false;
  }
  if (c.self_intersecting_pairs > 0) {
    s << (first ? "" : ", ") << c.self_intersecting_pairs << " self-intersecting face pairs "
      << (c.self_intersections_removed ? "removed" : "found (not all could be removed)");
    first = false;
  }
  if (c.open_holes > 0) {
    s << (first ? "" : ", ") << c.open_holes << (c.open_holes == 1 ? " hole" : " holes")
      << " left open (larger than the small-hole limit)";
    first = false;
  }
  return first ? "repair: nothing to repair" : "repaired: " + s.str();
}

}  // namespace hexsweep
