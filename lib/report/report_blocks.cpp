#include "report/report_blocks.h"

#include <algorithm>
#include <limits>

#include "mesh/error.h"

namespace hexsweep {

std::vector<BlockEntry> block_entries(const BaseComplex& bc, const Eigen::VectorXd& sj) {
  std::vector<BlockEntry> out;
  out.reserve(bc.blocks.size());
  for (size_t b = 0; b < bc.blocks.size(); ++b) {
    const BaseComplexBlock& blk = bc.blocks[b];
    BlockEntry e;
    e.id = int(b);
    e.size = {blk.a, blk.b, blk.c};
    e.hexes = (long long)blk.hexes.size();
    double lo = std::numeric_limits<double>::infinity(), sum = 0;
    for (int h : blk.hexes) {
      if (h < 0 || h >= sj.size()) throw InternalError("block_entries: hex id out of range");
      lo = std::min(lo, sj(h));
      sum += sj(h);
      e.inverted += sj(h) <= 0;
    }
    e.scaled_min = blk.hexes.empty() ? std::numeric_limits<double>::quiet_NaN() : lo;
    e.scaled_mean =
        blk.hexes.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / double(blk.hexes.size());
    out.push_back(e);
  }
  return out;
}

}  // namespace hexsweep
