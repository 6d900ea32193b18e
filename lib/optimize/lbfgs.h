#pragma once
// Limited-memory BFGS (Nocedal & Wright, Algorithm 7.4 with the two-loop
// recursion) with a backtracking Armijo line search, for the smooth
// unconstrained energies of the untangler. No Debian package ships a C++
// L-BFGS; this is the textbook method in a few lines.
//
//   LbfgsReport minimize_lbfgs(x, energy, config)
//     x:      start point, overwritten with the result;
//     energy: double(const Eigen::VectorXd& x, Eigen::VectorXd& grad), returns
//             f(x) and writes its gradient (finite everywhere it is called);
//     stops after config.iterations steps, when the gradient's infinity norm is
//     below config.gradient_tolerance, or when a line search fails.
#include <Eigen/Core>
#include <cmath>
#include <deque>
#include <vector>

namespace hexsweep {

struct LbfgsConfig {
  int iterations = 100;
  int memory = 8;
  double gradient_tolerance = 1e-10;
  double armijo = 1e-4;
};

struct LbfgsReport {
  int iterations = 0;
  double energy = 0;
  bool line_search_failed = false;
};

template <class Energy>
LbfgsReport minimize_lbfgs(Eigen::VectorXd& x, Energy&& energy, const LbfgsConfig& cfg = {}) {
  LbfgsReport rep;
  const Eigen::Index n = x.size();
  Eigen::VectorXd g(n), g_new(n), x_new(n), d(n);
  double f = energy(x, g);
  std::deque<Eigen::VectorXd> S, Y;
  std::deque<double> rho;
  for (int it = 0; it < cfg.iterations; ++it) {
    if (n == 0 || g.lpNorm<Eigen::Infinity>() < cfg.gradient_tolerance) break;
    // Two-loop recursion: d = -H g.
    d = -g;
    std::vector<double> alpha(S.size());
    for (size_t k = S.size(); k-- > 0;) {
      alpha[k] = rho[k] * S[k].dot(d);
      d -= alpha[k] * Y[k];
    }
    if (!S.empty())
      d *= S.back().dot(Y.back()) / Y.back().squaredNorm();
    else
      d *= 1.0 / std::max(1.0, g.norm());  // first step: at most unit length
    for (size_t k = 0; k < S.size(); ++k) {
      const double beta = rho[k] * Y[k].dot(d);
      d += (alpha[k] - beta) * S[k];
    }
    double slope = g.dot(d);
    if (!(slope < 0)) {  // not a descent direction: restart from steepest descent
      S.clear(), Y.clear(), rho.clear();
      d = -g / std::max(1.0, g.norm());
      slope = g.dot(d);
    }
    double step = 1.0, f_new = 0;
    bool accepted = false;
    for (int ls = 0; ls < 40; ++ls) {
      x_new = x + step * d;
      f_new = energy(x_new, g_new);
      if (std::isfinite(f_new) && f_new <= f + cfg.armijo * step * slope) {
        accepted = true;
        break;
      }
      step *= 0.5;
    }
    if (!accepted) {
      rep.line_search_failed = true;
      break;
    }
    Eigen::VectorXd s = x_new - x, y = g_new - g;
    const double sy = s.dot(y);
    if (sy > 1e-16 * s.norm() * y.norm()) {
      S.push_back(std::move(s));
      Y.push_back(std::move(y));
      rho.push_back(1.0 / sy);
      if (int(S.size()) > cfg.memory) S.pop_front(), Y.pop_front(), rho.pop_front();
    }
    x.swap(x_new);
    g.swap(g_new);
    f = f_new;
    rep.iterations = it + 1;
  }
  rep.energy = f;
  return rep;
}

}  // namespace hexsweep
