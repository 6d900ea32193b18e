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
Eigen::VectorXd solve_with(Solver& s, const Eigen::VectorXd& b) {
  Eigen::VectorXd x = s.solve(b);
  if (s.info() != Eigen::Success) throw InternalError("harmonic solve: back substitution failed");
  return x;
}

template <class Solver>
Eigen::VectorXd factor_and_solve(Solver& s, const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b) {
  s.compute(A);
  if (s.info() != Eigen::Success) throw InternalError("harmonic solve: factorisation failed");
  return solve_with(s, b);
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

struct HarmonicCache::Impl {
  bool has_stiffness = false;
  Eigen::SparseMatrix<double> K;
  int edges = 0, negative_weights = 0;
  // The last factorised system.
  std::vector<char> fixed;
  SparseSolver solver = SparseSolver::cholmod_supernodal;
  std::vector<int> free_index;
  int nf = 0;
  Eigen::SparseMatrix<double> A;
  std::unique_ptr<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>> cholmod;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> ldlt;
};

HarmonicCache::HarmonicCache() : impl(std::make_unique<Impl>()) {}
HarmonicCache::~HarmonicCache() = default;

SweepField solve_harmonic(const TetMesh& tet, const std::vector<int>& min_vertices,
                          const std::vector<int>& max_vertices, SparseSolver solver, HarmonicCache* cache) {
  HarmonicCache local;
  HarmonicCache::Impl& c = *(cache ? cache : &local)->impl;
  SweepField f;
  const auto t0 = std::chrono::steady_clock::now();
  const int n = int(tet.V.rows());
  if (!c.has_stiffness || c.K.rows() != n) {
    c.K = tet_stiffness(tet);
    c.edges = c.negative_weights = 0;
    for (int col = 0; col < c.K.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(c.K, col); it; ++it)
        if (it.row() < it.col()) {
          ++c.edges;
          if (it.value() > 0) ++c.negative_weights;
        }
    c.has_stiffness = true;
    c.cholmod.reset();
    c.ldlt.reset();
  }
  const Eigen::SparseMatrix<double>& K = c.K;
  f.edges = c.edges;
  f.negative_weights = c.negative_weights;

  // Dirichlet values; free vertices are those in some tet and not constrained.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  std::vector<char> fixed(size_t(n), 0);
  for (int v : min_vertices) fixed[size_t(v)] = 1, u(v) = 0;
  for (int v : max_vertices) fixed[size_t(v)] = 1, u(v) = 1;
  const bool reuse = fixed == c.fixed && solver == c.solver &&
                     (solver == SparseSolver::cholmod_supernodal ? bool(c.cholmod) : bool(c.ldlt));
  if (!reuse) {
    c.cholmod.reset();
    c.ldlt.reset();
    c.fixed.clear();  // set once the factorisation succeeded
    c.solver = solver;
    c.free_index.assign(size_t(n), -1);
    c.nf = 0;
    for (int col = 0; col < K.outerSize(); ++col)
      if (!fixed[size_t(col)] && K.col(col).nonZeros() > 0) c.free_index[size_t(col)] = c.nf++;
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(size_t(K.nonZeros()));
    for (int col = 0; col < K.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
        const int i = c.free_index[size_t(it.row())], j = c.free_index[size_t(it.col())];
        if (i >= 0 && j >= 0) trip.emplace_back(i, j, it.value());
      }
    c.A = Eigen::SparseMatrix<double>(c.nf, c.nf);
    c.A.setFromTriplets(trip.begin(), trip.end());
  }
  const std::vector<int>& free_index = c.free_index;
  const int nf = c.nf;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nf);
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int i = free_index[size_t(it.row())];
      if (i >= 0 && fixed[size_t(it.col())]) b(i) -= it.value() * u(it.col());
    }
  f.assembly_seconds = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  Eigen::VectorXd x;
  if (nf > 0) {
    if (solver == SparseSolver::cholmod_supernodal) {
      if (!reuse) {
        c.cholmod = std::make_unique<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>>();
        x = factor_and_solve(*c.cholmod, c.A, b);
      } else {
        x = solve_with(*c.cholmod, b);
      }
      f.solver = "cholmod-supernodal-llt";
    } else {
      if (!reuse) {
        c.ldlt = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
        x = factor_and_solve(*c.ldlt, c.A, b);
      } else {
        x = solve_with(*c.ldlt, b);
      }
      f.solver = "eigen-simplicial-ldlt";
    }
    const double bn = b.norm();
    f.residual = (c.A * x - b).norm() / (bn > 0 ? bn : 1.0);
  }
  if (!reuse) c.fixed = fixed;
  if (cache) ++(reuse ? cache->reused : cache->factorisations);
  f.solve_seconds = seconds_since(t1);
  for (int v = 0; v < n; ++v)
    if (free_index[size_t(v)] >= 0) u(v) = x(free_index[size_t(v)]);
  f.u = u;
  f.max_principle_violation = std::max({0.0, -u.minCoeff(), u.maxCoeff() - 1.0});
  return f;
}

}  // namespace hexsweep
