#include "skeleton2d/inner_structure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "mesh/error.h"

namespace hexsweep {
namespace {

struct Grid {
  Vec2 lo;
  double h = 1;
  int nx = 0, ny = 0;  // vertices per row / column
  std::vector<double> f;
  double at(int i, int j) const { return f[size_t(j) * nx + i]; }
  Vec2 pos(int i, int j) const { return lo + h * Vec2(i, j); }
};

Grid distance_grid(const BoundaryCurve& c, double h) {
  Grid g;
  const Vec2 lo = c.uv.colwise().minCoeff().transpose(), hi = c.uv.colwise().maxCoeff().transpose();
  g.h = h;
  g.lo = lo - Vec2::Constant(h);
  g.nx = int(std::ceil((hi.x() - lo.x()) / h)) + 3;
  g.ny = int(std::ceil((hi.y() - lo.y()) / h)) + 3;
  g.f.assign(size_t(g.nx) * g.ny, 0.0);
  const int n = c.size();
  std::vector<double> xs;
  for (int j = 0; j < g.ny; ++j) {
    const double y = g.lo.y() + h * j;
    // Scanline crossings give inside/outside for the whole row.
    xs.clear();
    for (int k = 0; k < n; ++k) {
      const double y0 = c.uv(k, 1), y1 = c.uv((k + 1) % n, 1);
      if ((y0 > y) != (y1 > y))
        xs.push_back(c.uv(k, 0) + (y - y0) * (c.uv((k + 1) % n, 0) - c.uv(k, 0)) / (y1 - y0));
    }
    std::sort(xs.begin(), xs.end());
    size_t q = 0;
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.lo.x() + h * i;
      while (q < xs.size() && xs[q] <= x) ++q;
      const bool inside = (q % 2) == 1;
      // Outside only the sign matters (the contour level d is > 0).
      g.f[size_t(j) * g.nx + i] = inside ? c.grid.closest(Vec2(x, y)) : -h;
    }
  }
  return g;
}

// Marching squares at level d: closed loops, region {f >= d} on the left.
std::vector<std::vector<Vec2>> contour_loops(const Grid& g, double d) {
  const int nx = g.nx, ny = g.ny;
  // Edge ids: horizontal (i,j)-(i+1,j) -> 2 (j nx + i); vertical (i,j)-(i,j+1) -> 2 (j nx + i) + 1.
  auto hid = [&](int i, int j) { return 2 * (long(j) * nx + i); };
  auto vid = [&](int i, int j) { return 2 * (long(j) * nx + i) + 1; };
  auto point = [&](long id) {
    const long base = id / 2;
    const int i = int(base % nx), j = int(base / nx);
    const int i1 = (id % 2) ? i : i + 1, j1 = (id % 2) ? j + 1 : j;
    const double a = g.at(i, j) - d, b = g.at(i1, j1) - d;
    const double t = std::clamp(a / (a - b), 0.0, 1.0);
    return Vec2((1 - t) * g.pos(i, j) + t * g.pos(i1, j1));
  };
  std::unordered_map<long, long> next;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const bool in[4] = {g.at(i, j) >= d, g.at(i + 1, j) >= d, g.at(i + 1, j + 1) >= d, g.at(i, j + 1) >= d};
      // CCW cell edges: c0c1, c1c2, c2c3, c3c0.
      const long e[4] = {hid(i, j), vid(i + 1, j), hid(i, j + 1), vid(i, j)};
      std::vector<int> out_t, in_t;  // edges with in->out / out->in transitions (CCW walk)
      int trans[4];
      for (int k = 0; k < 4; ++k) {
        const bool a = in[k], b = in[(k + 1) % 4];
        trans[k] = (a && !b) ? 1 : (!a && b) ? -1 : 0;
      }
      int count = 0;
      for (int k = 0; k < 4; ++k) count += trans[k] != 0;
      if (count == 0) continue;
      bool use_next = true;
      if (count == 4) {
        const double centre = 0.25 * (g.at(i, j) + g.at(i + 1, j) + g.at(i + 1, j + 1) + g.at(i, j + 1));
        use_next = centre >= d;
      }
      for (int k = 0; k < 4; ++k) {
        if (trans[k] != 1) continue;
        // Pair with the next (or previous) out->in transition along the CCW walk.
        for (int s = 1; s < 4; ++s) {
          const int m = use_next ? (k + s) % 4 : (k - s + 4) % 4;
          if (trans[m] == -1) {
            next[e[k]] = e[m];
            break;
          }
        }
      }
    }
  std::vector<std::vector<Vec2>> loops;
  std::unordered_map<long, char> used;
  for (const auto& kv : next) {
    if (used.count(kv.first)) continue;
    std::vector<Vec2> loop;
    long cur = kv.first;
    while (!used.count(cur)) {
      used[cur] = 1;
      loop.push_back(point(cur));
      auto it = next.find(cur);
      if (it == next.end()) break;
      cur = it->second;
    }
    // Drop near-duplicate consecutive points (crossings at grid vertices).
    std::vector<Vec2> clean;
    for (const Vec2& p : loop)
      if (clean.empty() || (p - clean.back()).norm() > 1e-9 * g.h) clean.push_back(p);
    while (clean.size() > 1 && (clean.front() - clean.back()).norm() <= 1e-9 * g.h) clean.pop_back();
    if (clean.size() >= 3) loops.push_back(clean);
  }
  return loops;
}

