// The automatic search's ranking rule (sweep/automatic_candidates.h,
// candidate_rank and why_better) on hex-stage results that differ in one
// criterion at a time, in the order docs/config.md gives.
#include <gtest/gtest.h>

#include "sweep/automatic_candidates.h"

namespace hexsweep {
namespace {

HexStageResult result(int inverted, double volume_error, double input_to_hex, int blocks, double min_sj) {
  HexStageResult h;
  h.quality.inverted = inverted;
  h.quality.min = min_sj;
  h.fidelity.volume_error = volume_error;
  h.fidelity.input_to_hex = input_to_hex;
  h.base_complex.blocks.resize(size_t(blocks));
  return h;
}

const RankLimits limits{0.05, 0.2};

bool better(const HexStageResult& a, const HexStageResult& b) {
  return candidate_rank(a, limits) > candidate_rank(b, limits);
}

// The femur at defaults: slabs across its width kept no inverted hex but
// left out 65 % of the volume; its end regions had one inverted hex and
// filled the shape. A mesh without most of the shape is no mesh of it.
TEST(CandidateRank, GrossMissLosesToAnInvertedHexThatFillsTheShape) {
  const HexStageResult slabs = result(0, 0.65, 0.78, 7, 0.15);
  const HexStageResult ends = result(1, 0.0245, 0.0224, 7, -0.001);
  EXPECT_TRUE(better(ends, slabs));
  EXPECT_FALSE(better(slabs, ends));
  const std::string why = why_better(ends, slabs, limits);
  EXPECT_EQ(why.rfind("the other misses more than 20% of the shape", 0), 0u) << why;
}

// Below the gross-miss bound the inverted count still comes first: a mesh
// missing 9 % (over the 5 % limit) with no inverted hex beats one that fills
// the shape with three.
TEST(CandidateRank, BelowTheGrossMissInvertedHexesComeFirst) {
  const HexStageResult missing_some = result(0, 0.09, 0.06, 20, 0.2);
  const HexStageResult inverted = result(3, 0.01, 0.01, 7, -0.3);
  EXPECT_TRUE(better(missing_some, inverted));
  EXPECT_EQ(why_better(missing_some, inverted, limits).rfind("fewer inverted hexes", 0), 0u);
}

// The torus of ../shared at defaults: its 5 % end regions gave 33 blocks,
// no inverted hex, but 18 folded inside (one with a corner whose three edges
// lay on the surface, scaled Jacobian 2e-14) and 5 patches that could not be
// certified; the 2 % end regions gave 35 blocks, none folded, every patch
// certified. Folded hexes come right after the inverted count, before
// fidelity and blocks.
TEST(CandidateRank, HexesFoldedInsideComeAfterInvertedAndBeforeBlocks) {
  HexStageResult folded = result(0, 0.011, 0.011, 33, 2e-14);
  folded.folded_inside = std::vector<int>(18, 0);
  const HexStageResult clean = result(0, 0.016, 0.007, 35, 0.26);
  EXPECT_TRUE(better(clean, folded));
  EXPECT_FALSE(better(folded, clean));
  const std::string why = why_better(clean, folded, limits);
  EXPECT_EQ(why.rfind("fewer hexes folded inside (0 against 18", 0), 0u) << why;
  // An inverted hex still counts for more than any number folded.
  EXPECT_TRUE(better(folded, result(1, 0.011, 0.011, 33, -0.01)));
  EXPECT_NE(candidate_figures(folded).find("0 inverted, 18 folded inside,"), std::string::npos)
      << candidate_figures(folded);
  EXPECT_EQ(candidate_figures(clean).find("folded"), std::string::npos);
}

TEST(CandidateRank, ThenFillingThenBlocksThenMinimum) {
  // Same inverted count: filling the shape wins over missing 6 %.
  EXPECT_TRUE(better(result(0, 0.01, 0.01, 30, 0.1), result(0, 0.06, 0.01, 5, 0.9)));
  // Both miss part of it: the one missing less wins, blocks do not count.
  EXPECT_TRUE(better(result(0, 0.07, 0.01, 30, 0.1), result(0, 0.12, 0.01, 5, 0.9)));
  // Both fill it: fewer blocks, then the higher minimum.
  EXPECT_TRUE(better(result(0, 0.01, 0.01, 5, 0.1), result(0, 0.01, 0.01, 7, 0.9)));
  EXPECT_TRUE(better(result(0, 0.01, 0.01, 7, 0.5), result(0, 0.01, 0.01, 7, 0.4)));
  EXPECT_EQ(why_better(result(0, 0.01, 0.01, 5, 0.1), result(0, 0.01, 0.01, 7, 0.9), limits)
                .rfind("fewer blocks", 0),
            0u);
}

}  // namespace
}  // namespace hexsweep
