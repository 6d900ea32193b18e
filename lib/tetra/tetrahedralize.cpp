#include "tetra/tetrahedralize.h"

#include <tetgen.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "mesh/error.h"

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

}  // namespace

TetMesh tetrahedralize_in_process(const SurfaceMesh& surface, const TetrahedralizeConfig& config) {
  const int nv = int(surface.V.rows()), nf = int(surface.F.rows());
  if (nv < 4 || nf < 4) throw TopologyError("tetrahedralize: the surface has too few elements");

  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = nv;
  in.pointlist = new REAL[size_t(nv) * 3];
  for (int i = 0; i < nv; ++i)
    for (int d = 0; d < 3; ++d) in.pointlist[3 * i + d] = surface.V(i, d);
  // One facet per input triangle, marked with its index + 1 (0 means "none" to TetGen),
  // so every output boundary face tells which input triangle it lies in.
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
    in.facetmarkerlist[f] = f + 1;
  }

  const double h = config.tet_size * bounding_box_diagonal(surface.V);
  const double max_volume = h * h * h / (6.0 * std::sqrt(2.0));  // regular tet of edge h
  char switches[128];
  std::snprintf(switches, sizeof switches, "pq%.3fa%.10gzQ%s", config.radius_edge, max_volume,
                config.preserve_surface ? "Y" : "");
  try {
    ::tetrahedralize(switches, &in, &out);
  } catch (int code) {
    throw Error(code == 3 ? ExitCode::bad_input : ExitCode::internal_error, tetgen_failure(code));
  }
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
  for (int f = 0, b = 0; f < out.numberoftrifaces; ++f) {
    const int marker = out.trifacemarkerlist[f];
    if (marker <= 0) continue;
    const int tri = marker - 1;
    Eigen::Vector3i face(out.trifacelist[3 * f], out.trifacelist[3 * f + 1], out.trifacelist[3 * f + 2]);
    // Orient like the input triangle it lies in (the input is outward).
    const Vec3 n_in = (surface.V.row(surface.F(tri, 1)) - surface.V.row(surface.F(tri, 0)))
                          .cross(surface.V.row(surface.F(tri, 2)) - surface.V.row(surface.F(tri, 0)));
    const Vec3 n_out = (m.V.row(face[1]) - m.V.row(face[0])).cross(m.V.row(face[2]) - m.V.row(face[0]));
    if (n_in.dot(n_out) < 0) std::swap(face[1], face[2]);
    m.boundary_faces.row(b) = face;
    m.boundary_face_triangle[b] = tri;
    for (int k = 0; k < 3; ++k) m.vertex_surface_triangle[face[k]] = tri;
    ++b;
  }
  // TetGen keeps input points first and in order (no -j/-M merging of duplicates
  // happens on a validated surface), so input vertex i is output vertex i.
  m.input_vertex = Eigen::VectorXi::LinSpaced(nv, 0, nv - 1);
  return m;
}

}  // namespace hexsweep
