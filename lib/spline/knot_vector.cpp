#include "spline/knot_vector.h"

#include <algorithm>
#include <cmath>

#include "mesh/error.h"

namespace hexsweep {

int find_span(const KnotVector& kv, double t) {
  const int p = kv.degree, n = kv.size();
  const auto& U = kv.knots;
  if (t >= U[size_t(n)]) {
    int s = n - 1;
    while (s > p && U[size_t(s)] >= U[size_t(n)]) --s;  // last non-empty span
    return s;
  }
  if (t <= U[size_t(p)]) {
    int s = p;
    while (s < n - 1 && U[size_t(s + 1)] <= U[size_t(p)]) ++s;
    return s;
  }
  // Binary search for U_s <= t < U_{s+1}.
  auto it = std::upper_bound(U.begin() + p, U.begin() + n + 1, t);
  return int(it - U.begin()) - 1;
}

int basis_derivatives(const KnotVector& kv, double t, int nd, std::vector<std::vector<double>>& ders) {
  const int p = kv.degree;
  const auto& U = kv.knots;
  t = std::clamp(t, U[size_t(p)], U[size_t(kv.size())]);
  const int s = find_span(kv, t);
  // ndu: upper triangle basis values, lower triangle knot differences.
  // Scratch reused per thread: evaluation runs millions of times in certification.
  thread_local std::vector<double> ndu, left, right, a;
  ndu.assign(size_t((p + 1) * (p + 1)), 0.0);
  left.assign(size_t(p + 1), 0.0);
  right.assign(size_t(p + 1), 0.0);
  auto NDU = [&](int i, int j) -> double& { return ndu[size_t(i * (p + 1) + j)]; };
  NDU(0, 0) = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[size_t(j)] = t - U[size_t(s + 1 - j)];
    right[size_t(j)] = U[size_t(s + j)] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      NDU(j, r) = right[size_t(r + 1)] + left[size_t(j - r)];
      const double temp = NDU(r, j - 1) / NDU(j, r);
      NDU(r, j) = saved + right[size_t(r + 1)] * temp;
      saved = left[size_t(j - r)] * temp;
    }
    NDU(j, j) = saved;
  }
  ders.resize(size_t(nd + 1));
  for (auto& row : ders) row.assign(size_t(p + 1), 0.0);
  for (int j = 0; j <= p; ++j) ders[0][size_t(j)] = NDU(j, p);
  a.assign(size_t(2 * (p + 1)), 0.0);
  auto A = [&](int row, int j) -> double& { return a[size_t(row * (p + 1) + j)]; };
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    A(0, 0) = 1.0;
    for (int k = 1; k <= std::min(nd, p); ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        A(s2, 0) = A(s1, 0) / NDU(pk + 1, rk);
        d = A(s2, 0) * NDU(rk, pk);
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        A(s2, j) = (A(s1, j) - A(s1, j - 1)) / NDU(pk + 1, rk + j);
        d += A(s2, j) * NDU(rk + j, pk);
      }
      if (r <= pk) {
        A(s2, k) = -A(s1, k - 1) / NDU(pk + 1, r);
        d += A(s2, k) * NDU(r, pk);
      }
      ders[size_t(k)][size_t(r)] = d;
      std::swap(s1, s2);
    }
  }
  double f = p;
  for (int k = 1; k <= std::min(nd, p); ++k) {
    for (int j = 0; j <= p; ++j) ders[size_t(k)][size_t(j)] *= f;
    f *= (p - k);
  }
  return s;
}

int basis_functions(const KnotVector& kv, double t, std::vector<double>& N) {
  const int p = kv.degree;
  const auto& U = kv.knots;
  t = std::clamp(t, U[size_t(p)], U[size_t(kv.size())]);
  const int s = find_span(kv, t);
  N.assign(size_t(p + 1), 0.0);
  std::vector<double> left(static_cast<size_t>(p + 1)), right(size_t(p + 1));
  N[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[size_t(j)] = t - U[size_t(s + 1 - j)];
    right[size_t(j)] = U[size_t(s + j)] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = N[size_t(r)] / (right[size_t(r + 1)] + left[size_t(j - r)]);
      N[size_t(r)] = saved + right[size_t(r + 1)] * temp;
      saved = left[size_t(j - r)] * temp;
    }
    N[size_t(j)] = saved;
  }
  return s;
}

KnotVector uniform_knots(int degree, int n) {
  if (degree < 0 || n < degree + 1) throw ConfigError("uniform_knots: need n >= degree + 1");
  KnotVector kv;
  kv.degree = degree;
  const int spans = n - degree;
  for (int i = 0; i <= degree; ++i) kv.knots.push_back(0.0);
  for (int i = 1; i < spans; ++i) kv.knots.push_back(double(i) / spans);
  for (int i = 0; i <= degree; ++i) kv.knots.push_back(1.0);
  return kv;
}

