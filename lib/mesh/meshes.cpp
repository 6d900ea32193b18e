#include "mesh/meshes.h"

namespace hexsweep {

double bounding_box_diagonal(const Eigen::MatrixX3d& V) {
  if (V.rows() == 0) return 0.0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

double enclosed_volume(const SurfaceMesh& surface) {
  // Divergence theorem: sum of tets from a reference point; using the centroid
  // keeps the terms small and the sum accurate.
  const Vec3 o = surface.V.colwise().mean();
  double vol = 0.0;
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f) {
    vol += tet_volume(o, surface.V.row(surface.F(f, 0)), surface.V.row(surface.F(f, 1)),
                      surface.V.row(surface.F(f, 2)));
  }
  return vol;
}

}  // namespace hexsweep
