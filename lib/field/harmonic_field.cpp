#include "field/harmonic_field.h"

#include <Eigen/CholmodSupport>
#include <algorithm>
#include <cmath>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <chrono>

#include "mesh/error.h"

namespace hexsweep {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Solver>
Eigen::VectorXd factor_and_solve(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b) {
  Solver s;
  s.compute(A);
  if (s.info() != Eigen::Success) throw InternalError("harmonic solve: factorisation failed");
  Eigen::VectorXd x = s.solve(b);
  if (s.info() != Eigen::Success) throw InternalError("harmonic solve: back substitution failed");
  return x;
}
}  // namespace

Eigen::SparseMatrix<double> tet_stiffness(const TetMesh& tet) {
  const int n = int(tet.V.rows());
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(size_t(tet.T.rows()) * 16);
  // TetGen keeps its input vertices fixed, so where two adjacent input triangles
  // are nearly coplanar across a slightly concave edge it may leave a boundary
  // sliver spanning both: positive but ~1e-16 of a normal tet's volume. Its
  // stiffness (~ area^2 / volume) would swamp the system and make the Cholesky
  // factorisation fail in floating point, while the element carries no volume;
  // such numerically flat tets are left out (the remaining tets still connect
  // every vertex: each lies in many tets).
  double mean_volume = 0;
  for (int t = 0; t < tet.T.rows(); ++t)
    mean_volume += std::abs(tet_volume(tet.V.row(tet.T(t, 0)), tet.V.row(tet.T(t, 1)), tet.V.row(tet.T(t, 2)),
                                       tet.V.row(tet.T(t, 3))));
  mean_volume /= std::max<Eigen::Index>(1, tet.T.rows());
  const double flat_volume = 1e-10 * mean_volume;
  for (int t = 0; t < tet.T.rows(); ++t) {
    Eigen::Matrix3d E;  // rows: x1-x0, x2-x0, x3-x0
    const Vec3 x0 = tet.V.row(tet.T(t, 0));
    for (int k = 0; k < 3; ++k) E.row(k) = tet.V.row(tet.T(t, k + 1)) - x0.transpose();
    const double vol = E.determinant() / 6.0;
    if (!(vol > flat_volume)) continue;
    // Gradients of the barycentric functions 1..3 are the columns of E^{-1}; phi_0 = 1 - sum.
    const Eigen::Matrix3d G = E.inverse();
    Eigen::Matrix<double, 3, 4> grad;
    grad.rightCols<3>() = G;
    grad.col(0) = -G.rowwise().sum();
    const Eigen::Matrix4d Ke = vol * grad.transpose() * grad;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) trip.emplace_back(tet.T(t, i), tet.T(t, j), Ke(i, j));
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(trip.begin(), trip.end());
  return K;
}

SweepField solve_harmonic(const TetMesh& tet, const std::vector<int>& min_vertices,
                          const std::vector<int>& max_vertices, SparseSolver solver) {
  SweepField f;
  const auto t0 = std::chrono::steady_clock::now();
  const int n = int(tet.V.rows());
  Eigen::SparseMatrix<double> K = tet_stiffness(tet);
  for (int c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (it.row() < it.col()) {
        ++f.edges;
        if (it.value() > 0) ++f.negative_weights;
      }

  // Dirichlet values; free vertices are those in some tet and not constrained.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  std::vector<int> fixed(n, 0);
  for (int v : min_vertices) fixed[v] = 1, u(v) = 0;
  for (int v : max_vertices) fixed[v] = 1, u(v) = 1;
  std::vector<int> free_index(n, -1);
  int nf = 0;
  for (int c = 0; c < K.outerSize(); ++c)
    if (!fixed[c] && K.col(c).nonZeros() > 0) free_index[c] = nf++;

  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(K.nonZeros());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nf);
  for (int c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it) {
      const int i = free_index[it.row()];
      if (i < 0) continue;
      const int j = free_index[it.col()];
      if (j >= 0) trip.emplace_back(i, j, it.value());
      else if (fixed[it.col()]) b(i) -= it.value() * u(it.col());
    }
  Eigen::SparseMatrix<double> A(nf, nf);
  A.setFromTriplets(trip.begin(), trip.end());
  f.assembly_seconds = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  Eigen::VectorXd x;
  if (nf > 0) {
    if (solver == SparseSolver::cholmod_supernodal) {
      x = factor_and_solve<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>>(A, b);
      f.solver = "cholmod-supernodal-llt";
    } else {
      x = factor_and_solve<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>(A, b);
      f.solver = "eigen-simplicial-ldlt";
    }
    const double bn = b.norm();
    f.residual = (A * x - b).norm() / (bn > 0 ? bn : 1.0);
  }
  f.solve_seconds = seconds_since(t1);
  for (int v = 0; v < n; ++v)
    if (free_index[v] >= 0) u(v) = x(free_index[v]);
  f.u = u;
  f.max_principle_violation = std::max({0.0, -u.minCoeff(), u.maxCoeff() - 1.0});
  return f;
}

}  // namespace hexsweep
