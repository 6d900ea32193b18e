#include "skeleton2d/boundary_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/error.h"

namespace hexsweep {

BoundaryCurve boundary_curve(const SliceComponent& s) {
  const std::string who = "slice " + std::to_string(s.level) + "/" + std::to_string(s.component);
  if (!s.is_disk || s.boundary_loops.size() != 1)
    throw TopologyError(who + ": not a disk (needs exactly one boundary loop)");
  if (s.uv.rows() != s.V.rows()) throw TopologyError(who + ": not flattened (uv missing)");
  const auto& loop = s.boundary_loops[0];
  if (loop.size() < 3) throw TopologyError(who + ": boundary loop has fewer than 3 vertices");
  BoundaryCurve c;
  const int n = int(loop.size());
  c.uv.resize(n, 2);
  c.xyz.resize(n, 3);
  c.vertex.resize(n);
  for (int i = 0; i < n; ++i) {
    const int v = loop[size_t(i)];
    if (v < 0 || v >= s.V.rows()) throw TopologyError(who + ": boundary loop vertex out of range");
    c.vertex(i) = v;
    c.uv.row(i) = s.uv.row(v);
    c.xyz.row(i) = s.V.row(v);
  }
  if (signed_area(c.uv) <= 0) throw TopologyError(who + ": boundary loop is not counter-clockwise in uv");
  c.arc = polyline_arc(c.uv, true);
  if (!(c.length() > 0)) throw TopologyError(who + ": boundary has zero length");
  c.grid = SegmentGrid(c.uv);
  return c;
}

BoundaryPoint boundary_point(const BoundaryCurve& c, int edge, double t) {
  const int n = c.size();
  edge = ((edge % n) + n) % n;
  const int e1 = (edge + 1) % n;
  BoundaryPoint p;
  p.edge = edge;
  p.t = t;
  p.s = c.arc(edge) + t * (c.arc(edge + 1) - c.arc(edge));
  p.uv = (1 - t) * c.uv.row(edge).transpose() + t * c.uv.row(e1).transpose();
  p.xyz = (1 - t) * c.xyz.row(edge).transpose() + t * c.xyz.row(e1).transpose();
  return p;
}

BoundaryPoint point_at_arc(const BoundaryCurve& c, double s) {
  const double L = c.length();
  s = std::fmod(s, L);
  if (s < 0) s += L;
  const int n = c.size();
  int k = int(std::upper_bound(c.arc.data(), c.arc.data() + n + 1, s) - c.arc.data()) - 1;
  k = std::clamp(k, 0, n - 1);
  const double len = c.arc(k + 1) - c.arc(k);
  return boundary_point(c, k, len > 0 ? std::clamp((s - c.arc(k)) / len, 0.0, 1.0) : 0.0);
}

BoundaryPoint closest_point_uv(const BoundaryCurve& c, const Vec2& x) {
  int k = 0;
  double t = 0;
  c.grid.closest(x, &k, &t);
  return boundary_point(c, k, t);
}

BoundaryPoint closest_point_3d(const BoundaryCurve& c, const Vec3& X) {
  const int n = c.size();
  double best = std::numeric_limits<double>::infinity(), bt = 0;
  int bk = 0;
  for (int k = 0; k < n; ++k) {
    double t;
    const Vec3 f = closest_on_segment3(X, c.xyz.row(k).transpose(), c.xyz.row((k + 1) % n).transpose(), &t);
    const double d = (f - X).squaredNorm();
    if (d < best) {
      best = d;
      bk = k;
      bt = t;
    }
  }
  return boundary_point(c, bk, bt);
}

BoundaryPoint closest_point_3d_near(const BoundaryCurve& c, const Vec3& X, int hint, int window) {
  const int n = c.size();
  if (2 * window + 1 >= n) return closest_point_3d(c, X);
  double best = std::numeric_limits<double>::infinity(), bt = 0;
  int bk = hint;
  for (int o = -window; o <= window; ++o) {
    const int k = ((hint + o) % n + n) % n;
    double t;
    const Vec3 f = closest_on_segment3(X, c.xyz.row(k).transpose(), c.xyz.row((k + 1) % n).transpose(), &t);
    const double d = (f - X).squaredNorm();
    if (d < best) {
      best = d;
      bk = k;
      bt = t;
    }
  }
  return boundary_point(c, bk, bt);
}

double arc_between(const BoundaryCurve& c, double s0, double s1) {
  const double L = c.length();
  double d = std::fmod(s1 - s0, L);
  if (d < 0) d += L;
  return d;
}

bool cyclic_order_ok(const BoundaryCurve& c, const std::array<double, 4>& s, double min_gap) {
  double total = 0;
  for (int j = 0; j < 4; ++j) {
    const double g = arc_between(c, s[size_t(j)], s[size_t((j + 1) % 4)]);
    if (g < min_gap) return false;
    total += g;
  }
  // Strictly CCW once around: the four gaps add up to one loop length.
  return std::abs(total - c.length()) < 1e-6 * c.length();
}

void sort_ccw(std::array<BoundaryPoint, 4>& p) {
  std::sort(p.begin(), p.end(), [](const BoundaryPoint& a, const BoundaryPoint& b) { return a.s < b.s; });
}

Eigen::MatrixX2d boundary_piece_uv(const BoundaryCurve& c, double s0, double s1) {
  const int n = c.size();
  const BoundaryPoint a = point_at_arc(c, s0);
  const double len = arc_between(c, s0, s1);
  std::vector<Vec2> pts{a.uv};
  // Loop vertices strictly inside the piece.
  int k = (a.edge + 1) % n;
  double walked = arc_between(c, s0, c.arc(k));
  for (int guard = 0; guard <= n && walked < len; ++guard) {
    if (walked > 1e-12 * c.length()) pts.push_back(c.uv.row(k).transpose());
    const int k1 = (k + 1) % n;
    walked += c.arc(k + 1) - c.arc(k);
    k = k1;
  }
  pts.push_back(point_at_arc(c, s1).uv);
  Eigen::MatrixX2d P(int(pts.size()), 2);
  for (size_t i = 0; i < pts.size(); ++i) P.row(int(i)) = pts[i].transpose();
  return P;
}

}  // namespace hexsweep
