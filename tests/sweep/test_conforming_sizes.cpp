// Conforming layout sizes across bifurcations (sweep/conforming_sizes.h):
// every junction's sums and equalities hold exactly, sizes stay positive and
// near their targets, and a quarter-turned layout swaps its roles.
#include <gtest/gtest.h>

#include "mesh/error.h"
#include "sweep/conforming_sizes.h"

namespace hexsweep {
namespace {

TEST(ConformingSizes, SplitSumsTheColumnsAndSharesTheRows) {
  // Parent 10 x 6 splits into two children that would like 4 x 5 and 7 x 6.
  const std::vector<SizeTarget> t = {{10, 6, 50}, {4, 5, 30}, {7, 6, 30}};
  const auto s = solve_conforming_sizes(t, {{0, false, {1, 2}, {0, 0}}});
  EXPECT_EQ(s[0][0], s[1][0] + s[2][0]);
  EXPECT_EQ(s[0][1], s[1][1]);
  EXPECT_EQ(s[0][1], s[2][1]);
  for (const auto& x : s) EXPECT_GE(std::min(x[0], x[1]), 1);
  EXPECT_NEAR(s[0][0], 11, 1);  // between the parent's 10 and the children's 11
  EXPECT_NEAR(s[0][1], 6, 1);
}

TEST(ConformingSizes, AQuarterTurnedWholeSplitsItsRows) {
  // The parent is split across its rows: its n_v is the children's n_u sum.
  const std::vector<SizeTarget> t = {{5, 12, 50}, {6, 5, 30}, {6, 5, 30}};
  const auto s = solve_conforming_sizes(t, {{0, true, {1, 2}, {0, 0}}});
  EXPECT_EQ(s[0][1], s[1][0] + s[2][0]);
  EXPECT_EQ(s[0][0], s[1][1]);
  EXPECT_EQ(s[0][0], s[2][1]);
}

TEST(ConformingSizes, AHandleSplitsAndMergesConsistently) {
  // 0 splits into 1 and 2, which merge into 3 (a ring swept side to side).
  const std::vector<SizeTarget> t = {{8, 4, 20}, {3, 4, 40}, {5, 4, 40}, {9, 4, 20}};
  const auto s = solve_conforming_sizes(t, {{0, false, {1, 2}, {0, 0}}, {3, false, {1, 2}, {0, 0}}});
  EXPECT_EQ(s[0][0], s[1][0] + s[2][0]);
  EXPECT_EQ(s[3][0], s[1][0] + s[2][0]);
  EXPECT_EQ(s[0][0], s[3][0]);
  for (int b = 1; b < 4; ++b) EXPECT_EQ(s[size_t(b)][1], s[0][1]);
}

TEST(ConformingSizes, ThreeWaySplitAndATinyBranchStayPositive) {
  const std::vector<SizeTarget> t = {{6, 3, 10}, {0.2, 3, 10}, {3, 3, 10}, {3, 3, 10}};
  const auto s = solve_conforming_sizes(t, {{0, false, {1, 2, 3}, {0, 0, 0}}});
  EXPECT_EQ(s[0][0], s[1][0] + s[2][0] + s[3][0]);
  for (const auto& x : s) EXPECT_GE(std::min(x[0], x[1]), 1);
}

TEST(ConformingSizes, BridgeColumnsAreAddedToTheParentsSum) {
  // The valence-5 junction keeps one parent column between two children, so
  // the parent has one more column than its children together; a 3-way split
  // has two bridges. A handle (split, then merge) keeps both sums.
  const std::vector<SizeTarget> t = {{10, 6, 50}, {4, 5, 30}, {7, 6, 30}};
  SizeJunction j{0, false, {1, 2}, {0, 0}};
  j.extra_u = 1;
  auto s = solve_conforming_sizes(t, {j});
  EXPECT_EQ(s[0][0], s[1][0] + s[2][0] + 1);
  EXPECT_EQ(s[0][1], s[1][1]);
  EXPECT_NEAR(s[0][0], 11, 1);
  const std::vector<SizeTarget> t3 = {{9, 3, 10}, {2, 3, 10}, {2, 3, 10}, {2, 3, 10}};
  SizeJunction j3{0, false, {1, 2, 3}, {0, 0, 0}};
  j3.extra_u = 2;
  s = solve_conforming_sizes(t3, {j3});
  EXPECT_EQ(s[0][0], s[1][0] + s[2][0] + s[3][0] + 2);
  const std::vector<SizeTarget> th = {{8, 4, 20}, {3, 4, 40}, {5, 4, 40}, {9, 4, 20}};
  SizeJunction a{0, false, {1, 2}, {0, 0}}, b{3, false, {1, 2}, {0, 0}};
  a.extra_u = b.extra_u = 1;
  s = solve_conforming_sizes(th, {a, b});
  EXPECT_EQ(s[0][0], s[1][0] + s[2][0] + 1);
  EXPECT_EQ(s[3][0], s[1][0] + s[2][0] + 1);
  for (const auto& x : s) EXPECT_GE(std::min(x[0], x[1]), 1);
}

TEST(ConformingSizes, ABranchThatMustContainItselfIsRefused) {
  // Branch 0 split into 0 and 1: n_u(0) = n_u(0) + n_u(1) has no positive solution.
  const std::vector<SizeTarget> t = {{4, 4, 1}, {4, 4, 1}};
  EXPECT_THROW(solve_conforming_sizes(t, {{0, false, {0, 1}, {0, 0}}}), TopologyError);
}

}  // namespace
}  // namespace hexsweep
