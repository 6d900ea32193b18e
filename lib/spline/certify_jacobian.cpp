#include "spline/certify_jacobian.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

#include "spline/bernstein.h"
#include "spline/bezier_extraction.h"
#include "spline/knot_vector.h"
#include "spline/spline_eval.h"

namespace hexsweep {
namespace {

Bernstein3 coordinate(const BezierElement& el, int c, bool homogeneous) {
  Bernstein3 f = Bernstein3::zero(el.degree);
  for (size_t i = 0; i < f.c.size(); ++i) {
    const double w = el.weights.size() ? el.weights[Eigen::Index(i)] : 1.0;
    f.c[i] = c < 3 ? el.net(Eigen::Index(i), c) * (homogeneous ? w : 1.0) : w;
  }
  return f;
}

}  // namespace

Bernstein3 element_jacobian_determinant(const BezierElement& el, double& scale_pos, double& scale_neg) {
  const double h = (el.hi[0] - el.lo[0]) * (el.hi[1] - el.lo[1]) * (el.hi[2] - el.lo[2]);
  if (el.weights.size() == 0) {
    Bernstein3 D[3][3];  // D[d][c]: derivative along d of coordinate c
    for (int c = 0; c < 3; ++c) {
      const Bernstein3 x = coordinate(el, c, false);
      for (int d = 0; d < 3; ++d) D[d][c] = derivative(x, d);
    }
    // cross = x_v x x_w, then det = x_u . cross
    Bernstein3 det;
    for (int c = 0; c < 3; ++c) {
      const int a = (c + 1) % 3, b = (c + 2) % 3;
      Bernstein3 cr = product(D[1][a], D[2][b]);
      add_scaled(cr, product(D[1][b], D[2][a]), -1.0);
      Bernstein3 t = product(D[0][c], cr);
      if (c == 0)
        det = t;
      else
        add_scaled(det, t, 1.0);
    }
    scale_pos = scale_neg = 1.0 / h;
    return det;
  }
  // Rational: columns Q, Q_u, Q_v, Q_w of the homogeneous map; rows x, y, z, w.
  Bernstein3 M[4][4];
  for (int r = 0; r < 4; ++r) {
    const Bernstein3 q = coordinate(el, r, true);
    M[r][0] = q;
    for (int d = 0; d < 3; ++d) M[r][d + 1] = derivative(q, d);
  }
  // Laplace expansion by the 2x2 minors of rows (0,1) and (2,3).
  static const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  Bernstein3 det;
  bool first = true;
  for (int a = 0; a < 6; ++a) {
    const int c0 = pairs[a][0], c1 = pairs[a][1];
    int comp[2], n = 0;
    for (int c = 0; c < 4; ++c)
      if (c != c0 && c != c1) comp[n++] = c;
    Bernstein3 top = product(M[0][c0], M[1][c1]);
    add_scaled(top, product(M[0][c1], M[1][c0]), -1.0);
    Bernstein3 bot = product(M[2][comp[0]], M[3][comp[1]]);
    add_scaled(bot, product(M[2][comp[1]], M[3][comp[0]]), -1.0);
    // sign of the column permutation (c0, c1, comp0, comp1)
    const int perm[4] = {c0, c1, comp[0], comp[1]};
    int inv = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) inv += perm[i] > perm[j];
    const double sign = (inv % 2 ? -1.0 : 1.0) * -1.0;  // det J = -D / w^4
    Bernstein3 t = product(top, bot);
    if (first) {
      det = Bernstein3::zero(t.degree);
      first = false;
    }
    add_scaled(det, t, sign);
  }
  const double wmin = el.weights.minCoeff(), wmax = el.weights.maxCoeff();
  scale_pos = 1.0 / (h * std::pow(wmax, 4));
  scale_neg = 1.0 / (h * std::pow(wmin, 4));
  return det;
}

