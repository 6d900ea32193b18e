#include "spline/bernstein.h"

#include "mesh/error.h"

namespace hexsweep {
namespace {
double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * double(n - k + i) / double(i);
  return r;
}
std::vector<double> binomials(int n) {
  std::vector<double> b(static_cast<size_t>(n + 1));
  for (int k = 0; k <= n; ++k) b[size_t(k)] = binomial(n, k);
  return b;
}
}  // namespace

Bernstein3 Bernstein3::zero(const std::array<int, 3>& degree) {
  Bernstein3 f;
  f.degree = degree;
  f.c.assign(size_t((degree[0] + 1) * (degree[1] + 1) * (degree[2] + 1)), 0.0);
  return f;
}

namespace {
// Rows C(n, .) of Pascal's triangle for n < 64, computed once by binomial()
// (the same numbers as per call; certification calls product() millions of times).
const double* binomial_row(int n, std::vector<double>& spare) {
  static const std::vector<std::vector<double>> table = [] {
    std::vector<std::vector<double>> t(64);
    for (int m = 0; m < 64; ++m) t[size_t(m)] = binomials(m);
    return t;
  }();
  if (n < int(table.size())) return table[size_t(n)].data();
  spare = binomials(n);
  return spare.data();
}
}  // namespace

Bernstein3 product(const Bernstein3& f, const Bernstein3& g) {
  std::array<int, 3> dh;
  for (int d = 0; d < 3; ++d) dh[size_t(d)] = f.degree[size_t(d)] + g.degree[size_t(d)];
  Bernstein3 h = Bernstein3::zero(dh);
  std::vector<double> spare[9];
  const double *bf[3], *bg[3], *bh[3];
  for (int d = 0; d < 3; ++d) {
    bf[d] = binomial_row(f.degree[size_t(d)], spare[d]);
    bg[d] = binomial_row(g.degree[size_t(d)], spare[3 + d]);
    bh[d] = binomial_row(dh[size_t(d)], spare[6 + d]);
  }
  // Scaled coefficients C(m,i) f_i make the product a plain convolution.
  thread_local std::vector<double> fs, gs;
  fs.resize(f.c.size());
  gs.resize(g.c.size());
  for (int k = 0; k < f.count(2); ++k)
    for (int j = 0; j < f.count(1); ++j)
      for (int i = 0; i < f.count(0); ++i) {
        const int id = f.index(i, j, k);
        fs[size_t(id)] = f.c[size_t(id)] * bf[0][size_t(i)] * bf[1][size_t(j)] * bf[2][size_t(k)];
      }
  for (int k = 0; k < g.count(2); ++k)
    for (int j = 0; j < g.count(1); ++j)
      for (int i = 0; i < g.count(0); ++i) {
        const int id = g.index(i, j, k);
        gs[size_t(id)] = g.c[size_t(id)] * bg[0][size_t(i)] * bg[1][size_t(j)] * bg[2][size_t(k)];
      }
  const int h0 = h.count(0), h01 = h.count(0) * h.count(1), g0 = g.count(0);
  for (int k = 0; k < f.count(2); ++k)
    for (int j = 0; j < f.count(1); ++j)
      for (int i = 0; i < f.count(0); ++i) {
        const double a = fs[size_t(f.index(i, j, k))];
        if (a == 0.0) continue;
        for (int kk = 0; kk < g.count(2); ++kk)
          for (int jj = 0; jj < g.count(1); ++jj) {
            double* __restrict out = &h.c[size_t(i + h0 * (j + jj) + h01 * (k + kk))];
            const double* __restrict in = &gs[size_t(g.index(0, jj, kk))];
            for (int ii = 0; ii < g0; ++ii) out[ii] += a * in[ii];
          }
      }
  for (int k = 0; k < h.count(2); ++k)
    for (int j = 0; j < h.count(1); ++j)
      for (int i = 0; i < h.count(0); ++i)
        h.c[size_t(h.index(i, j, k))] /= bh[0][size_t(i)] * bh[1][size_t(j)] * bh[2][size_t(k)];
  return h;
}

void add_scaled(Bernstein3& f, const Bernstein3& g, double s) {
  if (f.degree != g.degree) throw InternalError("Bernstein add: degree mismatch");
  for (size_t i = 0; i < f.c.size(); ++i) f.c[i] += s * g.c[i];
}

Bernstein3 derivative(const Bernstein3& f, int d) {
  std::array<int, 3> deg = f.degree;
  const int p = deg[size_t(d)];
  if (p == 0) return Bernstein3::zero(deg);
  deg[size_t(d)] = p - 1;
  Bernstein3 g = Bernstein3::zero(deg);
  for (int k = 0; k < g.count(2); ++k)
    for (int j = 0; j < g.count(1); ++j)
      for (int i = 0; i < g.count(0); ++i) {
        int a[3] = {i, j, k};
        const double c0 = f.c[size_t(f.index(a[0], a[1], a[2]))];
        a[d] += 1;
        const double c1 = f.c[size_t(f.index(a[0], a[1], a[2]))];
        g.c[size_t(g.index(i, j, k))] = p * (c1 - c0);
      }
  return g;
}

void subdivide(const Bernstein3& f, int d, Bernstein3& left, Bernstein3& right) {
  left = f;
  right = f;
  const int n = f.count(d);
  const int stride[3] = {1, f.count(0), f.count(0) * f.count(1)};
  const int a = (d + 1) % 3, b = (d + 2) % 3;
  std::vector<double> tmp(static_cast<size_t>(n));
  for (int ib = 0; ib < f.count(b); ++ib)
    for (int ia = 0; ia < f.count(a); ++ia) {
      const int base = ia * stride[a] + ib * stride[b];
      for (int r = 0; r < n; ++r) tmp[size_t(r)] = f.c[size_t(base + r * stride[d])];
      // de Casteljau at 1/2: left gets the first entry of every level, right the last.
      for (int lvl = 0; lvl < n; ++lvl) {
        left.c[size_t(base + lvl * stride[d])] = tmp[0];
        right.c[size_t(base + (n - 1 - lvl) * stride[d])] = tmp[size_t(n - 1 - lvl)];
        for (int r = 0; r + 1 < n - lvl; ++r) tmp[size_t(r)] = 0.5 * (tmp[size_t(r)] + tmp[size_t(r + 1)]);
      }
    }
}

double evaluate(const Bernstein3& f, const std::array<double, 3>& s) {
  // Repeated de Casteljau along each direction.
  std::vector<double> cur = f.c;
  int cnt[3] = {f.count(0), f.count(1), f.count(2)};
  for (int d = 0; d < 3; ++d) {
    const int n = cnt[d];
    // After reducing directions < d, the layout is (remaining dims) with direction d fastest.
    const int rest = int(cur.size()) / n;
    std::vector<double> next(static_cast<size_t>(rest));
    for (int r = 0; r < rest; ++r) {
      std::vector<double> t(cur.begin() + r * n, cur.begin() + (r + 1) * n);
      for (int lvl = 1; lvl < n; ++lvl)
        for (int q = 0; q + lvl < n; ++q)
          t[size_t(q)] = (1 - s[size_t(d)]) * t[size_t(q)] + s[size_t(d)] * t[size_t(q + 1)];
      next[size_t(r)] = t[0];
    }
    cur.swap(next);
  }
  return cur[0];
}

}  // namespace hexsweep