double closest_on_loop(const Eigen::MatrixX2d& P, const Eigen::VectorXd& arc, const Vec2& x, Vec2* foot) {
  const int n = int(P.rows());
  double best = std::numeric_limits<double>::infinity(), bs = 0;
  for (int k = 0; k < n; ++k) {
    double t;
    const Vec2 f = closest_on_segment(x, P.row(k).transpose(), P.row((k + 1) % n).transpose(), &t);
    const double dd = (f - x).squaredNorm();
    if (dd < best) {
      best = dd;
      bs = arc(k) + t * (arc(k + 1) - arc(k));
      if (foot) *foot = f;
    }
  }
  return bs;
}

double loop_gap(double L, double a, double b) {
  double d = std::fmod(b - a, L);
  return d < 0 ? d + L : d;
}

// Largest total turning (radians) of an open polyline within any window of a
// quarter of its length: a V's tip turns by more than 90 degrees in a short
// stretch, a rounded end spreads its turn over the whole side.
double sharpest_turn(const Eigen::MatrixX2d& P) {
  const Eigen::Index n = P.rows();
  if (n < 3) return 0;
  const Eigen::VectorXd arc = polyline_arc(P, false);
  const double window = 0.25 * arc(n - 1);
  std::vector<double> turn(size_t(n), 0.0);
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const Vec2 a = (P.row(k) - P.row(k - 1)).transpose(), b = (P.row(k + 1) - P.row(k)).transpose();
    if (a.norm() > 0 && b.norm() > 0) turn[size_t(k)] = std::abs(std::atan2(cross2(a, b), a.dot(b)));
  }
  double best = 0, sum = 0;
  Eigen::Index lo = 1;
  for (Eigen::Index hi = 1; hi + 1 < n; ++hi) {
    sum += turn[size_t(hi)];
    while (arc(hi) - arc(lo) > window) sum -= turn[size_t(lo++)];
    best = std::max(best, sum);
  }
  return best;
}

// A side tip turning by more than this within a quarter of the side is a V.
constexpr double kPointedTurn = 0.5 * M_PI;

