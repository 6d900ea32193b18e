#include "field/extremities.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

namespace hexsweep {
namespace {

// Dijkstra along the edges (adjacency lists `adj`, lengths `len`), built
// once: the mean distance needs a dozen passes.
std::vector<double> distances(const std::vector<std::vector<int>>& adj,
                              const std::vector<std::vector<double>>& len, int source) {
  std::vector<double> d(adj.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[size_t(source)] = 0;
  q.push({0.0, source});
  while (!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if (dv > d[size_t(v)]) continue;
    for (size_t k = 0; k < adj[size_t(v)].size(); ++k) {
      const int w = adj[size_t(v)][k];
      const double dw = dv + len[size_t(v)][k];
      if (dw < d[size_t(w)]) {
        d[size_t(w)] = dw;
        q.push({dw, w});
      }
    }
  }
  return d;
}

int find_root(std::vector<int>& parent, int x) {
  while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
  return x;
}

}  // namespace

Extremities find_extremities(const SurfaceMesh& s, const ExtremityOptions& o) {
  Extremities out;
  const int n = int(s.V.rows());
  if (n == 0 || s.F.rows() == 0) return out;
  std::vector<std::vector<int>> adj(static_cast<size_t>(n));
  double edge_sum = 0;
  long edge_count = 0;
  for (int f = 0; f < s.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = s.F(f, k), b = s.F(f, (k + 1) % 3);
      adj[size_t(a)].push_back(b);
      adj[size_t(b)].push_back(a);
      edge_sum += (s.V.row(a) - s.V.row(b)).norm();
      ++edge_count;
    }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  const double mean_edge = edge_sum / double(std::max(1L, edge_count));
  std::vector<std::vector<double>> len(adj.size());
  for (size_t v = 0; v < adj.size(); ++v)
    for (int w : adj[v]) len[v].push_back((s.V.row(int(v)) - s.V.row(w)).norm());

  // The largest connected component (by vertex count): the outer surface of
  // a solid with cavities, the main part of a multi-part file.
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (int v = 0; v < n; ++v)
    for (int w : adj[size_t(v)]) parent[size_t(find_root(parent, v))] = find_root(parent, w);
  std::vector<int> size(static_cast<size_t>(n), 0);
  for (int v = 0; v < n; ++v)
    if (!adj[size_t(v)].empty()) ++size[size_t(find_root(parent, v))];
  const int root = int(std::max_element(size.begin(), size.end()) - size.begin());
  if (size[size_t(root)] < 2) return out;
  int seed = 0;
  while (find_root(parent, seed) != root) ++seed;

  // f = mean geodesic distance to farthest-point samples of the component
  // (the first two are the ends of the geodesic diameter): an approximate
  // average geodesic distance, largest at the tips of protrusions. Moving
  // along a protrusion of length L away from the body takes a point L
  // farther from every sample not on it, so its tip stands about L above the
  // saddle where it starts; a bump stands its small height. The distance
  // from one source instead sees an arm next to the source "from the side"
  // (its tip barely higher than the crotch around it), and from a point on
  // the body it sees the far side of every arm as higher than the tip.
  const std::vector<double> d0 = distances(adj, len, seed);
  int a = seed;
  for (int v = 0; v < n; ++v)
    if (std::isfinite(d0[size_t(v)]) && d0[size_t(v)] > d0[size_t(a)]) a = v;
  std::vector<double> nearest_source = distances(adj, len, a), f = nearest_source;
  int sources = 1;
  for (; sources < o.samples; ++sources) {
    int far = a;
    for (int v = 0; v < n; ++v)
      if (std::isfinite(nearest_source[size_t(v)]) && nearest_source[size_t(v)] > nearest_source[size_t(far)])
        far = v;
    if (sources == 1) out.diameter = nearest_source[size_t(far)];
    if (!(nearest_source[size_t(far)] > 0)) break;
    const std::vector<double> d = distances(adj, len, far);
    for (int v = 0; v < n; ++v) {
      nearest_source[size_t(v)] = std::min(nearest_source[size_t(v)], d[size_t(v)]);
      f[size_t(v)] += d[size_t(v)];
    }
  }
  if (!(out.diameter > 0)) return out;
  for (double& x : f) x /= sources;
  std::vector<int> order;
  for (int v = 0; v < n; ++v)
    if (std::isfinite(f[size_t(v)])) order.push_back(v);
  // Decreasing f; ties by vertex id, so the result does not depend on sort internals.
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return f[size_t(x)] != f[size_t(y)] ? f[size_t(x)] > f[size_t(y)] : x < y; });
  const int b = order.front();

  // Superlevel-set persistence: sweep f downwards; a vertex with no processed
  // neighbour is a new peak; where regions meet, every one but the highest
  // peak's dies, its persistence being its peak's height above this vertex.
  std::vector<int> comp(size_t(n), -1), peak(size_t(n), -1);  // comp: union-find over processed vertices
  std::vector<double> persistence(size_t(n), -1);
  for (int v : order) {
    int best = -1;
    std::vector<int> roots;
    for (int w : adj[size_t(v)])
      if (comp[size_t(w)] >= 0) {
        const int r = find_root(comp, w);
        if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
      }
    comp[size_t(v)] = v;
    if (roots.empty()) {
      peak[size_t(v)] = v;
      ++out.candidates;
      continue;
    }
    for (int r : roots) {
      const int p = peak[size_t(r)];
      if (best < 0 || f[size_t(p)] > f[size_t(peak[size_t(best)])] ||
          (f[size_t(p)] == f[size_t(peak[size_t(best)])] && p < peak[size_t(best)]))
        best = r;
    }
    for (int r : roots)
      if (r != best) {
        persistence[size_t(peak[size_t(r)])] = f[size_t(peak[size_t(r)])] - f[size_t(v)];
        comp[size_t(r)] = best;
      }
    comp[size_t(v)] = best;
  }
  persistence[size_t(b)] = f[size_t(b)] - f[size_t(order.back())];  // the global maximum: above the minimum

  const double floor = o.min_region > 0 ? o.min_region : 2 * mean_edge;
  auto region = [&](double p) {
    return std::clamp(o.region_fraction * p, floor, std::max(floor, o.max_region * out.diameter));
  };
  std::vector<int> others;
  for (int v : order)
    if (persistence[size_t(v)] >= o.min_prominence * out.diameter) others.push_back(v);
  std::sort(others.begin(), others.end(), [&](int x, int y) {
    return persistence[size_t(x)] != persistence[size_t(y)] ? persistence[size_t(x)] > persistence[size_t(y)]
                                                            : x < y;
  });
  for (int v : others)
    out.tips.push_back({v, s.V.row(v).transpose(), persistence[size_t(v)], region(persistence[size_t(v)])});
  // No two regions meet: each keeps at most options.apart x the geodesic
  // distance to the nearest other tip (the floor can be large on a coarse
  // surface: CGAL's tripod, 0.62 against tips 1 apart, so that min and max
  // overlapped and every extremity design failed).
  for (size_t i = 0; i < out.tips.size(); ++i) {
    const std::vector<double> d = distances(adj, len, out.tips[i].vertex);
    for (size_t j = 0; j < out.tips.size(); ++j)
      if (j != i && std::isfinite(d[size_t(out.tips[j].vertex)]))
        out.tips[i].radius = std::min(out.tips[i].radius, o.apart * d[size_t(out.tips[j].vertex)]);
  }
  return out;
}

}  // namespace hexsweep
