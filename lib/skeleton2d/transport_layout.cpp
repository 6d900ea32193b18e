#include "skeleton2d/transport_layout.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <vector>

#include "geometry/surface_projector.h"
#include "mesh/error.h"
#include "skeleton2d/uv_locator.h"

namespace hexsweep {
namespace {

// uv of the closest point of `slice` to X, by barycentric coordinates in the
// closest triangle.
Vec2 closest_uv(const SurfaceProjector& projector, const SliceComponent& slice, const Vec3& X) {
  const SurfacePoint sp = projector.closest(X);
  const int f = sp.triangle;
  const Vec3 a = slice.V.row(slice.F(f, 0)), b = slice.V.row(slice.F(f, 1)), c = slice.V.row(slice.F(f, 2));
  const Vec3 n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  Vec3 l(1.0 / 3, 1.0 / 3, 1.0 / 3);
  if (nn > 0) {
    l[0] = (c - b).cross(sp.point - b).dot(n) / nn;
    l[1] = (a - c).cross(sp.point - c).dot(n) / nn;
    l[2] = 1 - l[0] - l[1];
  }
  return l[0] * slice.uv.row(slice.F(f, 0)).transpose() + l[1] * slice.uv.row(slice.F(f, 1)).transpose() +
         l[2] * slice.uv.row(slice.F(f, 2)).transpose();
}

}  // namespace

SliceLayout transport_layout(const SliceLayout& from, const SliceComponent& slice, const BoundaryCurve& curve,
                             const std::array<BoundaryPoint, 4>& corners, const FivePatchConfig& cfg,
                             SliceLayoutInfo* info_out) {
  const LayoutTopology T = layout_topology(from.resolution);
  const int n = T.vertex_count;
  if (from.V.rows() != n) throw InternalError("transport_layout: layout does not match its resolution");
  SurfaceMesh sm;
  sm.V = slice.V;
  sm.F = slice.F;
  const SurfaceProjector projector(sm);

  SliceLayout L;
  L.level = slice.level;
  L.component = slice.component;
  L.value = slice.value;
  L.resolution = from.resolution;
  L.V.setZero(n, 3);
  L.uv.setZero(n, 2);
  L.corner_rule = "transported";
  L.lambda = from.lambda;
  // 1. Closest points.
  Eigen::MatrixX2d carried(n, 2);
  for (int v = 0; v < n; ++v)
    carried.row(v) = closest_uv(projector, slice, from.V.row(v).transpose()).transpose();
  // 2. The boundary ring on the new boundary.
  std::vector<char> on_boundary(size_t(n), 0);
  place_boundary_ring(curve, corners, T, L, on_boundary);
  // 3. Harmonic spreading of the boundary displacement: sum over quad-graph
  //    neighbours of (d_v - d_w) = 0 at interior vertices.
  std::vector<int> index(size_t(n), -1);
  int m = 0;
  for (int v = 0; v < n; ++v)
    if (!on_boundary[size_t(v)]) index[size_t(v)] = m++;
  std::vector<std::vector<int>> nb(static_cast<size_t>(n));
  for (int q = 0; q < T.quads.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      const int a = T.quads(q, k), b = T.quads(q, (k + 1) % 4);
      if (std::find(nb[size_t(a)].begin(), nb[size_t(a)].end(), b) == nb[size_t(a)].end()) {
        nb[size_t(a)].push_back(b);
        nb[size_t(b)].push_back(a);
      }
    }
  Eigen::MatrixX2d disp = Eigen::MatrixX2d::Zero(n, 2);
  for (int v = 0; v < n; ++v)
    if (on_boundary[size_t(v)]) disp.row(v) = L.uv.row(v) - carried.row(v);
  if (m > 0) {
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(m, 2);
    for (int v = 0; v < n; ++v) {
      const int i = index[size_t(v)];
      if (i < 0) continue;
      trip.emplace_back(i, i, double(nb[size_t(v)].size()));
      for (int w : nb[size_t(v)]) {
        if (index[size_t(w)] >= 0)
          trip.emplace_back(i, index[size_t(w)], -1.0);
        else
          rhs.row(i) += disp.row(w);
      }
    }
    Eigen::SparseMatrix<double> A(m, m);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() != Eigen::Success)
      throw InternalError("transport_layout: Laplacian factorisation failed");
    const Eigen::MatrixX2d x = ldlt.solve(rhs);
    for (int v = 0; v < n; ++v)
      if (index[size_t(v)] >= 0) disp.row(v) = x.row(index[size_t(v)]);
  }
  for (int v = 0; v < n; ++v)
    if (!on_boundary[size_t(v)]) L.uv.row(v) = carried.row(v) + disp.row(v);
  // 4. Smoothing, 3D.
  if (cfg.smoothing_rounds > 0) smooth_layout_uv(T, L.uv, on_boundary, cfg.smoothing_rounds);
  const UvLocator loc(slice);
  for (int v = 0; v < n; ++v)
    if (!on_boundary[size_t(v)]) L.V.row(v) = loc.to_3d(L.uv.row(v).transpose()).transpose();
  for (int c = 0; c < 4; ++c) {
    L.boundary_corners[size_t(c)] = L.V.row(T.boundary_corner[size_t(c)]).transpose();
    L.inner_corners[size_t(c)] = L.V.row(T.inner_corner[size_t(c)]).transpose();
  }
  SliceLayoutInfo info;
  check_layout_quads(L, info);
  if (info.folded_quads > 0)
    throw TopologyError("the layout carried from slice " + std::to_string(from.level) + " folds (" +
                        std::to_string(info.folded_quads) + " quads)");
  if (info_out) *info_out = std::move(info);
  return L;
}

}  // namespace hexsweep
