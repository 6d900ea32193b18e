#include "sweep/smooth_layout.h"

#include <algorithm>
#include <vector>

#include "mesh/error.h"

namespace hexsweep {
namespace {

// Smallest corner sine of quad q, signed against the quad's reference normal
// n (a corner that folds over has a negative sine).
double quad_min_sine(const Eigen::MatrixX4i& quads, int q, const Eigen::MatrixX3d& V, const Vec3& n) {
  double m = 1;
  for (int c = 0; c < 4; ++c) {
    const Vec3 p = V.row(quads(q, c)).transpose();
    const Vec3 a = V.row(quads(q, (c + 1) % 4)).transpose() - p;
    const Vec3 b = V.row(quads(q, (c + 3) % 4)).transpose() - p;
    const double la = a.norm(), lb = b.norm();
    if (!(la > 0 && lb > 0)) return -1;
    m = std::min(m, a.cross(b).dot(n) / (la * lb));
  }
  return m;
}

// The plain Laplacian's result is kept unless its worst corner sine is below
// 0.5 (30 degrees) and below half the layout's worst before: it made a sliver
// out of a sound layout. (Moderate losses are not a reason: on CGAL's u block
// 30 of 97 layers lose 0.59 -> 0.40 and the plain result still meshes better,
// with every crease corner snapped.)
constexpr double kSliverSine = 0.5, kKeptFraction = 0.5;

}  // namespace

double smooth_layout(SliceLayout& layout, int iterations, double relaxation) {
  const LayoutTopology topo = layout_topology(layout.resolution);
  const int n = topo.vertex_count;
  if (layout.V.rows() != n) throw InternalError("smooth_layout: layout does not match its resolution");
  std::vector<std::vector<int>> nb(static_cast<size_t>(n));
  std::vector<std::vector<int>> quads_of(static_cast<size_t>(n));
  for (int q = 0; q < topo.quads.rows(); ++q)
    for (int c = 0; c < 4; ++c) {
      const int a = topo.quads(q, c), b = topo.quads(q, (c + 1) % 4);
      nb[size_t(a)].push_back(b);
      nb[size_t(b)].push_back(a);
      quads_of[size_t(a)].push_back(q);
    }
  for (auto& l : nb) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  auto quad_normal = [&](int q) {
    const Vec3 p0 = layout.V.row(topo.quads(q, 0)), p1 = layout.V.row(topo.quads(q, 1));
    const Vec3 p2 = layout.V.row(topo.quads(q, 2)), p3 = layout.V.row(topo.quads(q, 3));
    return Vec3((p2 - p0).cross(p3 - p1));
  };
  // Reference normals from the unsmoothed layout: a quad that folds during
  // smoothing then reads as a negative sine instead of turning its normal.
  std::vector<Vec3> ref(size_t(topo.quads.rows()));
  for (int q = 0; q < topo.quads.rows(); ++q) {
    const Vec3 nq = quad_normal(q);
    ref[size_t(q)] = nq.norm() > 0 ? Vec3(nq.normalized()) : Vec3::Zero();
  }
  std::vector<char> fixed(size_t(n), 0);
  for (int v : topo.boundary_loop) fixed[size_t(v)] = 1;
  auto local = [&](int v) {
    double m = 1;
    for (int q : quads_of[size_t(v)]) m = std::min(m, quad_min_sine(topo.quads, q, layout.V, ref[size_t(q)]));
    return m;
  };
  const Eigen::MatrixX3d start = layout.V;
  auto layout_min_sine = [&]() {
    double m = 1;
    for (int q = 0; q < topo.quads.rows(); ++q)
      m = std::min(m, quad_min_sine(topo.quads, q, layout.V, ref[size_t(q)]));
    return m;
  };
  auto tangent_step = [&](int v, const Eigen::MatrixX3d& V, double factor) {
    Vec3 m = Vec3::Zero();
    for (int w : nb[size_t(v)]) m += V.row(w).transpose();
    m /= double(nb[size_t(v)].size());
    Vec3 normal = Vec3::Zero();
    for (int q : quads_of[size_t(v)]) normal += quad_normal(q);
    Vec3 d = factor * (m - V.row(v).transpose());
    if (normal.norm() > 0) {
      normal.normalize();
      d -= d.dot(normal) * normal;
    }
    return d;
  };
  // 1. Plain Laplacian (Jacobi, half steps): it spreads Q's flat corners best
  //    where the layout is near-isotropic (round and elliptic slices).
  const double before = layout_min_sine();
  {
    Eigen::MatrixX3d next = layout.V;
    for (int it = 0; it < iterations; ++it) {
      for (int v = 0; v < n; ++v)
        if (!fixed[size_t(v)]) next.row(v) = layout.V.row(v) + tangent_step(v, layout.V, 0.5).transpose();
      layout.V = next;
    }
  }
  // 2. Where it lowered the layout's worst corner (it drags strongly
  //    anisotropic layouts towards equal edge lengths), start again with the
  //    quality-monotone sweeps instead.
  const bool plain_kept = layout_min_sine() >= std::min(kSliverSine, kKeptFraction * before);
  if (!plain_kept) layout.V = start;
  for (int it = 0; it < iterations && !plain_kept; ++it) {
    bool moved_any = false;
    for (int v = 0; v < n; ++v) {
      if (fixed[size_t(v)]) continue;
      const Vec3 old = layout.V.row(v).transpose();
      const Vec3 d = tangent_step(v, layout.V, relaxation);
      if (!(d.norm() > 0)) continue;
      const double q0 = local(v);
      bool moved = false;
      for (double step : {1.0, 0.5, 0.25}) {
        layout.V.row(v) = (old + step * d).transpose();
        if (local(v) >= q0) {
          moved = true;
          break;
        }
      }
      if (!moved) layout.V.row(v) = old.transpose();
      moved_any = moved_any || moved;
    }
    if (!moved_any) break;
  }
  for (size_t c = 0; c < 4; ++c) layout.inner_corners[c] = layout.V.row(topo.inner_corner[c]).transpose();
  return (layout.V - start).rowwise().norm().maxCoeff();
}

}  // namespace hexsweep
