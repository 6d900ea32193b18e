#pragma once
// The layouts of a sweep as a graph: one node per slice layout (one disk of one
// level set), one directed edge per pair of consecutive disks (lower u -> higher
// u). A bifurcation-free sweep is a single chain; splits and merges (saddles,
// paper §5) will be nodes with two outgoing or incoming edges, so the data need
// not change when bifurcations are added, only the assembly.
#include <array>
#include <vector>

#include "skeleton2d/slice_layout.h"

namespace hexsweep {

struct SweepGraph {
  std::vector<SliceLayout> nodes;
  std::vector<std::array<int, 2>> edges;  // (lower, higher) node ids
};

// A chain graph from layouts already ordered by increasing u.
SweepGraph chain_graph(std::vector<SliceLayout> ordered_layouts);

// The node ids of `graph` in sweep order when it is a single chain (every node
// has at most one incoming and one outgoing edge, all nodes connected, all with
// the same LayoutResolution). Throws TopologyError naming the first node that
// branches (a bifurcation, not supported yet) and ConfigError on mixed
// resolutions or an empty graph.
std::vector<int> chain_order(const SweepGraph& graph);

}  // namespace hexsweep
