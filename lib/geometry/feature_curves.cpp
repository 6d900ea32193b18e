#include "geometry/feature_curves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "mesh/triangle_adjacency.h"

namespace hexsweep {

double FeatureCurves::length(int c) const {
  double len = 0;
  const auto& ch = chains[size_t(c)];
  for (size_t i = 0; i + 1 < ch.size(); ++i) len += (V.row(ch[i + 1]) - V.row(ch[i])).norm();
  return len;
}

FeatureCurves detect_feature_curves(const SurfaceMesh& s, const FeatureOptions& o) {
  FeatureCurves out;
  out.V = s.V;
  const int nv = int(s.V.rows()), nf = int(s.F.rows());
  const std::vector<Vec3> normal = unit_triangle_normals(s);
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = s.F(f, k), b = s.F(f, (k + 1) % 3);
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  const double cos_limit = std::cos(o.angle_degrees * std::acos(-1.0) / 180.0);
  std::vector<std::vector<int>> adj(static_cast<size_t>(nv));
  for (const auto& [e, faces] : edge_faces) {
    if (faces.size() != 2) continue;
    const Vec3& n0 = normal[size_t(faces[0])];
    const Vec3& n1 = normal[size_t(faces[1])];
    if (n0.squaredNorm() == 0 || n1.squaredNorm() == 0) continue;
    if (n0.dot(n1) < cos_limit) {
      adj[size_t(e.first)].push_back(e.second);
      adj[size_t(e.second)].push_back(e.first);
    }
  }
  // Corners: feature degree other than 2, or a sharp turn between the two edges.
  const double cos_turn = std::cos(o.corner_degrees * std::acos(-1.0) / 180.0);
  std::vector<char> corner(static_cast<size_t>(nv), 0);
  for (int v = 0; v < nv; ++v) {
    const auto& a = adj[size_t(v)];
    if (a.empty()) continue;
    if (a.size() != 2) {
      corner[size_t(v)] = 1;
      continue;
    }
    const Vec3 d0 = (s.V.row(v) - s.V.row(a[0])).transpose(), d1 = (s.V.row(a[1]) - s.V.row(v)).transpose();
    if (d0.norm() > 0 && d1.norm() > 0 && d0.normalized().dot(d1.normalized()) < cos_turn) corner[size_t(v)] = 1;
  }
  // Walk chains: from every corner along each unvisited feature edge, then the
  // remaining (corner-free) loops.
  std::map<std::pair<int, int>, char> used;
  auto take = [&](int a, int b) { return used.emplace(std::make_pair(std::min(a, b), std::max(a, b)), 1).second; };
  auto walk = [&](int start, int next) {
    std::vector<int> chain = {start};
    int prev = start, cur = next;
    while (true) {
      chain.push_back(cur);
      if (corner[size_t(cur)] || cur == start) break;
      const auto& a = adj[size_t(cur)];
      const int nxt = a[0] == prev ? a[1] : a[0];
      if (!take(cur, nxt)) break;
      prev = cur;
      cur = nxt;
    }
    return chain;
  };
  std::vector<std::vector<int>> chains;
  for (int v = 0; v < nv; ++v)
    if (corner[size_t(v)])
      for (int w : adj[size_t(v)])
        if (take(v, w)) chains.push_back(walk(v, w));
  for (int v = 0; v < nv; ++v)
    for (int w : adj[size_t(v)])
      if (take(v, w)) chains.push_back(walk(v, w));
  for (auto& c : chains) {
    out.chains.push_back(std::move(c));
    if (out.length(int(out.chains.size()) - 1) < o.min_length) out.chains.pop_back();
  }
  std::vector<char> is_end(size_t(nv), 0);
  for (const auto& c : out.chains)
    if (c.front() != c.back()) is_end[size_t(c.front())] = is_end[size_t(c.back())] = 1;
  for (int v = 0; v < nv; ++v)
    if (is_end[size_t(v)]) out.corners.push_back(v);
  return out;
}

Vec3 closest_on_chain(const FeatureCurves& f, int c, const Vec3& p, double* distance) {
  return closest_on_chain_part(f, c, 0, f.chains[size_t(c)].size() - 1, p, distance);
}

Vec3 closest_on_chain_part(const FeatureCurves& f, int c, size_t first, size_t last, const Vec3& p,
                           double* distance) {
  const auto& ch = f.chains[size_t(c)];
  double best = std::numeric_limits<double>::infinity();
  Vec3 point = f.V.row(ch[first]).transpose();
  for (size_t i = first; i < last; ++i) {
    const Vec3 a = f.V.row(ch[i]).transpose(), b = f.V.row(ch[i + 1]).transpose();
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec3 q = a + t * ab;
    const double d = (p - q).squaredNorm();
    if (d < best) {
      best = d;
      point = q;
    }
  }
  if (distance) *distance = std::sqrt(best);
  return point;
}

}  // namespace hexsweep