namespace {

struct ElementResult {
  int state = 0;  // 1 certified, -1 negative, 0 undecided
  double bound = 0;
  bool subdivided = false;
  Vec3 point = Vec3::Zero();
};

void recurse(const SplineVolume& vol, const BezierElement& el, const Bernstein3& f, std::array<double, 3> lo,
             std::array<double, 3> hi, int depth, const CertifyConfig& cfg, double sp, double sn,
             ElementResult& res) {
  if (res.state == -1) return;
  double mn = std::numeric_limits<double>::infinity(), mx = 0;
  for (double c : f.c) {
    mn = std::min(mn, c);
    mx = std::max(mx, std::abs(c));
  }
  if (mn > cfg.relative_tolerance * mx) {
    res.bound = std::min(res.bound, mn * sp);
    return;
  }
  // det J at uvw, evaluated on the volume itself: a non-positive value is a
  // witness that ends the element (returns true).
  auto witness = [&](const Vec3& uvw) {
    Eigen::Matrix3d J;
    evaluate_jacobian(vol, uvw, J);
    const double det = J.determinant();
    if (!(det <= 0)) return false;  // NaN is no witness either
    res.state = -1;
    res.point = uvw;
    res.bound = std::min(res.bound, det);
    return true;
  };
  // Corner coefficients are values of det J: a non-positive one is a witness.
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const double c = f.c[size_t(f.index(i * f.degree[0], j * f.degree[1], k * f.degree[2]))];
        if (c <= 0) {
          Vec3 uvw;
          const int ijk[3] = {i, j, k};
          for (int d = 0; d < 3; ++d) {
            const double s = ijk[d] ? hi[size_t(d)] : lo[size_t(d)];
            uvw[d] = el.lo[size_t(d)] + s * (el.hi[size_t(d)] - el.lo[size_t(d)]);
          }
          if (witness(uvw)) return;
        }
      }
  // The box centre is a cheap extra witness candidate: folds inside an element
  // are found without descending to the depth limit.
  if (evaluate(f, {0.5, 0.5, 0.5}) <= 0) {
    Vec3 uvw;
    for (int d = 0; d < 3; ++d)
      uvw[d] =
          el.lo[size_t(d)] + 0.5 * (lo[size_t(d)] + hi[size_t(d)]) * (el.hi[size_t(d)] - el.lo[size_t(d)]);
    if (witness(uvw)) return;
  }
  if (depth >= cfg.max_depth) {
    res.state = 0;
    res.bound = std::min(res.bound, mn * (mn < 0 ? sn : sp));
    return;
  }
  res.subdivided = true;
  // Split the direction with the widest box first (cycling keeps boxes cubic).
  const int d = depth % 3;
  Bernstein3 L, R;
  subdivide(f, d, L, R);
  const double mid = 0.5 * (lo[size_t(d)] + hi[size_t(d)]);
  auto hl = hi, lr = lo;
  hl[size_t(d)] = mid;
  lr[size_t(d)] = mid;
  recurse(vol, el, L, lo, hl, depth + 1, cfg, sp, sn, res);
  recurse(vol, el, R, lr, hi, depth + 1, cfg, sp, sn, res);
}

}  // namespace

JacobianCertificate certify_jacobian(const SplineVolume& vol, const CertifyConfig& cfg) {
  const std::vector<BezierElement> els = extract_bezier_elements(vol);
  std::vector<ElementResult> res(els.size());
  std::atomic<bool> failed{false};
  tbb::parallel_for(size_t(0), els.size(), [&](size_t e) {
    ElementResult& r = res[e];
    if (cfg.stop_at_failure && failed.load(std::memory_order_relaxed)) {
      r.state = 2;  // not checked
      return;
    }
    double sp = 1, sn = 1;
    const Bernstein3 f = element_jacobian_determinant(els[e], sp, sn);
    r.state = 1;
    r.bound = std::numeric_limits<double>::infinity();
    recurse(vol, els[e], f, {0, 0, 0}, {1, 1, 1}, 0, cfg, sp, sn, r);
    if (r.state == -1) {
      // The search stopped at the witness: the whole element's coefficients give the bound.
      const double mn = *std::min_element(f.c.begin(), f.c.end());
      r.bound = std::min(r.bound, mn * (mn < 0 ? sn : sp));
    }
    if (r.state != 1) failed.store(true, std::memory_order_relaxed);
  });
  JacobianCertificate out;
  out.elements = int(els.size());
  out.min_det_bound = std::numeric_limits<double>::infinity();
  bool negative = false, undecided = false;
  for (const ElementResult& r : res) {
    if (r.state == 2) continue;
    out.min_det_bound = std::min(out.min_det_bound, r.bound);
    out.subdivided_elements += r.subdivided;
    if (r.state == -1 && !negative) {
      negative = true;
      out.negative_point = r.point;
      Eigen::Matrix3d J;
      evaluate_jacobian(vol, r.point, J);
      out.negative_value = J.determinant();
    }
    if (r.state == 0) {
      undecided = true;
      ++out.undecided_elements;
    }
  }
  out.status = negative ? "negative" : (undecided ? "undecided" : "certified");
  return out;
}

