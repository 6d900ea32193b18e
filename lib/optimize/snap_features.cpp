#include "optimize/snap_features.h"

#include "optimize/hex_objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace hexsweep {
namespace {

// Smallest scaled Jacobian a snapped chain may leave in the hexes it moves.
constexpr double kMinSnapQuality = 0.05;
// Shortest chain snapped, in mean boundary edge lengths of the hex mesh.
constexpr double kMinChainEdges = 5.0;

}  // namespace

FeatureSnap snap_to_features(HexMesh& mesh, const HexStructure& s, const FeatureCurves& f) {
  const int nv = int(mesh.V.rows());
  FeatureSnap out;
  out.chain_kept.assign(f.chains.size(), 0);
  out.vertex_chain.assign(size_t(nv), -1);
  out.path_neighbours.assign(size_t(nv), {-1, -1});
  out.fixed.assign(size_t(nv), 0);
  std::vector<int> boundary;
  double h = 0;
  int edges = 0;
  for (int v = 0; v < nv; ++v) {
    if (s.boundary_neighbours[size_t(v)].empty()) continue;
    boundary.push_back(v);
    for (int w : s.boundary_neighbours[size_t(v)]) {
      h += (mesh.V.row(w) - mesh.V.row(v)).norm();
      ++edges;
    }
  }
  if (boundary.empty() || f.chains.empty()) return out;
  h /= edges;
  const double corner_reach = 4.0;  // in mean boundary edges: a cut-off corner is often 2-3 away
  auto P = [&](int v) { return Vec3(mesh.V.row(v).transpose()); };
  auto nearest = [&](const Vec3& p, double& d) {
    int best = -1;
    d = std::numeric_limits<double>::infinity();
    for (int v : boundary) {
      const double dv = (P(v) - p).squaredNorm();
      if (dv < d) {
        d = dv;
        best = v;
      }
    }
    d = std::sqrt(d);
    return best;
  };

  // Chains shorter than a few hex edges are below the mesh's resolution (on
  // scanned surfaces mostly noise): neither they nor their corners are snapped.
  std::vector<char>& kept = out.chain_kept;
  std::vector<char> kept_corner(size_t(f.V.rows()), 0);
  for (int c = 0; c < int(f.chains.size()); ++c) {
    kept[size_t(c)] = f.length(c) >= kMinChainEdges * h;
    out.short_chains += !kept[size_t(c)];
    if (kept[size_t(c)] && !f.closed(c))
      kept_corner[size_t(f.chains[size_t(c)].front())] = kept_corner[size_t(f.chains[size_t(c)].back())] = 1;
  }

  // 1. Corners.
  std::vector<int> corner_vertex(size_t(f.V.rows()), -1);
  {
    std::vector<std::pair<double, std::pair<int, int>>> claims;  // (distance, (corner, hex vertex))
    for (int c : f.corners) {
      if (!kept_corner[size_t(c)]) continue;
      double d;
      const int v = nearest(f.V.row(c).transpose(), d);
      if (v >= 0 && d < corner_reach * h) claims.push_back({d, {c, v}});
      else ++out.missed_corners;
    }
    std::sort(claims.begin(), claims.end());
    for (const auto& [d, cv] : claims) {
      const int v = cv.second;
      if (out.fixed[size_t(v)]) {
        ++out.missed_corners;  // two corners nearest to one vertex: the closer keeps it
        continue;
      }
      const Eigen::RowVector3d old = mesh.V.row(v);
      mesh.V.row(v) = f.V.row(cv.first);
      bool valid = true;
      for (int hx : s.vertex_hexes[size_t(v)]) valid = valid && hex_quality(mesh, hx) >= kMinSnapQuality;
      if (!valid) {
        mesh.V.row(v) = old;
        ++out.missed_corners;
        continue;
      }
      out.fixed[size_t(v)] = 1;
      corner_vertex[size_t(cv.first)] = v;
      ++out.snapped_corners;
    }
  }

  // 2. Chains: cheapest boundary path between the end vertices.
  std::vector<double> dist(static_cast<size_t>(nv));
  std::vector<int> from(static_cast<size_t>(nv));
  auto distance_to_part = [&](int chain, size_t first, size_t last, const Vec3& p) {
    double d = 0;
    closest_on_chain_part(f, chain, first, last, p, &d);
    return d;
  };
  auto path_between = [&](int chain, int a, int b, size_t first, size_t last) {
    std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[size_t(a)] = 0;
    from[size_t(a)] = -1;
    queue.push({0, a});
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[size_t(v)]) continue;
      if (v == b) break;
      for (int w : s.boundary_neighbours[size_t(v)]) {
        // Other chains' vertices and corners are not crossed (b is the goal).
        if (w != b && (out.fixed[size_t(w)] || out.vertex_chain[size_t(w)] >= 0)) continue;
        const Vec3 mid = 0.5 * (P(v) + P(w));
        const double cost = (P(w) - P(v)).norm() * (1 + 20 * distance_to_part(chain, first, last, mid) / h);
        if (d + cost < dist[size_t(w)]) {
          dist[size_t(w)] = d + cost;
          from[size_t(w)] = v;
          queue.push({d + cost, w});
        }
      }
    }
    std::vector<int> path;
    if (!std::isfinite(dist[size_t(b)])) return path;
    for (int v = b; v != -1; v = from[size_t(v)]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    for (int v : path)
      if (distance_to_part(chain, first, last, P(v)) > corner_reach * h) return std::vector<int>();
    return path;
  };
  // Moves the inner vertices of `path` onto the chain, unless that leaves one
  // of their hexes (nearly) degenerate: a path that zigzags between two grid
  // rows collapses quads when straightened, and a mesh with a missed feature
  // is better than a mesh with a collapsed element.
  std::vector<int> mark(size_t(mesh.H.rows()), -1);
  int stamp = 0;
  auto claim = [&](int chain, const std::vector<int>& path) {
    std::vector<std::pair<int, Eigen::RowVector3d>> saved;
    for (size_t i = 1; i + 1 < path.size(); ++i) {
      const int v = path[i];
      saved.push_back({v, mesh.V.row(v)});
      mesh.V.row(v) = closest_on_chain(f, chain, P(v)).transpose();
    }
    ++stamp;
    bool valid = true;
    for (const auto& [v, old] : saved)
      for (int hx : s.vertex_hexes[size_t(v)]) {
        if (mark[size_t(hx)] == stamp) continue;
        mark[size_t(hx)] = stamp;
        if (hex_quality(mesh, hx) < kMinSnapQuality) valid = false;
      }
    if (!valid) {
      for (const auto& [v, old] : saved) mesh.V.row(v) = old;
      return false;
    }
    for (size_t i = 1; i + 1 < path.size(); ++i) {
      out.vertex_chain[size_t(path[i])] = chain;
      out.path_neighbours[size_t(path[i])] = {path[i - 1], path[i + 1]};
    }
    return true;
  };

  for (int c = 0; c < int(f.chains.size()); ++c) {
    const auto& ch = f.chains[size_t(c)];
    if (!kept[size_t(c)]) continue;
    if (!f.closed(c)) {
      const int a = corner_vertex[size_t(ch.front())], b = corner_vertex[size_t(ch.back())];
      std::vector<int> path;
      if (a >= 0 && b >= 0 && a != b) path = path_between(c, a, b, 0, ch.size() - 1);
      if (path.empty() || !claim(c, path)) {
        ++out.missed_chains;
        continue;
      }
      ++out.snapped_chains;
      continue;
    }
    // Closed loop: split at the vertex half way round, both ends slide on it.
    const double half = 0.5 * f.length(c);
    size_t mid = 1;
    for (double run = 0; mid + 1 < ch.size(); ++mid) {
      run += (f.V.row(ch[mid]) - f.V.row(ch[mid - 1])).norm();
      if (run >= half) break;
    }
    double da, db;
    const int a = nearest(f.V.row(ch.front()).transpose(), da), b = nearest(f.V.row(ch[mid]).transpose(), db);
    if (a == b || da > 2 * h || db > 2 * h || out.fixed[size_t(a)] || out.fixed[size_t(b)] ||
        out.vertex_chain[size_t(a)] >= 0 || out.vertex_chain[size_t(b)] >= 0) {
      ++out.missed_chains;
      continue;
    }
    const std::vector<int> first = path_between(c, a, b, 0, mid);
    Eigen::MatrixX3d first_positions(Eigen::Index(first.size()), 3);
    for (size_t i = 0; i < first.size(); ++i) first_positions.row(Eigen::Index(i)) = mesh.V.row(first[i]);
    if (first.size() < 2 || !claim(c, first)) {  // its inner vertices now block the second half's search
      ++out.missed_chains;
      continue;
    }
    const std::vector<int> second = path_between(c, b, a, mid, ch.size() - 1);
    if (second.size() < 2 || !claim(c, second)) {
      for (size_t i = 1; i + 1 < first.size(); ++i) {  // undo the first half: the loop is matched whole or not at all
        out.vertex_chain[size_t(first[i])] = -1;
        mesh.V.row(first[i]) = first_positions.row(Eigen::Index(i));
      }
      ++out.missed_chains;
      continue;
    }
    out.vertex_chain[size_t(a)] = out.vertex_chain[size_t(b)] = c;
    out.path_neighbours[size_t(a)] = {second[second.size() - 2], first[1]};
    out.path_neighbours[size_t(b)] = {first[first.size() - 2], second[1]};
    mesh.V.row(a) = closest_on_chain(f, c, P(a)).transpose();
    mesh.V.row(b) = closest_on_chain(f, c, P(b)).transpose();
    ++out.snapped_chains;
  }
  for (int v = 0; v < nv; ++v) out.curve_vertices += out.vertex_chain[size_t(v)] >= 0;
  return out;
}

}  // namespace hexsweep
