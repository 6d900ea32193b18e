#include "skeleton2d/medial_axis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "mesh/error.h"
#include "skeleton2d/cdt2.h"

namespace hexsweep {
namespace {

using cdt2::CDT;
using cdt2::K;

Vec2 circumcentre(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2 * cross2(ab, ac);
  if (std::abs(d) < 1e-300) return (a + b + c) / 3;
  const double b2 = ab.squaredNorm(), c2 = ac.squaredNorm();
  return a + Vec2(ac.y() * b2 - ab.y() * c2, ab.x() * c2 - ac.x() * b2) / d;
}

// Faces reachable from the infinite face without crossing a constraint get
// info -1 (outside); the others get info 0 for now (inside).
bool triangulate(const Eigen::MatrixX2d& S, MedialAxis& m) {
  const int n = int(S.rows());
  CDT cdt;
  std::vector<CDT::Vertex_handle> vh(static_cast<size_t>(n));
  try {
    for (int i = 0; i < n; ++i) {
      vh[size_t(i)] = cdt.insert(K::Point_2(S(i, 0), S(i, 1)));
      vh[size_t(i)]->info() = i;
    }
    if (int(cdt.number_of_vertices()) != n) return false;  // duplicate samples
    for (int i = 0; i < n; ++i) cdt.insert_constraint(vh[size_t(i)], vh[size_t((i + 1) % n)]);
  } catch (const std::exception&) {
    return false;  // intersecting constraints: polygon not simple
  }
  if (int(cdt.number_of_vertices()) != n) return false;
  cdt2::mark_inside(cdt, 0);
  int count = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() >= 0) f->info() = count++;
  if (count == 0) return false;
  m.centre.resize(count, 2);
  m.radius.resize(count);
  m.feet.resize(count, 3);
  m.area.resize(count);
  m.adjacency.assign(size_t(count), {});
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const int id = f->info();
    if (id < 0) continue;
    Vec2 p[3];
    for (int k = 0; k < 3; ++k) {
      const int v = f->vertex(k)->info();
      m.feet(id, k) = v;
      p[k] = S.row(v).transpose();
    }
    m.area(id) = 0.5 * cross2(p[1] - p[0], p[2] - p[0]);
    m.centre.row(id) = circumcentre(p[0], p[1], p[2]).transpose();
    m.radius(id) = (m.centre.row(id).transpose() - p[0]).norm();
    for (int k = 0; k < 3; ++k) {
      auto g = f->neighbor(k);
      if (!cdt.is_infinite(g) && g->info() >= 0 && !cdt.is_constrained(CDT::Edge(f, k)))
        m.adjacency[size_t(id)].push_back(g->info());
    }
  }
  m.total_area = m.area.sum();
  return true;
}

}  // namespace

int MedialAxis::degree(int v) const {
  int d = 0;
  for (int w : adjacency[size_t(v)]) d += kept[size_t(w)] ? 1 : 0;
  return d;
}

MedialAxis medial_axis(const BoundaryCurve& curve, const MedialAxisConfig& cfg) {
  if (cfg.samples < 8) throw ConfigError("medial axis needs at least 8 boundary samples");
  if (!(cfg.prune_area_ratio >= 0 && cfg.prune_area_ratio < 1))
    throw ConfigError("medial axis prune area ratio must be in [0, 1)");
  MedialAxis m;
  const int n = cfg.samples;
  const double L = curve.length();
  Eigen::MatrixX2d S(n, 2);
  m.sample_s.resize(n);
  for (int i = 0; i < n; ++i) {
    m.sample_s(i) = L * i / n;
    S.row(i) = point_at_arc(curve, m.sample_s(i)).uv.transpose();
  }
  bool ok = false;
  for (int rounds = cfg.smoothing_rounds; rounds >= 0 && !ok; rounds = rounds > 0 ? 0 : -1) {
    Eigen::MatrixX2d T = S;
    for (int r = 0; r < rounds; ++r) {
      Eigen::MatrixX2d U = T;
      for (int i = 0; i < n; ++i)
        U.row(i) = 0.5 * T.row(i) + 0.25 * (T.row((i + n - 1) % n) + T.row((i + 1) % n));
      T = U;
    }
    m = MedialAxis{};
    m.sample_s.resize(n);
    for (int i = 0; i < n; ++i) m.sample_s(i) = L * i / n;
    m.samples = T;
    ok = triangulate(T, m);
  }
  if (!ok) throw TopologyError("medial axis: boundary polygon is not simple");

  const int N = int(m.centre.rows());
  m.kept.assign(size_t(N), 1);
  std::vector<double> absorbed(size_t(N), 0.0);
  const double limit = cfg.prune_area_ratio * m.total_area;
  // Repeatedly remove the smallest branch below the limit.
  for (;;) {
    double best_area = std::numeric_limits<double>::infinity();
    std::vector<int> best_branch;
    int best_junction = -1;
    for (int v = 0; v < N; ++v) {
      if (!m.kept[size_t(v)] || m.degree(v) != 1) continue;
      std::vector<int> branch{v};
      double a = m.area(v) + absorbed[size_t(v)];
      int prev = -1, cur = v, junction = -1;
      for (;;) {
        int next = -1;
        for (int w : m.adjacency[size_t(cur)])
          if (m.kept[size_t(w)] && w != prev) next = w;
        if (next < 0) break;  // reached the other end: the axis is a single path
        if (m.degree(next) >= 3) {
          junction = next;
          break;
        }
        prev = cur;
        cur = next;
        branch.push_back(cur);
        a += m.area(cur) + absorbed[size_t(cur)];
      }
      if (junction < 0) continue;
      if (a < best_area) {
        best_area = a;
        best_branch = branch;
        best_junction = junction;
      }
    }
    if (best_junction < 0 || !(best_area < limit)) break;
    for (int v : best_branch) m.kept[size_t(v)] = 0;
    absorbed[size_t(best_junction)] += best_area;
    ++m.pruned_branches;
  }
  for (int v = 0; v < N; ++v) {
    if (!m.kept[size_t(v)]) continue;
    const int d = m.degree(v);
    if (d <= 1) m.end_points.push_back(v);
    if (d >= 3) m.branch_points.push_back(v);
  }
  return m;
}

}  // namespace hexsweep
