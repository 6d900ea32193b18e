#include "quality/trilinear_jacobian.h"

#include <tbb/parallel_for.h>

namespace hexsweep {

std::vector<int> hexes_folded_inside(const HexMesh& mesh, const Eigen::VectorXd& scaled_jacobian,
                                     double below) {
  const int nh = int(mesh.H.rows());
  std::vector<char> folded(size_t(nh), 0);
  tbb::parallel_for(0, nh, [&](int h) {
    // Inverted ones are counted as such; from `below` up the caller takes them as valid.
    if (!(scaled_jacobian[h] > 0 && scaled_jacobian[h] < below)) return;
    Vec3 p[8];
    for (int c = 0; c < 8; ++c) p[c] = mesh.V.row(mesh.H(h, c)).transpose();
    folded[size_t(h)] = !trilinear_jacobian_certified(p);
  });
  std::vector<int> out;
  for (int h = 0; h < nh; ++h)
    if (folded[size_t(h)]) out.push_back(h);
  return out;
}

}  // namespace hexsweep
