// One consistent orientation for a hex mesh assembled from pieces (sweep/orient_hexes.h).
#include <gtest/gtest.h>

#include <random>

#include "mesh/error.h"
#include "quality/scaled_jacobian.h"
#include "sweep/orient_hexes.h"

namespace hexsweep {
namespace {

HexMesh grid(int n) {
  HexMesh m;
  const int p = n + 1;
  m.V.resize(p * p * p, 3);
  auto id = [&](int i, int j, int k) { return i + p * (j + p * k); };
  for (int k = 0; k < p; ++k)
    for (int j = 0; j < p; ++j)
      for (int i = 0; i < p; ++i) m.V.row(id(i, j, k)) << i, j + 0.1 * i, k;
  m.H.resize(n * n * n, 8);
  int h = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.H.row(h++) << id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
            id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1);
  return m;
}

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
