#pragma once
// The quad layout of one disk slice: the contract between lib/skeleton2d
// (which computes it) and lib/sweep (which stacks layouts into hexes).
#include <array>
#include <string>

#include "skeleton2d/layout_topology.h"

namespace hexsweep {

struct SliceLayout {
  int level = -1;      // level-set index of the slice it was built on
  int component = -1;  // component within that level set
  double value = 0;    // iso value u of the slice
  LayoutResolution resolution;  // numbering: layout_topology(resolution)
  Eigen::MatrixX3d V;  // 3D positions on the slice, one row per layout vertex
  Eigen::MatrixX2d uv; // the same vertices in the slice's flattened domain
  // Counter-clockwise in uv means the quad's 3D normal points along grad u, so
  // joining quad k of this slice to quad k of the next (higher u) slice gives a
  // positively oriented hex (nodes 0-3 here, 4-7 on the next slice).
  std::array<Vec3, 4> boundary_corners;  // p_c in 3D (also V rows of boundary_corner)
  std::array<Vec3, 4> inner_corners;     // q_c in 3D
  double lambda = 0;   // sqrt(lambda1 / lambda2) of the medial-axis PCA (Algorithm 1)
  std::string corner_rule;       // "two-ends", "pca-box", "arc-spread" or "matched-previous"
  bool contour_lowered = false;  // the d_m/3 contour split and d was lowered
};

}  // namespace hexsweep
