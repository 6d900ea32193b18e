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
//   With cuts (docs/config.md "cuts"), the sweep closes across each cut disk:
//   the branch that starts next to the disk (its u = 0 side) and the one that
//   ends next to it (u = 1) are found by the distance of their end slices to
//   the disk, their layouts are tied in the size problem (the second's last
//   layout meets the first's first one, turned by closing_rotation), the
//   first's first layout is appended to the second branch
//   (append_closing_layout), both ends stay open, and the second's last layer
//   is merged into the first's first layer (merge_vertices): one mesh without
//   a seam, the cut's quads a block boundary (seam_faces).
//   Throws TopologyError naming the event or branch when a step cannot be done
//   (a branch too short between two events, inherited corners out of order),
//   naming the cut when no slice or the same branch lies next to both of its
//   sides, or when the loop around a cut loses cells it never gets back (a
//   split whose other part ends at a maximum, with no merge on the loop to
//   return them: the layout sizes cannot agree).
#include <array>
#include <string>
#include <vector>

#include "field/cut_tets.h"
#include "geometry/surface_projector.h"
#include "skeleton2d/build_layouts.h"
#include "sweep/assemble_hexes.h"
#include "sweep/bifurcation_junction.h"
#include "sweep/sweep_branches.h"

namespace hexsweep {

// A cut disk the sweep closes across (cut_tets.h): its name and the points on it.
struct SweepCut {
  std::string where;      // "cuts[i]"
  Eigen::MatrixX3d disk;  // positions of the disk's vertices
};

// The cut disks of a cut-open tet mesh (cut_tets.h): each cut's `low` vertices.
std::vector<SweepCut> sweep_cuts(const TetMesh& tets, const std::vector<CutSide>& cuts);

// How the sweep closes across one cut.
struct SweepClosure {
  std::string where;  // "cuts[i]"
  int from = -1;      // branch that ends at the cut (its u = 1 side)
  int to = -1;        // branch that starts there (its u = 0 side)
  int rotation = 0;   // quarter turns of `to`'s numbering where `from` meets it
};

// What the report says about a branching sweep.
struct BranchingSummary {
  SweepStructure structure;
  std::vector<LayoutResolution> resolution;  // per branch (own numbering)
  std::vector<std::array<double, 2>> target; // cells n_u, n_v each branch would take on its own
  std::vector<int> slices;                   // slices per branch, after thinning
  std::vector<int> layers;                   // hex layers per branch
  std::vector<JunctionStats> junctions;      // per event
  std::vector<SweepClosure> closures;        // per cut
  int flipped_hexes = 0;                     // turned over by orient_hexes
  std::string bifurcation = "basic";         // junction style: "basic" or "valence5"
};

struct BranchingSweep {
  BranchingSummary summary;
  std::vector<std::vector<SliceComponent>> slices;  // per branch, after thinning
  std::vector<std::vector<SliceLayout>> layouts;    // per branch
  std::vector<LayoutStats> stats;                   // per branch
  SweepHexes hexes;                                 // the whole mesh, consistently oriented
  // Every event's saddle patches as built (bifurcation_junction.h; event:
  // index into summary.structure.events, grid: vertex ids of hexes.mesh).
  std::vector<SaddlePatch> saddle_patches;
  std::vector<std::string> warnings;
  double seconds_layouts = 0, seconds_assemble = 0;
};

// Preconditions: levels in increasing u, flattened, every component a disk;
// layout.target_edge > 0 (the in-slice cell size).
BranchingSweep branching_sweep(const std::vector<LevelSet>& levels, const TetMesh& tets,
                               const Eigen::VectorXd& u, const SurfaceProjector& projector,
                               const LayoutConfig& layout, const AssembleConfig& assemble,
                               const std::vector<SweepCut>& cuts = {});

}  // namespace hexsweep
