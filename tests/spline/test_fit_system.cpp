// The fit's normal matrix assembled row by row (fit_system.h) against the
// construction it replaced: lower-half triplets emitted patch by patch,
// Eigen's setFromTriplets and selfadjointView. Pattern and every value must
// be bit-identical (the fit's patches are byte-identical to the previous
// build's only then), including shared slots, slots shared within one patch,
// fixed slots and exactly-zero entries; CG solves the system.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cstring>
#include <random>

#include "spline/fit_system.h"

using namespace hexsweep;

namespace {

struct Problem {
  std::vector<PatchStencil> patches;
  std::vector<int> offset, unknown;
  int rows = 0;
};

// A random symmetric-positive 1D factor with band `half`, some entries exactly zero.
Eigen::MatrixXd factor(int n, int half, std::mt19937& rng, bool zeros) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - half); j < std::min(n, i + half + 1); ++j) A(i, j) = u(rng);
  A = A * A.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  // Gram matrices are symmetric only up to rounding: so are these (which
  // half a value is taken from shows).
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) A(i, j) *= 1 + 4e-16 * (i + 1);
  if (zeros)
    for (int i = 0; i + 3 < n; i += 2) A(i, i + 3) = A(i + 3, i) = 0;
  return A;
}

Problem make_problem(unsigned seed, bool fixed) {
  std::mt19937 rng(seed);
  Problem p;
  const std::array<int, 3> dims[3] = {{{6, 5, 7}}, {{4, 5, 7}}, {{6, 3, 5}}};
  p.offset = {0};
  for (const auto& n : dims) {
    PatchStencil s;
    s.n = n;
    s.half = {3, 2, 3};
    for (int d = 0; d < 3; ++d) {
      s.matrices.push_back(factor(n[size_t(d)], 3, rng, d != 1));
      s.matrices.push_back(Eigen::MatrixXd::Identity(n[size_t(d)], n[size_t(d)]));
    }
    s.terms = {{1.0, {0, 2, 4}}, {0.25, {1, 2, 5}}, {1e-3, {0, 3, 4}}};
    p.offset.push_back(p.offset.back() + n[0] * n[1] * n[2]);
    p.patches.push_back(s);
  }
  // Slot classes: patch 1's i = 0 face is patch 0's i = max face; patch 2's
  // k = 0 face is glued to its own k = max face (a block touching itself);
  // a few slots share one unknown across all three patches.
  const int nslots = p.offset.back();
  std::vector<int> root(static_cast<size_t>(nslots));
  for (int s = 0; s < nslots; ++s) root[size_t(s)] = s;
  auto slot = [&](int b, int i, int j, int k) {
    return p.offset[size_t(b)] + p.patches[size_t(b)].index(i, j, k);
  };
  for (int k = 0; k < 7; ++k)
    for (int j = 0; j < 5; ++j) root[size_t(slot(1, 0, j, k))] = slot(0, 5, j, k);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 6; ++i) root[size_t(slot(2, i, j, 4))] = slot(2, i, j, 0);
  root[size_t(slot(2, 0, 0, 2))] = slot(0, 5, 0, 0);
  root[size_t(slot(2, 5, 2, 2))] = slot(0, 5, 0, 0);
  std::vector<int> id(static_cast<size_t>(nslots), -1);
  for (int s = 0; s < nslots; ++s)
    if (root[size_t(s)] == s) id[size_t(s)] = (fixed && s % 17 == 3) ? -1 : p.rows++;
  p.unknown.resize(size_t(nslots));
  for (int s = 0; s < nslots; ++s) p.unknown[size_t(s)] = id[size_t(root[size_t(s)])];
  return p;
}

// The previous construction (fit_multipatch.cpp before the row assembly).
Eigen::SparseMatrix<double, Eigen::RowMajor> reference(const Problem& p) {
  std::vector<Eigen::Triplet<double>> t;
  for (size_t b = 0; b < p.patches.size(); ++b) {
    const PatchStencil& P = p.patches[b];
    for (int k = 0; k < P.n[2]; ++k)
      for (int j = 0; j < P.n[1]; ++j)
        for (int i = 0; i < P.n[0]; ++i) {
          const int gr = p.unknown[size_t(p.offset[b] + P.index(i, j, k))];
          if (gr < 0) continue;
          for (int kk = std::max(0, k - P.half[2]); kk <= std::min(P.n[2] - 1, k + P.half[2]); ++kk)
            for (int jj = std::max(0, j - P.half[1]); jj <= std::min(P.n[1] - 1, j + P.half[1]); ++jj)
              for (int ii = std::max(0, i - P.half[0]); ii <= std::min(P.n[0] - 1, i + P.half[0]); ++ii) {
                const double v = P.entry(i, j, k, ii, jj, kk);
                if (v == 0.0) continue;
                const int gc = p.unknown[size_t(p.offset[b] + P.index(ii, jj, kk))];
                if (gc >= 0 && gr >= gc) t.emplace_back(gr, gc, v);
              }
        }
  }
  Eigen::SparseMatrix<double> K(p.rows, p.rows);
  K.setFromTriplets(t.begin(), t.end());
  return K.selfadjointView<Eigen::Lower>();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const SymmetricRows& K, const Eigen::SparseMatrix<double, Eigen::RowMajor>& R) {
  ASSERT_EQ(K.rows(), R.rows());
  ASSERT_EQ(K.entries(), R.nonZeros());
  int mismatches = 0;
  for (Eigen::Index r = 0; r < R.rows(); ++r) {
    std::vector<std::pair<int, double>> row;
    K.for_each(r, [&](int c, double v) { row.emplace_back(c, v); });
    size_t q = 0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(R, r); it; ++it, ++q) {
      ASSERT_LT(q, row.size());
      if (row[q].first != it.col() || !same_bits(row[q].second, it.value())) ++mismatches;
    }
    EXPECT_EQ(q, row.size());
  }
  EXPECT_EQ(mismatches, 0);
}

}  // namespace

