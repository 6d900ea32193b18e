#include "tetra/tetrahedralize.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "geometry/surface_projector.h"
#include "mesh/error.h"
#include "mesh/triangle_adjacency.h"
#include "tetra/coplanar_groups.h"

namespace hexsweep {
namespace {

std::string tetgen_failure(int code) {
  switch (code) {
    case 1: return "TetGen ran out of memory";
    case 2: return "TetGen hit an internal error";
    case 3: return "the surface self-intersects (TetGen)";
    case 4: return "the surface has a very small input feature (TetGen); try a larger --tet-size";
    case 5: return "the surface has two very close input facets (TetGen)";
    case 10: return "TetGen found an input error";
    default: return "TetGen failed with code " + std::to_string(code);
  }
}

// The smallest barycentric coordinate of p (projected into the triangle's
// plane) in triangle t: >= 0 inside, the more negative the farther outside.
double least_barycentric(const SurfaceMesh& s, int t, const Vec3& p) {
  const Vec3 a = s.V.row(s.F(t, 0)), b = s.V.row(s.F(t, 1)), c = s.V.row(s.F(t, 2));
  const Vec3 n = (b - a).cross(c - a);
  const double twice_area = n.squaredNorm();
  if (twice_area <= 0) return -std::numeric_limits<double>::infinity();
  const double u = (c - b).cross(p - b).dot(n) / twice_area, v = (a - c).cross(p - c).dot(n) / twice_area;
  return std::min({u, v, 1.0 - u - v});
}

}  // namespace

TetMesh tetrahedralize_in_process(const SurfaceMesh& surface, const TetrahedralizeConfig& config,
                                  const Eigen::VectorXi* known_flat_faces) {
  const int nv = int(surface.V.rows()), nf = int(surface.F.rows());
  if (nv < 4 || nf < 4) throw TopologyError("tetrahedralize: the surface has too few elements");

  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = nv;
  in.pointlist = new REAL[size_t(nv) * 3];
  for (int i = 0; i < nv; ++i)
    for (int d = 0; d < 3; ++d) in.pointlist[3 * i + d] = surface.V(i, d);
  // One facet per input triangle, marked (0 means "none" to TetGen) with its
  // index + 1, or with merge_flat_faces its flat face (coplanar group) + 1:
  // TetGen then merges the triangles of a flat face, so only creases and
  // curved-surface edges become segments (tetra/coplanar_groups.h says why
  // that matters). Every output boundary face tells which triangle, or which
  // flat face and hence which triangles, it lies in.
  const Eigen::VectorXi flat_faces = known_flat_faces ? *known_flat_faces : coplanar_groups(surface);
  const Eigen::VectorXi group =
      config.merge_flat_faces ? flat_faces : Eigen::VectorXi::LinSpaced(nf, 0, nf - 1);
  const int n_groups = nf > 0 ? group.maxCoeff() + 1 : 0;
  const double in_flat_faces = flat_face_share(flat_faces);
  std::vector<std::vector<int>> group_triangles(static_cast<size_t>(n_groups));
  for (int f = 0; f < nf; ++f) group_triangles[size_t(group[f])].push_back(f);
  in.numberoffacets = nf;
  in.facetlist = new tetgenio::facet[nf];
  in.facetmarkerlist = new int[nf];
  for (int f = 0; f < nf; ++f) {
    tetgenio::facet& fa = in.facetlist[f];
    tetgenio::init(&fa);
    fa.numberofpolygons = 1;
    fa.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&fa.polygonlist[0]);
    fa.polygonlist[0].numberofvertices = 3;
    fa.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) fa.polygonlist[0].vertexlist[k] = surface.F(f, k);
    in.facetmarkerlist[f] = group[f] + 1;
  }

  const double h = config.tet_size * bounding_box_diagonal(surface.V);
  const double max_volume = h * h * h / (6.0 * std::sqrt(2.0));  // regular tet of edge h
  long cap = 0;
  if (config.steiner_cap > 0 && (config.merge_flat_faces || in_flat_faces >= config.cap_flat_share)) {
    const double needed = std::abs(enclosed_volume(surface)) / max_volume +
                          surface_area(surface) / (std::sqrt(3.0) / 4 * h * h) / 2;
    cap = std::lround(std::min(config.steiner_cap * (needed + nv), 1e9));
  }
  char switches[160];
  std::snprintf(switches, sizeof switches, "pq%.3fa%.10gzQ%s%s", config.radius_edge, max_volume,
                config.preserve_surface ? "Y" : "", cap > 0 ? ("S" + std::to_string(cap)).c_str() : "");
  try {
    ::tetrahedralize(switches, &in, &out);
  } catch (int code) {
    throw Error(code == 3 ? ExitCode::bad_input : ExitCode::internal_error, tetgen_failure(code));
  }
  if (cap > 0 && !config.merge_flat_faces && long(out.numberofpoints) - nv >= cap)
    throw Error(ExitCode::bad_input, "TetGen reached its cap of " + std::to_string(cap) +
                                         " Steiner points with one facet per triangle");
  if (out.numberoftetrahedra <= 0) throw InternalError("TetGen produced no tetrahedra");

  TetMesh m;
  m.V.resize(out.numberofpoints, 3);
  for (int i = 0; i < out.numberofpoints; ++i)
    for (int d = 0; d < 3; ++d) m.V(i, d) = out.pointlist[3 * i + d];
  m.T.resize(out.numberoftetrahedra, 4);
  for (int t = 0; t < out.numberoftetrahedra; ++t) {
    for (int k = 0; k < 4; ++k) m.T(t, k) = out.tetrahedronlist[t * out.numberofcorners + k];
    if (tet_volume(m.V.row(m.T(t, 0)), m.V.row(m.T(t, 1)), m.V.row(m.T(t, 2)), m.V.row(m.T(t, 3))) < 0)
      std::swap(m.T(t, 2), m.T(t, 3));
  }
  // Boundary faces: TetGen lists subfaces with the marker of the facet they lie in.
  int nb = 0;
  for (int f = 0; f < out.numberoftrifaces; ++f)
    if (out.trifacemarkerlist[f] > 0) ++nb;
  m.boundary_faces.resize(nb, 3);
  m.boundary_face_triangle.resize(nb);
  m.vertex_surface_triangle = Eigen::VectorXi::Constant(m.V.rows(), -1);
  // A face of a merged flat face may straddle its input triangles: it is filed
  // under the one holding its centroid, and its corners under a triangle
  // holding them (closest points; any of the group's triangles lie in its plane).
  std::unique_ptr<SurfaceProjector> on_input;
  if (n_groups < nf) on_input = std::make_unique<SurfaceProjector>(surface);
  auto triangle_in_group = [&](int g, const Vec3& p) {
    const std::vector<int>& tris = group_triangles[size_t(g)];
    if (tris.size() == 1) return tris[0];
    const int t = on_input->closest(p).triangle;
    if (t >= 0 && group[t] == g) return t;
    int best = tris[0];
    double best_inside = -std::numeric_limits<double>::infinity();
    for (int c : tris) {
      const double inside = least_barycentric(surface, c, p);
      if (inside > best_inside) best_inside = inside, best = c;
    }
    return best;
  };
  std::vector<int> corner_group(static_cast<size_t>(m.V.rows()), -1);
  for (int f = 0, b = 0; f < out.numberoftrifaces; ++f) {
    const int marker = out.trifacemarkerlist[f];
    if (marker <= 0) continue;
    Eigen::Vector3i face(out.trifacelist[3 * f], out.trifacelist[3 * f + 1], out.trifacelist[3 * f + 2]);
    const int g = marker - 1;
    const Vec3 centroid = (m.V.row(face[0]) + m.V.row(face[1]) + m.V.row(face[2])).transpose() / 3.0;
    const int tri = triangle_in_group(g, centroid);
    // Orient like the input triangle it lies in (the input is outward).
    const Vec3 n_in = (surface.V.row(surface.F(tri, 1)) - surface.V.row(surface.F(tri, 0)))
                          .cross(surface.V.row(surface.F(tri, 2)) - surface.V.row(surface.F(tri, 0)));
    const Vec3 n_out = (m.V.row(face[1]) - m.V.row(face[0])).cross(m.V.row(face[2]) - m.V.row(face[0]));
    if (n_in.dot(n_out) < 0) std::swap(face[1], face[2]);
    m.boundary_faces.row(b) = face;
    m.boundary_face_triangle[b] = tri;
    // Each face files its corners under its flat face (the last face at a
    // corner wins, as before the flat faces could be merged).
    for (int k = 0; k < 3; ++k) corner_group[size_t(face[k])] = g;
    ++b;
  }
  // A corner's triangle within its flat face, found once per vertex (not
  // once per face around it).
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    if (corner_group[size_t(v)] >= 0)
      m.vertex_surface_triangle[v] = triangle_in_group(corner_group[size_t(v)], m.V.row(v).transpose());
  // TetGen keeps input points first and in order (no -j/-M merging of duplicates
  // happens on a validated surface), so input vertex i is output vertex i.
  m.input_vertex = Eigen::VectorXi::LinSpaced(nv, 0, nv - 1);
  return m;
}

}  // namespace hexsweep
