#pragma once
// Block decompositions that are valid multipatch topologies.
//
//   multipatch_conflict(blocks) -> the block and grid direction to split, or
//   nothing when the blocks already form a multipatch that solvers accept:
//     - every block has eight distinct corner vertices;
//     - distinct block edges (different mesh vertex sequences) have distinct
//       pairs of end vertices: MFEM names a patch edge by its two end vertices;
//     - distinct block faces have distinct corner sets: G+Smo and our own
//       interface detection name a face by its four corners.
//   Around a handle the sheets through the singular curves need not separate
//   these (a ring swept as two arcs between a split and a merge gives block
//   edges that run between the same two singular nodes), so the base complex
//   cuts the returned block across the returned direction at its middle and
//   tries again. The direction returned always has at least two cells.
#include <array>
#include <optional>
#include <vector>

#include "quality/base_complex.h"

namespace hexsweep {

struct BlockSplit {
  int block = -1;
  int direction = -1;  // 0, 1, 2: the block's a, b, c
  const char* reason = "";
};

std::optional<BlockSplit> multipatch_conflict(const std::vector<BaseComplexBlock>& blocks);

}  // namespace hexsweep