std::vector<double> gauss_legendre_nodes(int n) {
  std::vector<double> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = 0;
      for (int j = 1; j <= n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
      }
      const double dp = n * (z * p0 - p1) / (z * z - 1.0);
      const double dz = p0 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[size_t(n - 1 - i)] = 0.5 * (z + 1.0);
  }
  return x;
}

void scaled_jacobian_gauss(const SplineVolume& vol, double& min, double& mean, Vec3* argmin) {
  std::vector<double> br[3], g[3];
  for (int d = 0; d < 3; ++d) {
    br[d] = breaks(vol.basis[size_t(d)]);
    g[d] = gauss_legendre_nodes(vol.basis[size_t(d)].degree + 1);
  }
  const int ne[3] = {int(br[0].size()) - 1, int(br[1].size()) - 1, int(br[2].size()) - 1};
  // Basis at every Gauss parameter of every element, per direction (tabulated
  // once instead of once per point: the same numbers, a fraction of the work).
  std::array<std::vector<BasisAt>, 3> basis;
  for (int d = 0; d < 3; ++d)
    for (int e = 0; e < ne[d]; ++e)
      for (double s : g[d])
        basis[size_t(d)].push_back(
            basis_at(vol.basis[size_t(d)], br[d][size_t(e)] + s * (br[d][size_t(e + 1)] - br[d][size_t(e)])));
  const size_t total = size_t(ne[0]) * size_t(ne[1]) * size_t(ne[2]);
  std::vector<double> emin(total), esum(total);
  std::vector<Vec3> earg(total);
  std::vector<int> ecount(total);
  tbb::parallel_for(size_t(0), total, [&](size_t e) {
    const int e0 = int(e % size_t(ne[0])), e1 = int((e / size_t(ne[0])) % size_t(ne[1])),
              e2 = int(e / (size_t(ne[0]) * size_t(ne[1])));
    const int ei[3] = {e0, e1, e2};
    double mn = std::numeric_limits<double>::infinity(), sum = 0;
    int cnt = 0;
    Vec3 arg = Vec3::Zero();
    const size_t n0 = g[0].size(), n1 = g[1].size(), n2 = g[2].size();
    for (size_t a = 0; a < n2; ++a)
      for (size_t b = 0; b < n1; ++b)
        for (size_t c = 0; c < n0; ++c) {
          const double s[3] = {g[0][c], g[1][b], g[2][a]};
          Vec3 uvw;
          for (int d = 0; d < 3; ++d)
            uvw[d] = br[d][size_t(ei[d])] + s[d] * (br[d][size_t(ei[d] + 1)] - br[d][size_t(ei[d])]);
          Eigen::Matrix3d J;
          evaluate_jacobian(vol, basis[0][size_t(ei[0]) * n0 + c], basis[1][size_t(ei[1]) * n1 + b],
                            basis[2][size_t(ei[2]) * n2 + a], J);
          const double den = J.col(0).norm() * J.col(1).norm() * J.col(2).norm();
          const double sj = den > 0 ? std::clamp(J.determinant() / den, -1.0, 1.0) : -1.0;
          if (sj < mn) {
            mn = sj;
            arg = uvw;
          }
          sum += sj;
          ++cnt;
        }
    emin[e] = mn;
    esum[e] = sum;
    ecount[e] = cnt;
    earg[e] = arg;
  });
  min = std::numeric_limits<double>::infinity();
  double sum = 0;
  long cnt = 0;
  for (size_t e = 0; e < total; ++e) {
    if (emin[e] < min) {
      min = emin[e];
      if (argmin) *argmin = earg[e];
    }
    sum += esum[e];
    cnt += ecount[e];
  }
  mean = cnt ? sum / double(cnt) : 0;
}

}  // namespace hexsweep
