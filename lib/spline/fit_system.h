#pragma once
// The normal matrix of the multipatch least-squares fit (fit_multipatch.h),
// assembled row by row straight into compressed rows, and the solver that uses it.
//
// Each patch's matrix is a sum of Kronecker products of small 1D matrices
// (PatchStencil); control-point slots of all patches map to shared unknowns
// (`unknown`, -1 or below: fixed, no equation). The global matrix is the sum
// of the patches' matrices. Building it from one triplet list for all patches
// held the triplets (16 bytes per lower-half entry), Eigen's transposed
// temporary and the matrix at once; here each row is gathered from the
// stencils of the slots that map to it, so the only large allocation is the
// matrix itself (both halves, as the CG products need).
//
// Exactness: entry values and their summation order are those of
// Eigen::SparseMatrix::setFromTriplets over the lower-half triplets emitted
// patch by patch (rows in local index order, stencil in local index order),
// mirrored into the full matrix with selfadjointView, so every value, the
// pattern and every CG product are bit-identical to that construction
// (tests/spline/test_fit_system.cpp builds both and compares).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/deadline.h"

namespace hexsweep {

// One patch's matrix: sum_t coef_t (A_t0 (x) A_t1 (x) A_t2) over control
// indices (i, j, k), local index i + n0 (j + n1 k); entries outside the box of
// half-widths `half` around the diagonal are zero.
struct PatchStencil {
  struct Term {
    double coef;
    std::array<int, 3> factor;  // indices into `matrices`, per direction
  };
  std::array<int, 3> n{{0, 0, 0}};
  std::array<int, 3> half{{0, 0, 0}};
  std::vector<Eigen::MatrixXd> matrices;
  std::vector<Term> terms;

  int index(int i, int j, int k) const { return i + n[0] * (j + n[1] * k); }
  // Entry (row (i, j, k), column (ii, jj, kk)): the terms summed in order.
  double entry(int i, int j, int k, int ii, int jj, int kk) const {
    double v = 0;
    for (const Term& t : terms)
      v += t.coef * matrices[size_t(t.factor[0])](i, ii) * matrices[size_t(t.factor[1])](j, jj) *
           matrices[size_t(t.factor[2])](k, kk);
    return v;
  }
};

// Full symmetric matrix in compressed rows, columns ascending in each row.
// Columns are stored as runs of consecutive indices (a stencil row of a patch
// maps to consecutive unknowns), 4 bytes per run of up to 16 columns instead
// of 4 bytes per entry: about 8.6 bytes per entry with the value.
struct SymmetricRows {
  static constexpr int kRunBits = 4;    // run length - 1 in the low bits of a run word
  std::vector<std::int64_t> start;      // rows + 1 offsets into val
  std::vector<std::int64_t> run_start;  // rows + 1 offsets into runs
  std::vector<std::uint32_t> runs;      // (first column << kRunBits) | (length - 1)
  std::vector<double> val;

  Eigen::Index rows() const { return start.empty() ? 0 : Eigen::Index(start.size() - 1); }
  std::int64_t entries() const { return std::int64_t(val.size()); }
  // f(column, value) for the entries of row r, columns ascending.
  template <class F>
  void for_each(Eigen::Index r, F&& f) const {
    std::int64_t k = start[size_t(r)];
    for (std::int64_t q = run_start[size_t(r)]; q < run_start[size_t(r) + 1]; ++q) {
      const int c0 = int(runs[size_t(q)] >> kRunBits),
                len = int(runs[size_t(q)] & ((1u << kRunBits) - 1)) + 1;
      for (int t = 0; t < len; ++t, ++k) f(c0 + t, val[size_t(k)]);
    }
  }
  Eigen::VectorXd diagonal() const;
  // The lower half as an Eigen matrix (for the direct solver of small systems).
  Eigen::SparseMatrix<double> lower() const;
};

// patches[b] with slots offset[b] .. offset[b + 1] - 1 (offset.size() ==
// patches.size() + 1); unknown[slot] >= 0 is the slot's row, < 0 fixed.
// Entries that sum exactly zero in every patch are not stored (as the
// triplet construction skipped zero values). Throws InternalError beyond
// 2^28 unknowns (the run encoding's column range).
SymmetricRows assemble_normal_matrix(const std::vector<PatchStencil>& patches, const std::vector<int>& offset,
                                     const std::vector<int>& unknown, int rows);

// Jacobi-preconditioned conjugate gradients for the three right-hand sides at
// once (the columns are independent CG runs sharing the matrix products),
// products parallel over rows. Stops when every column's residual is below
// tol * |F column| (converged), after max_iter iterations, or when `deadline`
// expires (checked before every iteration; X is then the last iterate).
struct ConjugateGradientResult {
  int iterations = 0;
  bool converged = false;
};
ConjugateGradientResult conjugate_gradient_3(const SymmetricRows& K, const Eigen::MatrixX3d& F,
                                             Eigen::MatrixX3d& X, double tol, int max_iter,
                                             const Deadline& deadline = {});

}  // namespace hexsweep
