#include "sweep/hex_fidelity.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "optimize/hex_structure.h"

namespace hexsweep {

SurfaceMesh hex_boundary_surface(const HexMesh& mesh) {
  const HexStructure s = hex_structure(mesh);
  const Eigen::Index nq = s.boundary_quads.rows();
  SurfaceMesh out;
  out.V.resize(mesh.V.rows() + nq, 3);
  out.V.topRows(mesh.V.rows()) = mesh.V;
  out.F.resize(4 * nq, 3);
  for (Eigen::Index q = 0; q < nq; ++q) {
    const Eigen::Index c = mesh.V.rows() + q;
    out.V.row(c).setZero();
    for (int k = 0; k < 4; ++k) out.V.row(c) += 0.25 * mesh.V.row(s.boundary_quads(q, k));
    for (int k = 0; k < 4; ++k) out.F.row(4 * q + k) << s.boundary_quads(q, k), s.boundary_quads(q, (k + 1) % 4), int(c);
  }
  return out;
}

namespace {
double max_distance(const Eigen::MatrixX3d& points, const SurfaceProjector& p) {
  return tbb::parallel_reduce(
      tbb::blocked_range<Eigen::Index>(0, points.rows()), 0.0,
      [&](const tbb::blocked_range<Eigen::Index>& r, double m) {
        for (Eigen::Index i = r.begin(); i < r.end(); ++i) m = std::max(m, p.squared_distance(points.row(i).transpose()));
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
}
}  // namespace

HexFidelity measure_fidelity(const HexMesh& mesh, const SurfaceMesh& input, const SurfaceProjector& input_projector) {
  HexFidelity f;
  const SurfaceMesh boundary = hex_boundary_surface(mesh);
  f.boundary_quads = int(boundary.F.rows() / 4);
  f.input_volume = enclosed_volume(input);
  f.hex_volume = enclosed_volume(boundary);
  f.volume_error = std::abs(f.hex_volume - f.input_volume) / std::abs(f.input_volume);
  f.diagonal = bounding_box_diagonal(input.V);
  // Input samples: vertices and triangle centroids.
  Eigen::MatrixX3d samples(input.V.rows() + input.F.rows(), 3);
  samples.topRows(input.V.rows()) = input.V;
  for (Eigen::Index t = 0; t < input.F.rows(); ++t)
    samples.row(input.V.rows() + t) =
        (input.V.row(input.F(t, 0)) + input.V.row(input.F(t, 1)) + input.V.row(input.F(t, 2))) / 3.0;
  const SurfaceProjector hex_projector(boundary);
  f.input_to_hex = std::sqrt(max_distance(samples, hex_projector)) / f.diagonal;
  // Hex boundary vertices only (the quads' corners, not the added centroids).
  std::vector<char> used(size_t(mesh.V.rows()), 0);
  for (Eigen::Index t = 0; t < boundary.F.rows(); ++t) used[size_t(boundary.F(t, 0))] = 1;
  Eigen::MatrixX3d corners(std::count(used.begin(), used.end(), 1), 3);
  Eigen::Index k = 0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (used[size_t(v)]) corners.row(k++) = mesh.V.row(v);
  f.hex_to_input = std::sqrt(max_distance(corners, input_projector)) / f.diagonal;
  return f;
}

}  // namespace hexsweep
