#pragma once
// Per-block rows of the report (size and hex quality of each base-complex block).
#include <vector>

#include "quality/base_complex.h"
#include "report/run_report.h"

namespace hexsweep {

// One entry per block of `bc`, with the Verdict scaled Jacobian `sj` (one value
// per hex of the mesh bc was computed from) summarized over its hexes.
std::vector<BlockEntry> block_entries(const BaseComplex& bc, const Eigen::VectorXd& sj);

}  // namespace hexsweep