// Replaces each side of Q that bulges out like a V (sagitta above
// max_sagitta x its chord, every point on the outer side of the chord, and a
// tip that turns by more than 90 degrees within a quarter of the side) by
// its chord. On a thin lens the offset contour ends in a V whose arms leave
// the long sides almost straight on, so Q's corner quads there open to nearly
// 180 degrees; with the chord they are right-angled, and the V's area goes
// to the ring patch, whose inner side is the same chord. The chord lies
// inside the contour's region (the side is convex outward), so inside the
// slice. Quarter arcs of a round slice (sagitta 0.21 x chord) stay.
void straighten_pointed_sides(InnerStructure& in, double max_sagitta) {
  const double Lc = in.contour_arc(in.contour_arc.size() - 1);
  const double spacing = Lc / double(std::max<Eigen::Index>(1, in.contour.rows()));
  std::array<Eigen::MatrixX2d, 4> side;
  bool any = false;
  for (int j = 0; j < 4; ++j) {
    side[size_t(j)] = loop_piece(in.contour, in.contour_arc, in.q_s[size_t(j)], in.q_s[size_t((j + 1) % 4)]);
    const Vec2 a = in.q[size_t(j)], b = in.q[size_t((j + 1) % 4)];
    const double len = (b - a).norm();
    if (!(len > 0)) continue;
    const Vec2 t = (b - a) / len;
    double outward = 0, inward = 0;
    for (Eigen::Index k = 0; k < side[size_t(j)].rows(); ++k) {
      const double off = -cross2(t, side[size_t(j)].row(k).transpose() - a);  // > 0: right of a->b, outside
      outward = std::max(outward, off);
      inward = std::max(inward, -off);
    }
    if (outward > max_sagitta * len && inward <= 1e-3 * len &&
        sharpest_turn(side[size_t(j)]) > kPointedTurn) {
      const int n = std::max(2, int(std::ceil(len / spacing)));
      Eigen::MatrixX2d chord(n + 1, 2);
      for (int k = 0; k <= n; ++k) chord.row(k) = (a + (double(k) / n) * (b - a)).transpose();
      side[size_t(j)] = chord;
      ++in.straightened_sides;
      any = true;
    }
  }
  if (!any) return;
  std::vector<Vec2> pts;
  std::array<size_t, 4> start{};
  for (int j = 0; j < 4; ++j) {
    start[size_t(j)] = pts.size();
    for (Eigen::Index k = 0; k + 1 < side[size_t(j)].rows(); ++k)
      pts.push_back(side[size_t(j)].row(k).transpose());
  }
  in.contour.resize(Eigen::Index(pts.size()), 2);
  for (size_t i = 0; i < pts.size(); ++i) in.contour.row(Eigen::Index(i)) = pts[i].transpose();
  in.contour_arc = polyline_arc(in.contour, true);
  for (int j = 0; j < 4; ++j) in.q_s[size_t(j)] = in.contour_arc(Eigen::Index(start[size_t(j)]));
}

}  // namespace

Vec2 loop_point(const Eigen::MatrixX2d& P, const Eigen::VectorXd& arc, double s) {
  const double L = arc(arc.size() - 1);
  s = std::fmod(s, L);
  if (s < 0) s += L;
  return sample_polyline(P, arc, s);
}

Eigen::MatrixX2d loop_piece(const Eigen::MatrixX2d& P, const Eigen::VectorXd& arc, double s0, double s1) {
  const int n = int(P.rows());
  const double L = arc(n);
  const double len = loop_gap(L, s0, s1);
  std::vector<Vec2> pts{loop_point(P, arc, s0)};
  // Vertices strictly between s0 and s0 + len.
  double a0 = std::fmod(s0, L);
  if (a0 < 0) a0 += L;
  int k = int(std::upper_bound(arc.data(), arc.data() + n + 1, a0) - arc.data());  // first vertex after s0
  for (int guard = 0; guard < n; ++guard) {
    const int kk = k % n;
    const double off = loop_gap(L, a0, arc(kk));
    if (off >= len - 1e-12 * L || (guard > 0 && off == 0)) break;
    if (off > 1e-12 * L) pts.push_back(P.row(kk).transpose());
    ++k;
  }
  pts.push_back(loop_point(P, arc, s1));
  Eigen::MatrixX2d R(int(pts.size()), 2);
  for (size_t i = 0; i < pts.size(); ++i) R.row(int(i)) = pts[i].transpose();
  return R;
}

