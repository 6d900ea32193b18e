#include "skeleton2d/five_patch_layout.h"

#include <algorithm>
#include <cmath>

#include "mesh/error.h"
#include "skeleton2d/uv_locator.h"

namespace hexsweep {
namespace {

// Point at arc-length fraction f of an open polyline.
Vec2 polyline_fraction(const Eigen::MatrixX2d& P, double f) {
  const Eigen::VectorXd arc = polyline_arc(P, false);
  return sample_polyline(P, arc, f * arc(arc.size() - 1));
}

Eigen::MatrixX2d reversed(const Eigen::MatrixX2d& P) { return P.colwise().reverse(); }

// Smallest corner sine of quad q (negative at a reflex corner or if folded).
double quad_min_sine(const Eigen::MatrixX4i& Q, int q, const Eigen::MatrixX2d& uv) {
  double m = 1;
  for (int k = 0; k < 4; ++k) {
    const Vec2 a = uv.row(Q(q, k)).transpose();
    const Vec2 e1 = uv.row(Q(q, (k + 1) % 4)).transpose() - a, e0 = uv.row(Q(q, (k + 3) % 4)).transpose() - a;
    const double l = e1.norm() * e0.norm();
    m = std::min(m, l > 0 ? cross2(e1, e0) / l : -1.0);
  }
  return m;
}

double min_sine(const LayoutTopology& T, const Eigen::MatrixX2d& uv) {
  double m = 1;
  for (int q = 0; q < T.quads.rows(); ++q) m = std::min(m, quad_min_sine(T.quads, q, uv));
  return m;
}

}  // namespace

void smooth_layout_uv(const LayoutTopology& T, Eigen::MatrixX2d& uv, const std::vector<char>& fixed, int rounds) {
  const int n = T.vertex_count;
  std::vector<std::vector<int>> vq(static_cast<size_t>(n)), nb(static_cast<size_t>(n));
  for (int q = 0; q < T.quads.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      const int v = T.quads(q, k);
      vq[size_t(v)].push_back(q);
      for (int o : {T.quads(q, (k + 1) % 4), T.quads(q, (k + 3) % 4)})
        if (std::find(nb[size_t(v)].begin(), nb[size_t(v)].end(), o) == nb[size_t(v)].end()) nb[size_t(v)].push_back(o);
    }
  auto local = [&](int v) {
    double m = 1;
    for (int q : vq[size_t(v)]) m = std::min(m, quad_min_sine(T.quads, q, uv));
    return m;
  };
  for (int r = 0; r < rounds; ++r)
    for (int v = 0; v < n; ++v) {
      if (fixed[size_t(v)] || nb[size_t(v)].empty()) continue;
      Vec2 avg = Vec2::Zero();
      for (int o : nb[size_t(v)]) avg += uv.row(o).transpose();
      avg /= double(nb[size_t(v)].size());
      const Vec2 old = uv.row(v).transpose();
      const double q0 = local(v);
      bool moved = false;
      for (double step : {1.0, 0.5, 0.25}) {
        uv.row(v) = (old + step * (avg - old)).transpose();
        if (local(v) >= q0) {
          moved = true;
          break;
        }
      }
      if (!moved) uv.row(v) = old.transpose();
    }
}


void place_boundary_ring(const BoundaryCurve& curve, const std::array<BoundaryPoint, 4>& p, const LayoutTopology& T,
                         SliceLayout& L, std::vector<char>& on_boundary) {
  const LayoutResolution& res = T.resolution;
  const int n_side[4] = {res.n_u, res.n_v, res.n_u, res.n_v};
  for (int c = 0; c < 4; ++c) {
    const double s0 = p[size_t(c)].s, len = arc_between(curve, s0, p[size_t((c + 1) % 4)].s);
    for (int a = 0; a < n_side[c]; ++a) {
      const BoundaryPoint b = point_at_arc(curve, s0 + double(a) / n_side[c] * len);
      const int vb = T.ring_id(res.n_ring, T.corner_offset[size_t(c)] + a);
      L.uv.row(vb) = b.uv.transpose();
      L.V.row(vb) = b.xyz.transpose();
      on_boundary[size_t(vb)] = 1;
    }
  }
}

void check_layout_quads(const SliceLayout& L, SliceLayoutInfo& info) {
  const LayoutTopology T = layout_topology(L.resolution);
  const double size = bounding_box_diagonal(L.V);
  info.min_quad_area_uv = 1e300;
  info.min_corner_cross_uv = 1e300;
  info.folded_quads = info.degenerate_quads_3d = 0;
  for (int q = 0; q < T.quads.rows(); ++q) {
    Vec2 u[4];
    Vec3 x[4];
    for (int k = 0; k < 4; ++k) u[k] = L.uv.row(T.quads(q, k)).transpose(), x[k] = L.V.row(T.quads(q, k)).transpose();
    double a = 0;
    for (int k = 0; k < 4; ++k) a += cross2(u[k], u[(k + 1) % 4]);
    a *= 0.5;
    info.min_quad_area_uv = std::min(info.min_quad_area_uv, a);
    if (a <= 0) ++info.folded_quads;
    for (int k = 0; k < 4; ++k) {
      const double c = cross2(u[(k + 1) % 4] - u[k], u[(k + 3) % 4] - u[k]);
      info.min_corner_cross_uv = std::min(info.min_corner_cross_uv, a > 0 ? c / a : -1.0);
    }
    const double a3 = 0.5 * ((x[1] - x[0]).cross(x[2] - x[0]).norm() + (x[2] - x[0]).cross(x[3] - x[0]).norm());
    if (!(a3 > 1e-12 * size * size)) ++info.degenerate_quads_3d;
  }
}

SliceLayout five_patch_layout(const SliceComponent& slice, const BoundaryCurve& curve,
                              const std::array<BoundaryPoint, 4>& p, const LayoutResolution& res,
                              const FivePatchConfig& cfg, SliceLayoutInfo* info_out) {
  const LayoutTopology T = layout_topology(res);
  SliceLayoutInfo info;
  info.inner = inner_structure(curve, p, cfg.inner);
  const InnerStructure& in = info.inner;
  const int nr = res.n_ring;
  const int n_side[4] = {res.n_u, res.n_v, res.n_u, res.n_v};

  SliceLayout L;
  L.level = slice.level;
  L.component = slice.component;
  L.value = slice.value;
  L.resolution = res;
  L.V.setZero(T.vertex_count, 3);
  L.uv.setZero(T.vertex_count, 2);
  std::vector<char> on_boundary(size_t(T.vertex_count), 0);
  const double Lc = in.contour_arc(in.contour_arc.size() - 1);

  place_boundary_ring(curve, p, T, L, on_boundary);
  std::array<Eigen::MatrixX2d, 4> boundary_piece, contour_piece;
  for (int c = 0; c < 4; ++c) {
    const int c1 = (c + 1) % 4;
    const double s0 = p[size_t(c)].s;
    double q0 = in.q_s[size_t(c)], qlen = std::fmod(in.q_s[size_t(c1)] - q0, Lc);
    if (qlen < 0) qlen += Lc;
    boundary_piece[size_t(c)] = boundary_piece_uv(curve, s0, p[size_t(c1)].s);
    contour_piece[size_t(c)] = loop_piece(in.contour, in.contour_arc, q0, in.q_s[size_t(c1)]);
    const int kc = T.corner_offset[size_t(c)];
    for (int a = 0; a < n_side[c]; ++a) {
      const double f = double(a) / n_side[c];
      L.uv.row(T.ring_id(0, kc + a)) = loop_point(in.contour, in.contour_arc, q0 + f * qlen).transpose();
    }
    // Connector c: r = n_ring at p_c down to r = 0 at q_c.
    for (int r = 1; r < nr; ++r)
      L.uv.row(T.ring_id(r, kc)) = polyline_fraction(in.connector[size_t(c)], double(nr - r) / nr).transpose();
  }
  for (int c = 0; c < 4; ++c) L.uv.row(T.inner_corner[size_t(c)]) = in.q[size_t(c)].transpose();

  // Patch Q.
  auto spacing_of = [&](const std::array<Eigen::MatrixX2d, 4>& sides) {
    double per = 0;
    for (const auto& s : sides) {
      const Eigen::VectorXd a = polyline_arc(s, false);
      per += a(a.size() - 1);
    }
    return per * cfg.patch_spacing_ratio;
  };
  if (res.n_u >= 2 && res.n_v >= 2) {
    PatchMapStats st;
    const Eigen::MatrixX2d G = map_patch_grid(contour_piece, res.n_u, res.n_v, spacing_of(contour_piece), &st);
    info.flipped_map_triangles += st.flipped_image_triangles;
    info.unlocated_points += st.unlocated_points;
    for (int j = 1; j < res.n_v; ++j)
      for (int i = 1; i < res.n_u; ++i) L.uv.row(T.inner_id(i, j)) = G.row((j - 1) * (res.n_u - 1) + (i - 1));
  }
  // Ring patches.
  for (int c = 0; c < 4; ++c) {
    const int c1 = (c + 1) % 4, n = n_side[c];
    if (nr < 2 || n < 2) continue;  // no interior grid points
    const std::array<Eigen::MatrixX2d, 4> sides = {boundary_piece[size_t(c)], in.connector[size_t(c1)],
                                                   reversed(contour_piece[size_t(c)]),
                                                   reversed(in.connector[size_t(c)])};
    PatchMapStats st;
    const Eigen::MatrixX2d G = map_patch_grid(sides, n, nr, spacing_of(sides), &st);
    info.flipped_map_triangles += st.flipped_image_triangles;
    info.unlocated_points += st.unlocated_points;
    const int kc = T.corner_offset[size_t(c)];
    for (int y = 1; y < nr; ++y)
      for (int a = 1; a < n; ++a) L.uv.row(T.ring_id(nr - y, kc + a)) = G.row((y - 1) * (n - 1) + (a - 1));
  }
  info.min_corner_sine_before = min_sine(T, L.uv);
  if (cfg.smoothing_rounds > 0) smooth_layout_uv(T, L.uv, on_boundary, cfg.smoothing_rounds);
  info.min_corner_sine_uv = min_sine(T, L.uv);
  // uv -> 3D for everything not on the boundary.
  const UvLocator loc(slice);
  for (int v = 0; v < T.vertex_count; ++v)
    if (!on_boundary[size_t(v)]) L.V.row(v) = loc.to_3d(L.uv.row(v).transpose()).transpose();
  for (int c = 0; c < 4; ++c) {
    L.boundary_corners[size_t(c)] = L.V.row(T.boundary_corner[size_t(c)]).transpose();
    L.inner_corners[size_t(c)] = L.V.row(T.inner_corner[size_t(c)]).transpose();
  }
  L.contour_lowered = in.lowered;
  check_layout_quads(L, info);
  if (info_out) *info_out = std::move(info);
  return L;
}

}  // namespace hexsweep
