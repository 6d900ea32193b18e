// StageMeter: per-stage wall/CPU time and a peak memory that belongs to the
// stage (the kernel's high-water mark is reset at each stage start).
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <vector>

#include "pipeline/stage_meter.h"

using namespace hexsweep;

TEST(StageMeter, PeakBelongsToItsStage) {
  StageMeter m;
  m.start("big");
  {
    std::vector<char> block(size_t(300) << 20);
    std::memset(block.data(), 1, block.size());  // touch every page: resident
    volatile char sink = block[block.size() / 2];
    (void)sink;
  }
  m.start("small");
  // Busy for a moment so CPU time is measurable.
  const auto t0 = std::chrono::steady_clock::now();
  volatile double x = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(50)) x = x + 1;
  m.finish();
  ASSERT_EQ(m.stages().size(), 2u);
  const StageResources &big = m.stages()[0], &small = m.stages()[1];
  EXPECT_EQ(big.stage, "big");
  EXPECT_EQ(small.stage, "small");
  EXPECT_GE(small.wall_s, 0.05);
  ASSERT_TRUE(small.cpu_s.has_value());
  EXPECT_GT(*small.cpu_s, 0.01);
  if (!big.peak_memory_mb)
    GTEST_SKIP() << "this kernel does not let the peak be reset (/proc/self/clear_refs)";
  ASSERT_TRUE(small.peak_memory_mb.has_value());
  EXPECT_GT(*big.peak_memory_mb, 300.0);
  EXPECT_LT(*small.peak_memory_mb, *big.peak_memory_mb - 250.0)
      << "the second stage must not inherit the first's peak";
  EXPECT_EQ(*m.peak_mb(), *big.peak_memory_mb);
}