InnerStructure inner_structure(const BoundaryCurve& c, const std::array<BoundaryPoint, 4>& p,
                               const InnerConfig& cfg) {
  if (!(cfg.ratio > 0 && cfg.ratio < 1)) throw ConfigError("inner contour ratio must be in (0, 1)");
  if (!(cfg.lower_factor > 0 && cfg.lower_factor < 1)) throw ConfigError("contour lower factor must be in (0, 1)");
  if (cfg.grid < 8) throw ConfigError("inner structure grid must have at least 8 cells");
  InnerStructure out;
  const Vec2 ext = c.uv.colwise().maxCoeff() - c.uv.colwise().minCoeff();
  double h = ext.maxCoeff() / cfg.grid;
  Grid g = distance_grid(c, h);
  out.d_max = *std::max_element(g.f.begin(), g.f.end());
  if (!(out.d_max > 0)) throw TopologyError("inner structure: slice has no interior");
  // Resolve the contour with at least ~4 cells across the ring.
  out.d = cfg.ratio * out.d_max;
  std::vector<std::vector<Vec2>> loops;
  for (int guard = 0; guard < 60; ++guard) {
    if (out.d < 4 * g.h && g.h > ext.maxCoeff() / 1000) {
      g = distance_grid(c, std::max(out.d / 4, ext.maxCoeff() / 1000));
    }
    loops = contour_loops(g, out.d);
    if (loops.size() == 1) break;
    out.d *= cfg.lower_factor;
    out.lowered = true;
  }
  if (loops.size() != 1) throw TopologyError("inner structure: the offset contour never became one loop");
  const auto& L0 = loops[0];
  out.contour.resize(int(L0.size()), 2);
  for (size_t i = 0; i < L0.size(); ++i) out.contour.row(int(i)) = L0[i].transpose();
  if (signed_area(out.contour) < 0) out.contour = out.contour.colwise().reverse().eval();
  out.contour_arc = polyline_arc(out.contour, true);
  const double Lc = out.contour_arc(out.contour_arc.size() - 1);

  // Inner corners by gradient ascent of the distance.
  const int n = c.size();
  const double step = std::min(g.h, out.d / 8);
  for (int j = 0; j < 4; ++j) {
    const BoundaryPoint& b = p[size_t(j)];
    const Vec2 a = c.uv.row(b.edge).transpose(), e = c.uv.row((b.edge + 1) % n).transpose();
    Vec2 t = (e - a).normalized();
    if (b.t < 1e-6 || b.t > 1 - 1e-6) {  // at a vertex: average the two edges' tangents
      const int v = b.t < 0.5 ? b.edge : (b.edge + 1) % n;
      const Vec2 t0 = (c.uv.row(v) - c.uv.row((v + n - 1) % n)).transpose().normalized();
      const Vec2 t1 = (c.uv.row((v + 1) % n) - c.uv.row(v)).transpose().normalized();
      if ((t0 + t1).norm() > 1e-9) t = (t0 + t1).normalized();
    }
    std::vector<Vec2> path{b.uv};
    Vec2 x = b.uv + 0.5 * step * Vec2(-t.y(), t.x());
    double dx = c.grid.closest(x);
    const int max_steps = int(8 * out.d_max / step) + 100;
    bool reached = false;
    for (int it = 0; it < max_steps; ++it) {
      Vec2 foot;
      dx = c.grid.closest(x, nullptr, nullptr, &foot);
      if (dx >= out.d) {
        // Bisection between the last path point and x.
        Vec2 lo = path.back(), hi = x;
        for (int k = 0; k < 30; ++k) {
          const Vec2 mid = 0.5 * (lo + hi);
          (c.grid.closest(mid) >= out.d ? hi : lo) = mid;
        }
        x = hi;
        reached = true;
        break;
      }
      path.push_back(x);
      Vec2 gdir = x - foot;
      if (gdir.norm() < 1e-300) gdir = Vec2(-t.y(), t.x());
      x += step * gdir.normalized();
    }
    if (!reached) x = path.back();
    Vec2 foot;
    out.q_s[size_t(j)] = closest_on_loop(out.contour, out.contour_arc, x, &foot);
    out.q[size_t(j)] = foot;
    path.push_back(foot);
    out.connector[size_t(j)].resize(int(path.size()), 2);
    for (size_t k = 0; k < path.size(); ++k) out.connector[size_t(j)].row(int(k)) = path[k].transpose();
  }
  // Cyclic order check; fall back to the p_j's arc fractions from q_0.
  bool ok = true;
  double total = 0;
  for (int j = 0; j < 4; ++j) {
    const double gap = loop_gap(Lc, out.q_s[size_t(j)], out.q_s[size_t((j + 1) % 4)]);
    ok = ok && gap > 0.02 * Lc;
    total += gap;
  }
  ok = ok && std::abs(total - Lc) < 1e-6 * Lc;
  if (!ok) {
    out.q_rule = "fraction";
    for (int j = 1; j < 4; ++j) {
      const double frac = arc_between(c, p[0].s, p[size_t(j)].s) / c.length();
      out.q_s[size_t(j)] = std::fmod(out.q_s[0] + frac * Lc, Lc);
      out.q[size_t(j)] = loop_point(out.contour, out.contour_arc, out.q_s[size_t(j)]);
      // Straight connector from p_j to the new q_j.
      out.connector[size_t(j)].resize(2, 2);
      out.connector[size_t(j)].row(0) = p[size_t(j)].uv.transpose();
      out.connector[size_t(j)].row(1) = out.q[size_t(j)].transpose();
    }
  }
  if (cfg.max_side_sagitta > 0) straighten_pointed_sides(out, cfg.max_side_sagitta);
  return out;
}

}  // namespace hexsweep
