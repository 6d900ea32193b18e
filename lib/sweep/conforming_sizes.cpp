#include "sweep/conforming_sizes.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/error.h"
#include "mesh/union_find.h"

namespace hexsweep {
std::vector<std::array<int, 2>> solve_conforming_sizes(const std::vector<SizeTarget>& targets,
                                                       const std::vector<SizeJunction>& junctions) {
  const int nb = int(targets.size());
  // Variable 2b + a: size a (0 = n_u, 1 = n_v) of branch b in its own numbering.
  const int nvar = 2 * nb;
  auto var = [&](int b, bool turned, int axis) { return 2 * b + (turned ? 1 - axis : axis); };
  UnionFind uf(nvar);
  for (const SizeJunction& j : junctions) {
    if (j.whole < 0 || j.whole >= nb || j.parts.empty() || j.part_turned.size() != j.parts.size())
      throw InternalError("solve_conforming_sizes: malformed junction");
    const int v = var(j.whole, j.whole_turned, 1);
    for (size_t p = 0; p < j.parts.size(); ++p) uf.unite(var(j.parts[p], j.part_turned[p], 1), v);
  }
  // Classes of equal sizes.
  std::vector<int> cls(size_t(nvar), -1);
  int nc = 0;
  for (int x = 0; x < nvar; ++x)
    if (uf.find(x) == x) cls[size_t(x)] = nc++;
  for (int x = 0; x < nvar; ++x) cls[size_t(x)] = cls[size_t(uf.find(x))];
  Eigen::VectorXd w = Eigen::VectorXd::Zero(nc), wt = Eigen::VectorXd::Zero(nc);
  for (int b = 0; b < nb; ++b)
    for (int a = 0; a < 2; ++a) {
      const double t = a == 0 ? targets[size_t(b)].u : targets[size_t(b)].v;
      const double wb = std::max(1e-6, targets[size_t(b)].weight);
      w[cls[size_t(2 * b + a)]] += wb;
      wt[cls[size_t(2 * b + a)]] += wb * t;
    }
  const Eigen::VectorXd target = wt.cwiseQuotient(w);

  // Sum constraints over classes: row r . x = b_r (the bridge columns).
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  for (const SizeJunction& j : junctions) {
    if (j.extra_u < 0) throw InternalError("solve_conforming_sizes: negative extra columns");
    Eigen::VectorXd r = Eigen::VectorXd::Zero(nc);
    r[cls[size_t(var(j.whole, j.whole_turned, 0))]] += 1;
    for (size_t p = 0; p < j.parts.size(); ++p) r[cls[size_t(var(j.parts[p], j.part_turned[p], 0))]] -= 1;
    if (r.cwiseAbs().maxCoeff() > 0) {
      rows.push_back(r);
      rhs.push_back(double(j.extra_u));
    } else if (j.extra_u != 0) {
      throw TopologyError(
          "the layout sizes of this branching sweep cannot be made to agree (a bridge between "
          "parts of one layout)");
    }
  }
  // Elimination: x_dep = D x_free + x0, with unit pivots only. Column nc of
  // A holds the right-hand side.
  Eigen::MatrixXd A(Eigen::Index(rows.size()), nc + 1);
  for (size_t r = 0; r < rows.size(); ++r) {
    A.row(Eigen::Index(r)).head(nc) = rows[r].transpose();
    A(Eigen::Index(r), nc) = rhs[r];
  }
  std::vector<int> pivot_of_row(static_cast<size_t>(A.rows()), -1);
  std::vector<char> is_pivot(size_t(nc), 0);
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    int pc = -1;
    for (int c = 0; c < nc && pc < 0; ++c)
      if (!is_pivot[size_t(c)] && std::abs(std::abs(A(r, c)) - 1) < 1e-9) pc = c;
    if (pc < 0) {
      if (A.row(r).head(nc).cwiseAbs().maxCoeff() < 1e-9) {
        if (std::abs(A(r, nc)) > 1e-9)
          throw TopologyError(
              "the layout sizes of this branching sweep cannot be made to agree (contradicting "
              "bridge columns)");
        continue;  // dependent row
      }
      throw TopologyError(
          "the layout sizes of this branching sweep cannot be made to agree (non-unit constraint)");
    }
    A.row(r) /= A(r, pc);
    for (Eigen::Index o = 0; o < A.rows(); ++o)
      if (o != r && std::abs(A(o, pc)) > 1e-12) A.row(o) -= A(o, pc) * A.row(r);
    is_pivot[size_t(pc)] = 1;
    pivot_of_row[size_t(r)] = pc;
  }
  std::vector<int> free_vars;
  std::vector<int> free_index(size_t(nc), -1);
  for (int c = 0; c < nc; ++c)
    if (!is_pivot[size_t(c)]) {
      free_index[size_t(c)] = int(free_vars.size());
      free_vars.push_back(c);
    }
  const int nf = int(free_vars.size());
  // x = M f + x0.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nc, nf);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(nc);
  for (int f = 0; f < nf; ++f) M(free_vars[size_t(f)], f) = 1;
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    const int pc = pivot_of_row[size_t(r)];
    if (pc < 0) continue;
    for (int f = 0; f < nf; ++f) M(pc, f) = -std::round(A(r, free_vars[size_t(f)]));
    x0[pc] = std::round(A(r, nc));
  }
  // Weighted least squares for f, then round and descend.
  const Eigen::MatrixXd W = w.asDiagonal();
  Eigen::VectorXd f = (M.transpose() * W * M).ldlt().solve(M.transpose() * W * (target - x0));
  Eigen::VectorXi fi(nf);
  for (int k = 0; k < nf; ++k) fi[k] = std::max(1, int(std::lround(f[k])));
  auto cost = [&](const Eigen::VectorXi& g) {
    const Eigen::VectorXd x = M * g.cast<double>() + x0;
    double c = 0;
    for (int k = 0; k < nc; ++k) {
      c += w[k] * (x[k] - target[k]) * (x[k] - target[k]);
      if (x[k] < 0.5) c += 1e12 * (1.5 - x[k]);
    }
    return c;
  };
  double best = cost(fi);
  for (bool improved = true; improved;) {
    improved = false;
    for (int k = 0; k < nf; ++k)
      for (int d : {-1, 1}) {
        Eigen::VectorXi g = fi;
        g[k] += d;
        if (g[k] < 1) continue;
        const double c = cost(g);
        if (c < best - 1e-12) {
          best = c;
          fi = g;
          improved = true;
        }
      }
  }
  const Eigen::VectorXd x = M * fi.cast<double>() + x0;
  if (x.size() > 0 && x.minCoeff() < 0.5)
    throw TopologyError("the layout sizes of this branching sweep cannot all be positive");
  std::vector<std::array<int, 2>> out(static_cast<size_t>(nb));
  for (int b = 0; b < nb; ++b)
    out[size_t(b)] = {int(std::lround(x[cls[size_t(2 * b)]])), int(std::lround(x[cls[size_t(2 * b + 1)]]))};
  return out;
}

}  // namespace hexsweep
