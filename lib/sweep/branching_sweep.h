#pragma once
// The generalized sweep (paper §5, §6): level sets that split and merge.
//
//   BranchingSweep branching_sweep(levels, tets, u, projector, layout, assemble)
//     levels: flattened disk level sets of u (several components allowed);
//     1. sweep_structure: branches (one disk per level) and events (splits and
//        merges, n-way allowed);
//     2. near every event the slices are thinned out so the junction has
//        room: the branch whose layout W is cut keeps its slices at least
//        n_ring cells from the event (the arch stands there), the parts' at
//        least half a cell;
//     3. corners per branch in sweep order (match_sweep_corners): a branch that
//        starts at an event inherits its first corners from W (a split: W's
//        corners and the neck ends, where the parts separate) or from the
//        branches that merge into it; W is numbered from the corner that lines
//        its columns up with the parts (rotate_layout);
//     4. one integer problem for all layout sizes (conforming_sizes.h);
//     5. five-patch layouts per branch with those sizes, hex layers per branch
//        (assemble_chain: ends at a minimum or maximum are capped or padded,
//        ends at an event stay open);
//     6. one junction per event (bifurcation_junction.h), then one consistent
//        orientation for the whole mesh (orient_hexes.h).
//   Throws TopologyError naming the event or branch when a step cannot be done
//   (a branch too short between two events, inherited corners out of order).
#include <array>
#include <string>
#include <vector>

#include "geometry/surface_projector.h"
#include "skeleton2d/build_layouts.h"
#include "sweep/assemble_hexes.h"
#include "sweep/bifurcation_junction.h"
#include "sweep/sweep_branches.h"

namespace hexsweep {

// What the report says about a branching sweep.
struct BranchingSummary {
  SweepStructure structure;
  std::vector<LayoutResolution> resolution;  // per branch (own numbering)
  std::vector<std::array<double, 2>> target; // cells n_u, n_v each branch would take on its own
  std::vector<int> slices;                   // slices per branch, after thinning
  std::vector<int> layers;                   // hex layers per branch
  std::vector<JunctionStats> junctions;      // per event
  int flipped_hexes = 0;                     // turned over by orient_hexes
  std::string bifurcation = "basic";         // junction style: "basic" or "valence5"
};

struct BranchingSweep {
  BranchingSummary summary;
  std::vector<std::vector<SliceComponent>> slices;  // per branch, after thinning
  std::vector<std::vector<SliceLayout>> layouts;    // per branch
  std::vector<LayoutStats> stats;                   // per branch
  SweepHexes hexes;                                 // the whole mesh, consistently oriented
  std::vector<std::string> warnings;
  double seconds_layouts = 0, seconds_assemble = 0;
};

// Preconditions: levels in increasing u, flattened, every component a disk;
// layout.target_edge > 0 (the in-slice cell size).
BranchingSweep branching_sweep(const std::vector<LevelSet>& levels, const TetMesh& tets, const Eigen::VectorXd& u,
                               const SurfaceProjector& projector, const LayoutConfig& layout,
                               const AssembleConfig& assemble);

}  // namespace hexsweep
