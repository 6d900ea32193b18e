// tetrahedralize(): the tet stage's policy around the meshers: a coarser copy
// for very fine inputs, TetGen, TetGen with safer switches, CGAL Mesh_3; and
// the closest-point links to the input when the tets do not come from TetGen
// on the input itself.
#include <chrono>
#include <cmath>
#include <sstream>

#include "geometry/surface_projector.h"
#include "mesh/error.h"
#include "repair/simplify_surface.h"
#include "tetra/coplanar_groups.h"
#include "tetra/isolated.h"
#include "tetra/mesh3_tetrahedralize.h"
#include "tetra/tetrahedralize.h"

namespace hexsweep {
namespace {

double mean_edge(const SurfaceMesh& s) {
  double sum = 0;
  for (Eigen::Index f = 0; f < s.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) sum += (s.V.row(s.F(f, k)) - s.V.row(s.F(f, (k + 1) % 3))).norm();
  return s.F.rows() > 0 ? sum / double(3 * s.F.rows()) : 0;
}

}  // namespace

void link_to_input_surface(TetMesh& m, const SurfaceMesh& input) {
  const SurfaceProjector on_input(input);
  m.boundary_face_triangle.resize(m.boundary_faces.rows());
  m.vertex_surface_triangle = Eigen::VectorXi::Constant(m.V.rows(), -1);
  for (Eigen::Index b = 0; b < m.boundary_faces.rows(); ++b) {
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 3; ++k) c += m.V.row(m.boundary_faces(b, k)).transpose() / 3.0;
    m.boundary_face_triangle[b] = on_input.closest(c).triangle;
    for (int k = 0; k < 3; ++k) {
      int& t = m.vertex_surface_triangle[m.boundary_faces(b, k)];
      if (t < 0) t = on_input.closest(m.V.row(m.boundary_faces(b, k)).transpose()).triangle;
    }
  }
  const SurfaceProjector on_tets(SurfaceMesh{m.V, m.boundary_faces});
  m.input_vertex.resize(input.V.rows());
  for (Eigen::Index i = 0; i < input.V.rows(); ++i) {
    const Vec3 p = input.V.row(i).transpose();
    const SurfacePoint q = on_tets.closest(p);
    int best = m.boundary_faces(q.triangle, 0);
    for (int k = 1; k < 3; ++k) {
      const int v = m.boundary_faces(q.triangle, k);
      if ((m.V.row(v).transpose() - p).squaredNorm() < (m.V.row(best).transpose() - p).squaredNorm()) best = v;
    }
    m.input_vertex[i] = best;
  }
}

