#include "sweep/sweep_graph.h"

#include <string>

#include "mesh/error.h"

namespace hexsweep {

SweepGraph chain_graph(std::vector<SliceLayout> ordered_layouts) {
  SweepGraph g;
  g.nodes = std::move(ordered_layouts);
  for (int i = 0; i + 1 < int(g.nodes.size()); ++i) g.edges.push_back({i, i + 1});
  return g;
}

std::vector<int> chain_order(const SweepGraph& graph) {
  const int n = int(graph.nodes.size());
  if (n == 0) throw ConfigError("sweep has no slice layouts");
  std::vector<int> next(size_t(n), -1), prev(size_t(n), -1);
  for (const auto& e : graph.edges) {
    if (e[0] < 0 || e[0] >= n || e[1] < 0 || e[1] >= n || e[0] == e[1])
      throw InternalError("sweep graph edge refers to a missing node");
    if (next[size_t(e[0])] >= 0 || prev[size_t(e[1])] >= 0) {
      const int at = next[size_t(e[0])] >= 0 ? e[0] : e[1];
      throw TopologyError("sweep branches at slice level " + std::to_string(graph.nodes[size_t(at)].level) +
                          " (bifurcations are not supported yet)");
    }
    next[size_t(e[0])] = e[1];
    prev[size_t(e[1])] = e[0];
  }
  int start = -1;
  for (int i = 0; i < n; ++i)
    if (prev[size_t(i)] < 0) {
      if (start >= 0) throw TopologyError("sweep splits into several disconnected parts");
      start = i;
    }
  if (start < 0) throw TopologyError("sweep graph is a cycle");
  std::vector<int> order;
  for (int v = start; v >= 0; v = next[size_t(v)]) {
    if (!(graph.nodes[size_t(v)].resolution == graph.nodes[size_t(start)].resolution))
      throw ConfigError("slice layouts of one sweep must share one resolution");
    order.push_back(v);
  }
  if (int(order.size()) != n) throw TopologyError("sweep graph is not connected");
  return order;
}

}  // namespace hexsweep