KnotVector fitting_knots(int degree, int n, const std::vector<double>& params) {
  if (degree < 0 || n < degree + 1 || params.size() < 2) throw ConfigError("fitting_knots: bad sizes");
  KnotVector kv;
  kv.degree = degree;
  const int m = int(params.size()) - 1;
  for (int i = 0; i <= degree; ++i) kv.knots.push_back(0.0);
  const int spans = n - degree;
  const double d = double(m + 1) / double(spans);
  for (int j = 1; j < spans; ++j) {
    const int i = int(std::floor(j * d));
    const double alpha = j * d - i;
    double u;
    if (i >= 1 && i <= m)
      u = (1.0 - alpha) * params[size_t(i - 1)] + alpha * params[size_t(i)];
    else
      u = double(j) / spans;
    kv.knots.push_back(u);
  }
  for (int i = 0; i <= degree; ++i) kv.knots.push_back(1.0);
  // The averaging rule can produce coincident knots for very uneven data:
  // fall back to uniform knots then (conformity only needs determinism).
  for (int j = degree; j < int(kv.knots.size()) - degree - 1; ++j)
    if (!(kv.knots[size_t(j + 1)] > kv.knots[size_t(j)])) return uniform_knots(degree, n);
  return kv;
}

KnotVector reversed(const KnotVector& kv) {
  KnotVector r;
  r.degree = kv.degree;
  r.knots.resize(kv.knots.size());
  const double a = kv.knots.front(), b = kv.knots.back();
  for (size_t i = 0; i < kv.knots.size(); ++i) r.knots[i] = a + b - kv.knots[kv.knots.size() - 1 - i];
  return r;
}

std::vector<double> breaks(const KnotVector& kv) {
  std::vector<double> b;
  for (int i = kv.degree; i <= kv.size(); ++i)
    if (b.empty() || kv.knots[size_t(i)] > b.back()) b.push_back(kv.knots[size_t(i)]);
  return b;
}

std::vector<double> element_samples(const KnotVector& kv, int k) {
  const std::vector<double> br = breaks(kv);
  std::vector<double> t;
  for (size_t e = 0; e + 1 < br.size(); ++e)
    for (int s = 0; s < k; ++s) t.push_back(br[e] + (br[e + 1] - br[e]) * s / k);
  t.push_back(br.back());
  return t;
}

std::vector<double> greville(const KnotVector& kv) {
  const int p = kv.degree, n = kv.size();
  std::vector<double> g(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (p == 0) {
      g[size_t(i)] = 0.5 * (kv.knots[size_t(i)] + kv.knots[size_t(i + 1)]);
      continue;
    }
    double s = 0;
    for (int j = 1; j <= p; ++j) s += kv.knots[size_t(i + j)];
    g[size_t(i)] = s / p;
  }
  return g;
}

Eigen::MatrixXd collocation_matrix(const KnotVector& kv, const std::vector<double>& t) {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(Eigen::Index(t.size()), kv.size());
  std::vector<double> N;
  for (size_t r = 0; r < t.size(); ++r) {
    const int s = basis_functions(kv, t[r], N);
    for (int i = 0; i <= kv.degree; ++i) B(Eigen::Index(r), s - kv.degree + i) = N[size_t(i)];
  }
  return B;
}

void check_knot_vector(const KnotVector& kv) {
  const int p = kv.degree;
  if (p < 0) throw ConfigError("knot vector: negative degree");
  if (kv.size() < p + 1) throw ConfigError("knot vector: fewer than degree+1 basis functions");
  for (size_t i = 1; i < kv.knots.size(); ++i)
    if (!(kv.knots[i] >= kv.knots[i - 1])) throw ConfigError("knot vector: knots decrease or are not finite");
  for (int i = 1; i <= p; ++i)
    if (kv.knots[size_t(i)] != kv.knots[0] || kv.knots[kv.knots.size() - 1 - size_t(i)] != kv.knots.back())
      throw ConfigError("knot vector: not clamped");
  if (!(kv.knots.back() > kv.knots.front())) throw ConfigError("knot vector: empty domain");
  for (size_t i = 0; i + size_t(p) + 1 < kv.knots.size(); ++i)
    if (kv.knots[i + size_t(p) + 1] <= kv.knots[i] && i > 0 && i + size_t(p) + 1 < kv.knots.size() - 1)
      throw ConfigError("knot vector: interior knot multiplicity above degree");
}

}  // namespace hexsweep
