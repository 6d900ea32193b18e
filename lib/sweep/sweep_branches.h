#pragma once
// The level sets of a sweep as a graph of disks (paper §5): a node per slice
// component, an edge between components of consecutive levels that are joined
// through the volume between them, and its decomposition into branches
// (maximal runs of one disk per level) and bifurcation events.
//
//   SweepStructure sweep_structure(levels, tets, u)
//     levels: the level sets of u in increasing value (extract_level_sets);
//     Two components of levels l and l + 1 are joined when one connected set of
//     tets whose u-range meets [u_l, u_l+1] (adjacent through faces whose
//     u-range meets it too) holds triangles of both: the volume between the
//     two slices connects them.
//     Events: where the edges between two consecutive levels are not one-to-one,
//     each connected group of that bipartite graph with one disk below and
//     several above is a split, several below and one above a merge (n-way
//     splits and merges with n >= 2 are one event: the layout is split by n - 1
//     lines at once). Components with no predecessor start a branch at a
//     minimum end, those with no successor end one at a maximum end.
//     Throws TopologyError (naming the level and u) for a group with several
//     disks on both sides (a split and a merge between the same two slices:
//     more slices separate them).
#include <array>
#include <string>
#include <vector>

#include "mesh/meshes.h"
#include "slice/slice.h"

namespace hexsweep {

struct SweepBranch {
  std::vector<std::array<int, 2>> slices;  // (level, component), increasing level
  int start_event = -1;  // event the branch leaves (-1: it starts at a minimum end)
  int end_event = -1;    // event it enters (-1: it ends at a maximum end)
};

struct SweepEvent {
  enum class Kind { split, merge } kind = Kind::split;
  int level_below = -1;           // last level before the event (the next level is after it)
  std::vector<int> below, above;  // branch ids (one on the single side)
  double value = 0;               // u midway between the two levels
};

struct SweepStructure {
  std::vector<SweepBranch> branches;
  std::vector<SweepEvent> events;
  int node_count = 0, edge_count = 0;
};

SweepStructure sweep_structure(const std::vector<LevelSet>& levels, const TetMesh& tets, const Eigen::VectorXd& u);

// "3 branches, 1 split (u = 0.61)" style summary.
std::string describe(const SweepStructure& s);

}  // namespace hexsweep

namespace hexsweep {

// Joins the two events at both ends of `branch` into one when they are of the
// same kind (a split whose part splits again, or a merge whose result merges
// again): the branch disappears and its parts (or merging branches) join the
// other event's, which becomes n-way. Used for branches too short to hold
// their own junctions (the fingers of a hand leave the palm at nearly one
// height). Branch and event ids after `branch` shift down by one.
// Precondition: both ends of `branch` are events of the same kind.
void join_events_through(SweepStructure& s, int branch);

}  // namespace hexsweep
