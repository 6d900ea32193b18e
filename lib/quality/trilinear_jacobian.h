#pragma once
// Is a hex valid as a trilinear element everywhere, not only at its corners?
//
// The scaled Jacobian (Verdict) looks at the 8 corner frames. The trilinear
// map of a hex can still fold inside when a face is warped: on CGAL's pipe and
// the blade, hexes with corner scaled Jacobian 0.26-0.63 had det J < 0 inside,
// and their spline patches (which interpolate the hexes) could not be
// certified. det J of a trilinear map has degree 2 in each of u, v, w: 27
// Bernstein coefficients, from its values at the 3 x 3 x 3 points {0, 1/2, 1}^3.
// All of them positive proves det J > 0 on the whole hex (convex hull
// property); a non-positive one means det J <= 0 somewhere or an undecided
// case (a sufficient test, as the certifier's before it subdivides).
//
//   double trilinear_jacobian_bernstein_min(p)
//     p: the 8 VTK-ordered corners (0 = (0,0,0), 1 = (1,0,0), 2 = (1,1,0),
//     3 = (0,1,0), 4..7 the same at w = 1). Returns the smallest of the 27
//     coefficients divided by the largest magnitude among them (in [-1, 1];
//     0 when all vanish), so the value does not depend on the hex's size.
//   bool trilinear_jacobian_certified(p)
//     The smallest coefficient is above 1e-12 of the largest.
//   std::vector<int> hexes_folded_inside(mesh, scaled_jacobian, below)
//     The hexes valid at their corners that are not certified (all of them
//     for the report; the optimiser passes `below` to skip good ones).
// Inline: the optimiser calls it on every trial position of a vertex.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

inline double trilinear_jacobian_bernstein_min(const Vec3* p) {
  // Corner (i, j, k) in {0,1}^3 of the VTK ordering.
  static constexpr int corner[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};
  auto X = [&](int i, int j, int k) -> const Vec3& { return p[corner[i][j][k]]; };
  // x_u is bilinear in (v, w), constant in u: its values at v, w in {0, 1/2, 1}
  // from the four u-edges; x_v and x_w likewise.
  auto mix = [](const Vec3& a, const Vec3& b, int t) -> Vec3 {
    return t == 0 ? a : t == 2 ? b : Vec3(0.5 * (a + b));
  };
  auto bilinear = [&](const Vec3& e00, const Vec3& e10, const Vec3& e01, const Vec3& e11, int s, int t) {
    return mix(mix(e00, e10, s), mix(e01, e11, s), t);
  };
  Vec3 xu[3][3], xv[3][3], xw[3][3];  // xu[v][w], xv[u][w], xw[u][v]
  const Vec3 eu[2][2] = {{X(1, 0, 0) - X(0, 0, 0), X(1, 0, 1) - X(0, 0, 1)},
                         {X(1, 1, 0) - X(0, 1, 0), X(1, 1, 1) - X(0, 1, 1)}};  // eu[j][k]
  const Vec3 ev[2][2] = {{X(0, 1, 0) - X(0, 0, 0), X(0, 1, 1) - X(0, 0, 1)},
                         {X(1, 1, 0) - X(1, 0, 0), X(1, 1, 1) - X(1, 0, 1)}};  // ev[i][k]
  const Vec3 ew[2][2] = {{X(0, 0, 1) - X(0, 0, 0), X(0, 1, 1) - X(0, 1, 0)},
                         {X(1, 0, 1) - X(1, 0, 0), X(1, 1, 1) - X(1, 1, 0)}};  // ew[i][j]
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      xu[a][b] = bilinear(eu[0][0], eu[1][0], eu[0][1], eu[1][1], a, b);
      xv[a][b] = bilinear(ev[0][0], ev[1][0], ev[0][1], ev[1][1], a, b);
      xw[a][b] = bilinear(ew[0][0], ew[1][0], ew[0][1], ew[1][1], a, b);
    }
  double c[3][3][3];  // det J at (u, v, w) = (i, j, k) / 2, then its Bernstein coefficients
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j][k] = xu[j][k].dot(xv[i][k].cross(xw[i][j]));
  // Values at {0, 1/2, 1} -> degree-2 Bernstein coefficients, one direction at
  // a time: b0 = f(0), b2 = f(1), b1 = 2 f(1/2) - (f(0) + f(1)) / 2.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j][1] = 2 * c[i][j][1] - 0.5 * (c[i][j][0] + c[i][j][2]);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) c[i][1][k] = 2 * c[i][1][k] - 0.5 * (c[i][0][k] + c[i][2][k]);
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) c[1][j][k] = 2 * c[1][j][k] - 0.5 * (c[0][j][k] + c[2][j][k]);
  double lo = c[0][0][0], big = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        lo = std::min(lo, c[i][j][k]);
        big = std::max(big, std::abs(c[i][j][k]));
      }
  return big > 0 ? lo / big : 0.0;
}

inline bool trilinear_jacobian_certified(const Vec3* p) {
  return trilinear_jacobian_bernstein_min(p) > 1e-12;
}

// The hexes of `mesh` valid at their corners (0 < scaled_jacobian < below,
// one value per hex as from scaled_jacobians) whose trilinear det J is not
// proven positive inside. Ascending ids.
std::vector<int> hexes_folded_inside(const HexMesh& mesh, const Eigen::VectorXd& scaled_jacobian,
                                     double below = std::numeric_limits<double>::infinity());

}  // namespace hexsweep
