#include "spline/fit_system.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <string>

#include "mesh/error.h"

namespace hexsweep {
namespace {

// Slots of every row, in slot order (= patch order, then local index order:
// the order in which the triplet construction emitted their rows).
struct RowSlots {
  std::vector<std::int64_t> start;
  std::vector<int> slot;
};

RowSlots row_slots(const std::vector<int>& unknown, int rows) {
  RowSlots rs;
  rs.start.assign(size_t(rows) + 1, 0);
  for (int u : unknown)
    if (u >= 0) ++rs.start[size_t(u) + 1];
  for (size_t r = 0; r < size_t(rows); ++r) rs.start[r + 1] += rs.start[r];
  rs.slot.resize(size_t(rs.start.back()));
  std::vector<std::int64_t> at(rs.start.begin(), rs.start.end() - 1);
  for (size_t s = 0; s < unknown.size(); ++s)
    if (unknown[s] >= 0) rs.slot[size_t(at[size_t(unknown[s])]++)] = int(s);
  return rs;
}

// Calls f(row local index triple, column slot) for every stencil neighbour of `slot`.
template <class F>
void for_each_neighbour(const std::vector<PatchStencil>& patches, const std::vector<int>& offset, int slot,
                        F&& f) {
  const size_t b = size_t(std::upper_bound(offset.begin(), offset.end(), slot) - offset.begin() - 1);
  const PatchStencil& P = patches[b];
  const int l = slot - offset[b];
  const int i = l % P.n[0], j = (l / P.n[0]) % P.n[1], k = l / (P.n[0] * P.n[1]);
  for (int kk = std::max(0, k - P.half[2]); kk <= std::min(P.n[2] - 1, k + P.half[2]); ++kk)
    for (int jj = std::max(0, j - P.half[1]); jj <= std::min(P.n[1] - 1, j + P.half[1]); ++jj)
      for (int ii = std::max(0, i - P.half[0]); ii <= std::min(P.n[0] - 1, i + P.half[0]); ++ii)
        f(P, std::array<int, 6>{{i, j, k, ii, jj, kk}}, offset[b] + P.index(ii, jj, kk));
}

// One contribution to an entry of a row: the lower-half triplet (row slot,
// column slot) it came from orders the sum.
struct Contribution {
  int col, slot_row, slot_col;
  double value;
  bool operator<(const Contribution& o) const {
    if (col != o.col) return col < o.col;
    if (slot_row != o.slot_row) return slot_row < o.slot_row;
    return slot_col < o.slot_col;
  }
};

}  // namespace

Eigen::VectorXd SymmetricRows::diagonal() const {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(rows());
  for (Eigen::Index r = 0; r < rows(); ++r)
    for_each(r, [&](int c, double v) {
      if (c == r) d[r] = v;
    });
  return d;
}

Eigen::SparseMatrix<double> SymmetricRows::lower() const {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(size_t(entries() / 2 + rows()));
  for (Eigen::Index r = 0; r < rows(); ++r)
    for_each(r, [&](int c, double v) {
      if (c <= r) t.emplace_back(int(r), c, v);
    });
  Eigen::SparseMatrix<double> L(rows(), rows());
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

namespace {

// Calls f(contribution) for every non-zero lower-half triplet that adds to an
// entry of row r (the mirrored ones for columns above the diagonal).
template <class F>
void for_each_contribution(const std::vector<PatchStencil>& patches, const std::vector<int>& offset,
                           const std::vector<int>& unknown, const RowSlots& rs, int r, F&& f) {
  for (std::int64_t q = rs.start[size_t(r)]; q < rs.start[size_t(r) + 1]; ++q) {
    const int s = rs.slot[size_t(q)];
    for_each_neighbour(patches, offset, s, [&](const PatchStencil& P, const std::array<int, 6>& c, int sc) {
      const int gc = unknown[size_t(sc)];
      if (gc < 0) return;
      // Lower half: the triplet (r, gc) of local row s; upper half: the
      // mirror of the triplet (gc, r), whose local row is the neighbour.
      const bool lower = gc <= r;
      const double v =
          lower ? P.entry(c[0], c[1], c[2], c[3], c[4], c[5]) : P.entry(c[3], c[4], c[5], c[0], c[1], c[2]);
      if (v != 0.0) f(lower ? Contribution{gc, s, sc, v} : Contribution{gc, sc, s, v});
    });
  }
}

// Appends the runs of an ascending column list.
template <class Out>
void column_runs(const int* col, size_t n, Out&& out) {
  constexpr int max_len = 1 << SymmetricRows::kRunBits;
  for (size_t q = 0; q < n;) {
    size_t e = q + 1;
    while (e < n && col[e] == col[e - 1] + 1 && int(e - q) < max_len) ++e;
    out((std::uint32_t(col[q]) << SymmetricRows::kRunBits) | std::uint32_t(e - q - 1));
    q = e;
  }
}

}  // namespace

SymmetricRows assemble_normal_matrix(const std::vector<PatchStencil>& patches, const std::vector<int>& offset,
                                     const std::vector<int>& unknown, int rows) {
  if (rows >= (1 << (32 - SymmetricRows::kRunBits)))
    throw InternalError("fit: " + std::to_string(rows) + " unknowns exceed the matrix format's 2^28");
  const RowSlots rs = row_slots(unknown, rows);
  SymmetricRows K;
  K.start.assign(size_t(rows) + 1, 0);
  K.run_start.assign(size_t(rows) + 1, 0);
  const tbb::blocked_range<int> all(0, rows, 256);

  // Pass 1: each row's distinct columns (non-zero contributions) and their runs.
  tbb::enumerable_thread_specific<std::vector<int>> columns;
  tbb::parallel_for(all, [&](const tbb::blocked_range<int>& range) {
    std::vector<int>& cols = columns.local();
    for (int r = range.begin(); r < range.end(); ++r) {
      cols.clear();
      for_each_contribution(patches, offset, unknown, rs, r,
                            [&](const Contribution& c) { cols.push_back(c.col); });
      std::sort(cols.begin(), cols.end());
      cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
      std::int64_t nruns = 0;
      column_runs(cols.data(), cols.size(), [&](std::uint32_t) { ++nruns; });
      K.start[size_t(r) + 1] = std::int64_t(cols.size());
      K.run_start[size_t(r) + 1] = nruns;
    }
  });
  columns.clear();
  for (size_t r = 0; r < size_t(rows); ++r) {
    K.start[r + 1] += K.start[r];
    K.run_start[r + 1] += K.run_start[r];
  }
  K.val.resize(size_t(K.start.back()));
  K.runs.resize(size_t(K.run_start.back()));

  // Pass 2: the contributions of each column summed in triplet order (as
  // setFromTriplets sums duplicates: the first value, then + each next one).
  struct Work {
    std::vector<Contribution> buf;
    std::vector<int> cols;
  };
  tbb::enumerable_thread_specific<Work> work;
  tbb::parallel_for(all, [&](const tbb::blocked_range<int>& range) {
    Work& w = work.local();
    for (int r = range.begin(); r < range.end(); ++r) {
      w.buf.clear();
      w.cols.clear();
      for_each_contribution(patches, offset, unknown, rs, r,
                            [&](const Contribution& c) { w.buf.push_back(c); });
      std::sort(w.buf.begin(), w.buf.end());
      std::int64_t at = K.start[size_t(r)] - 1;
      for (size_t q = 0; q < w.buf.size(); ++q) {
        if (q == 0 || w.buf[q].col != w.buf[q - 1].col) {
          K.val[size_t(++at)] = w.buf[q].value;
          w.cols.push_back(w.buf[q].col);
        } else {
          K.val[size_t(at)] += w.buf[q].value;
        }
      }
      std::int64_t q = K.run_start[size_t(r)];
      column_runs(w.cols.data(), w.cols.size(), [&](std::uint32_t run) { K.runs[size_t(q++)] = run; });
    }
  });
  return K;
}

ConjugateGradientResult conjugate_gradient_3(const SymmetricRows& K, const Eigen::MatrixX3d& F,
                                             Eigen::MatrixX3d& X, double tol, int max_iter,
                                             const Deadline& deadline) {
  const Eigen::Index n = K.rows();
  const Eigen::VectorXd dinv = K.diagonal().cwiseInverse();
  auto matvec = [&](const Eigen::MatrixX3d& P, Eigen::MatrixX3d& Q) {
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 2048),
                      [&](const tbb::blocked_range<Eigen::Index>& r) {
                        for (Eigen::Index i = r.begin(); i < r.end(); ++i) {
                          // Same products and order as summing over the row's entries one by one.
                          Eigen::RowVector3d acc = Eigen::RowVector3d::Zero();
                          const double* v = K.val.data() + K.start[size_t(i)];
                          for (std::int64_t q = K.run_start[size_t(i)]; q < K.run_start[size_t(i) + 1]; ++q) {
                            const std::uint32_t run = K.runs[size_t(q)];
                            const Eigen::Index c0 = Eigen::Index(run >> SymmetricRows::kRunBits);
                            const int len = int(run & ((1u << SymmetricRows::kRunBits) - 1)) + 1;
                            for (int t = 0; t < len; ++t) acc += *v++ * P.row(c0 + t);
                          }
                          Q.row(i) = acc;
                        }
                      });
  };
  X = dinv.asDiagonal() * F;  // Jacobi initial guess
  Eigen::MatrixX3d R(n, 3), Z(n, 3), P(n, 3), Q(n, 3);
  matvec(X, Q);
  R = F - Q;
  Z = dinv.asDiagonal() * R;
  P = Z;
  Eigen::Array3d rz = (R.array() * Z.array()).colwise().sum().transpose();
  const Eigen::Array3d fn = F.colwise().norm().transpose().array().max(1e-300);
  ConjugateGradientResult result;
  int& it = result.iterations;
  for (;; ++it) {
    const Eigen::Array3d rn = R.colwise().norm().transpose().array();
    if ((rn <= tol * fn).all()) {
      result.converged = true;
      break;
    }
    if (it >= max_iter || deadline.expired()) break;
    matvec(P, Q);
    const Eigen::Array3d pq = (P.array() * Q.array()).colwise().sum().transpose();
    Eigen::Array3d alpha;
    for (int c = 0; c < 3; ++c) alpha[c] = (rn[c] <= tol * fn[c] || pq[c] == 0) ? 0.0 : rz[c] / pq[c];
    X += P * alpha.matrix().asDiagonal();
    R -= Q * alpha.matrix().asDiagonal();
    Z = dinv.asDiagonal() * R;
    const Eigen::Array3d rz_new = (R.array() * Z.array()).colwise().sum().transpose();
    Eigen::Array3d beta;
    for (int c = 0; c < 3; ++c) beta[c] = rz[c] == 0 ? 0.0 : rz_new[c] / rz[c];
    P = Z + P * beta.matrix().asDiagonal();
    rz = rz_new;
  }
  return result;
}

}  // namespace hexsweep