TEST(FitSystem, RowAssemblyIsBitIdenticalToTriplets) {
  for (unsigned seed : {1u, 2u, 3u})
    for (bool fixed : {false, true}) {
      const Problem p = make_problem(seed, fixed);
      const SymmetricRows K = assemble_normal_matrix(p.patches, p.offset, p.unknown, p.rows);
      const auto R = reference(p);
      expect_identical(K, R);
      // The lower half handed to the direct solver is the triplet matrix itself.
      const Eigen::SparseMatrix<double> L = K.lower();
      const Eigen::SparseMatrix<double> RL = Eigen::SparseMatrix<double>(R).triangularView<Eigen::Lower>();
      ASSERT_EQ(L.nonZeros(), RL.nonZeros());
      for (Eigen::Index k = 0; k < L.nonZeros(); ++k) {
        EXPECT_EQ(L.innerIndexPtr()[k], RL.innerIndexPtr()[k]);
        EXPECT_TRUE(same_bits(L.valuePtr()[k], RL.valuePtr()[k]));
      }
    }
}

TEST(FitSystem, ZeroEntriesAreLeftOut) {
  const Problem p = make_problem(5, false);
  const SymmetricRows K = assemble_normal_matrix(p.patches, p.offset, p.unknown, p.rows);
  int64_t zeros_stored = 0;
  for (Eigen::Index r = 0; r < K.rows(); ++r) K.for_each(r, [&](int, double v) { zeros_stored += v == 0.0; });
  EXPECT_EQ(zeros_stored, 0);
  // The factors have zeros at offset 3 in two directions: fewer entries than the full stencil.
  int64_t full = 0;
  for (size_t b = 0; b < p.patches.size(); ++b) {
    const PatchStencil& P = p.patches[b];
    for (int k = 0; k < P.n[2]; ++k)
      for (int j = 0; j < P.n[1]; ++j)
        for (int i = 0; i < P.n[0]; ++i)
          full += int64_t(std::min(P.n[0] - 1, i + 3) - std::max(0, i - 3) + 1) *
                  (std::min(P.n[1] - 1, j + 2) - std::max(0, j - 2) + 1) *
                  (std::min(P.n[2] - 1, k + 3) - std::max(0, k - 3) + 1);
  }
  EXPECT_LT(K.entries(), full);
}

TEST(FitSystem, ConjugateGradientsSolveTheSystem) {
  const Problem p = make_problem(7, true);
  const SymmetricRows K = assemble_normal_matrix(p.patches, p.offset, p.unknown, p.rows);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixX3d F(p.rows, 3);
  for (Eigen::Index i = 0; i < F.size(); ++i) F.data()[i] = u(rng);
  Eigen::MatrixX3d X;
  const ConjugateGradientResult cg = conjugate_gradient_3(K, F, X, 1e-12, 4000);
  EXPECT_GT(cg.iterations, 0);
  EXPECT_TRUE(cg.converged);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt(K.lower());
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::MatrixX3d D = ldlt.solve(F);
  EXPECT_LT((X - D).norm(), 1e-9 * D.norm());
}

TEST(FitSystem, ConjugateGradientsStopAtAnExpiredDeadline) {
  const Problem p = make_problem(7, true);
  const SymmetricRows K = assemble_normal_matrix(p.patches, p.offset, p.unknown, p.rows);
  Eigen::MatrixX3d F = Eigen::MatrixX3d::Ones(p.rows, 3);
  Eigen::MatrixX3d X;
  // A deadline of 1 ns has expired by the first iteration: the Jacobi guess
  // comes back, not converged, and the same system converges without it.
  const Deadline gone = Deadline::in_seconds(1e-9);
  while (!gone.expired()) {
  }
  const ConjugateGradientResult stopped = conjugate_gradient_3(K, F, X, 1e-12, 4000, gone);
  EXPECT_EQ(stopped.iterations, 0);
  EXPECT_FALSE(stopped.converged);
  EXPECT_TRUE(conjugate_gradient_3(K, F, X, 1e-12, 4000).converged);
}