TetMesh tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeConfig& config, TetStageInfo* info) {
  const double h = config.tet_size * bounding_box_diagonal(surface.V);
  std::vector<std::string> notes;
  // A very fine input: mesh a coarser copy (TetGen keeps every input vertex,
  // so a 345k-triangle surface gives a million tets whatever the tet size).
  SurfaceMesh coarse;
  bool simplified = false;
  const auto started = std::chrono::steady_clock::now();
  if (config.simplify_large && surface.F.rows() >= config.simplify_min_faces &&
      mean_edge(surface) < config.simplify_below * h) {
    // Edges of h / 3: chords that short lose ~1 % of a tube whose radius is
    // the tet size (h / 2 lost 5.6 % of a coarse torus).
    if (auto s = simplify_surface(surface, h / 3, config.simplify_distance * h)) {
      coarse = std::move(*s);
      simplified = true;
      std::ostringstream line;
      line << "tetrahedralised a simplified copy of the surface (" << surface.F.rows() << " -> " << coarse.F.rows()
           << " triangles, within " << config.simplify_distance * h
           << " of it); the hex mesh is still projected onto and measured against the input";
      notes.push_back(line.str());
    } else {
      notes.push_back("the surface is much finer than the tet size, but simplifying it failed; tetrahedralised it as it is");
    }
  }
  const SurfaceMesh& work = simplified ? coarse : surface;
  // Simplifying runs here and cannot be stopped inside: when it used up the
  // stage's time, say so (rather than "the mesher was stopped after 0 s").
  if (config.deadline.expired()) {
    std::ostringstream line;
    if (simplified)
      line << "simplifying the surface (" << surface.F.rows() << " triangles) took "
           << std::lround(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count())
           << " s, the tet stage's share of the " << config.deadline.limit() << " s time limit";
    else
      line << "the tet stage's share of the " << config.deadline.limit()
           << " s time limit was used up before the mesher started";
    throw TimeLimitError(line.str());
  }

  auto finish = [&](TetMesh m, const std::string& mesher, bool relink) {
    if (relink || simplified) link_to_input_surface(m, surface);
    const TetStageInfo done{mesher, notes, m.V.rows(), m.T.rows()};
    if (info) *info = done;
    if (config.on_done) config.on_done(done);
    return m;
  };
  // The flat faces: they decide the per-triangle try's bound here and the
  // Steiner cap and merged facets inside each TetGen run.
  const Eigen::VectorXi flat_faces = coplanar_groups(work);
  std::string tetgen_error;
  {
    // The per-triangle try's own bound on CAD-like inputs (where merging the
    // flat faces changes the PLC), unless the run's limit comes first.
    const bool bounded = !config.merge_flat_faces && config.fallback && config.per_triangle_seconds > 0 &&
                         config.deadline.remaining() > config.per_triangle_seconds &&
                         flat_face_share(flat_faces) >= config.cap_flat_share;
    const Deadline first = bounded ? Deadline::in_seconds(config.per_triangle_seconds) : config.deadline;
    try {
      return finish(
          run_isolated([&] { return tetrahedralize_in_process(work, config, &flat_faces); }, "TetGen", first),
          "TetGen", false);
    } catch (const Error& e) {
      const bool own_bound = bounded && e.code() == ExitCode::time_limit && !config.deadline.expired();
      if (!config.fallback || e.code() == ExitCode::unsupported_topology ||
          (e.code() == ExitCode::time_limit && !own_bound))
        throw;
      std::ostringstream ran;
      ran << "it ran for more than " << config.per_triangle_seconds << " s";
      tetgen_error = own_bound ? ran.str() : std::string(e.what());
    }
  }
  // One facet per triangle makes every input edge a segment. On CAD
  // tessellations with thin fans in their flat faces TetGen then refines for
  // minutes (it reaches the Steiner cap), and on a few inputs it fails where
  // the merged faces mesh (CGAL's pipe.off: an assert).
  if (!config.merge_flat_faces) {
    TetrahedralizeConfig merged = config;
    merged.merge_flat_faces = true;
    try {
      notes.push_back("TetGen failed with one facet per triangle (" + tetgen_error +
                      "); tetrahedralised with the flat faces merged");
      return finish(run_isolated([&] { return tetrahedralize_in_process(work, merged, &flat_faces); },
                                 "TetGen", config.deadline),
                    "TetGen (flat faces merged)", false);
    } catch (const Error& e) {
      if (e.code() == ExitCode::time_limit) throw;
      notes.pop_back();
      tetgen_error += std::string("; with the flat faces merged: ") + e.what();
    }
  }
  TetrahedralizeConfig safer = config;
  safer.preserve_surface = true;
  safer.radius_edge = std::max(2.0, config.radius_edge);
  std::string safer_error;
  try {
    notes.push_back("TetGen failed (" + tetgen_error + "); retried with -Y, radius-edge 2.0");
    return finish(run_isolated([&] { return tetrahedralize_in_process(work, safer, &flat_faces); }, "TetGen",
                               config.deadline),
                  "TetGen (-Y q2.0 retry)", false);
  } catch (const Error& e) {
    if (e.code() == ExitCode::time_limit) throw;
    safer_error = e.what();
  }
  try {
    notes.back() = "TetGen failed (" + tetgen_error + "), also with -Y, radius-edge 2.0 (" + safer_error +
                   "); tetrahedralised with CGAL Mesh_3";
    return finish(run_isolated([&] { return tetrahedralize_mesh3(work, h); }, "CGAL Mesh_3", config.deadline),
                  "CGAL Mesh_3", true);
  } catch (const Error& e) {
    if (e.code() == ExitCode::time_limit) throw;
    throw Error(ExitCode::bad_input, tetgen_error + "; the fallbacks failed too (TetGen -Y: " + safer_error +
                                         "; CGAL Mesh_3: " + e.what() + ")");
  }
}

TetMesh tetrahedralize_input(const SurfaceMesh& surface, const TetrahedralizeConfig& config, const std::string& name,
                             TetStageInfo* info) {
  try {
    return tetrahedralize(surface, config, info);
  } catch (const Error& e) {
    if (e.code() != ExitCode::bad_input || name.empty()) throw;
    throw Error(e.code(), name + ": " + e.what());
  }
}

}  // namespace hexsweep
