// One consistent orientation for a hex mesh assembled from pieces (sweep/orient_hexes.h).
#include <gtest/gtest.h>

#include <random>

#include "mesh/error.h"
#include "quality/hex_test_meshes.h"
#include "quality/scaled_jacobian.h"
#include "sweep/orient_hexes.h"

namespace hexsweep {
namespace {

HexMesh grid(int n) { return test::structured_box(n, n, n); }

void flip(HexMesh& m, int h) {
  const Eigen::Matrix<int, 1, 4> low = m.H.row(h).leftCols(4);
  m.H.row(h).leftCols(4) = m.H.row(h).rightCols(4);
  m.H.row(h).rightCols(4) = low;
}

TEST(OrientHexes, RandomlyFlippedHexesComeBackPositive) {
  HexMesh m = grid(4);
  std::mt19937 rng(7);
  int flipped = 0;
  for (int h = 0; h < m.H.rows(); ++h)
    if (rng() % 3 == 0) flip(m, h), ++flipped;
  ASSERT_GT(flipped, 0);
  EXPECT_EQ(orient_hexes(m), flipped);
  EXPECT_GT(scaled_jacobians(m).minCoeff(), 0.9);
}

TEST(OrientHexes, AllFlippedTurnsTheWholeComponent) {
  HexMesh m = grid(3);
  for (int h = 0; h < m.H.rows(); ++h) flip(m, h);
  EXPECT_EQ(orient_hexes(m), int(m.H.rows()));
  EXPECT_GT(scaled_jacobians(m).minCoeff(), 0.9);
}

TEST(OrientHexes, AFaceSharedByThreeHexesIsRefused) {
  HexMesh m = grid(2);
  HexMesh bad = m;
  bad.H.conservativeResize(m.H.rows() + 1, 8);
  bad.H.row(m.H.rows()) = m.H.row(0);  // a duplicate hex: its faces are shared three times
  EXPECT_THROW(orient_hexes(bad), InternalError);
}

}  // namespace
}  // namespace hexsweep
