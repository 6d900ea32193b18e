// B-spline kernel against exact facts: partition of unity, degree-1 = trilinear,
// derivatives vs finite differences, refinement and Bezier extraction keep the geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <random>

#include "knot_fixture.h"
#include "spline/bezier_extraction.h"
#include "spline/knot_vector.h"
#include "spline/refine.h"
#include "spline/spline_eval.h"

using namespace hexsweep;

namespace {

using test::knots;

// A curved random volume: a perturbed grid, so every test sees real geometry.
SplineVolume random_volume(int p0, int p1, int p2, bool rational, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.15, 0.15), w(0.5, 2.0);
  SplineVolume v;
  v.basis[0] = knots(p0, {0.3, 0.3, 0.7});
  v.basis[1] = knots(p1, {0.5});
  v.basis[2] = knots(p2, {0.2, 0.45, 0.8});
  const int n0 = v.count(0), n1 = v.count(1), n2 = v.count(2);
  v.control_points.resize(n0 * n1 * n2, 3);
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i)
        v.control_points.row(v.index(i, j, k)) << double(i) / (n0 - 1) + u(rng), double(j) / (n1 - 1) + u(rng),
            double(k) / (n2 - 1) + u(rng);
  if (rational) {
    v.weights.resize(v.control_points.rows());
    for (Eigen::Index i = 0; i < v.weights.size(); ++i) v.weights[i] = w(rng);
  }
  return v;
}

std::vector<Vec3> probe_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> pts{Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(0.3, 0.5, 0.2), Vec3(0.7, 0.5, 0.8)};
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

}  // namespace

TEST(Basis, PartitionOfUnityAndNonNegativityAllDegrees) {
  for (int p = 0; p <= 5; ++p) {
    const KnotVector kv = knots(p, {0.1, 0.25, 0.25, 0.6, 0.9});
    for (double t = 0; t <= 1.0; t += 0.0137) {
      std::vector<double> N;
      basis_functions(kv, t, N);
      double s = 0;
      for (double v : N) {
        EXPECT_GE(v, -1e-15);
        s += v;
      }
      EXPECT_NEAR(s, 1.0, 1e-14) << "p=" << p << " t=" << t;
      std::vector<std::vector<double>> D;
      basis_derivatives(kv, t, 2, D);
      double ds = 0;
      for (double v : D[1]) ds += v;
      EXPECT_NEAR(ds, 0.0, 1e-10);  // derivative of the partition of unity
      for (int i = 0; i <= p; ++i) EXPECT_NEAR(D[0][size_t(i)], N[size_t(i)], 1e-15);
    }
  }
}

TEST(Basis, DerivativesMatchFiniteDifferences) {
  const KnotVector kv = knots(3, {0.2, 0.5, 0.5, 0.8});
  const double h = 1e-6;
  for (double t : {0.05, 0.33, 0.61, 0.95}) {
    std::vector<std::vector<double>> D, Dp, Dm;
    const int s = basis_derivatives(kv, t, 2, D);
    ASSERT_EQ(basis_derivatives(kv, t + h, 1, Dp), s);
    ASSERT_EQ(basis_derivatives(kv, t - h, 1, Dm), s);
    for (int i = 0; i <= 3; ++i) {
      EXPECT_NEAR(D[1][size_t(i)], (Dp[0][size_t(i)] - Dm[0][size_t(i)]) / (2 * h), 1e-6);
      EXPECT_NEAR(D[2][size_t(i)], (Dp[1][size_t(i)] - Dm[1][size_t(i)]) / (2 * h), 1e-4);
    }
  }
}

TEST(Basis, FindSpanAtEndsAndKnots) {
  const KnotVector kv = knots(2, {0.25, 0.5, 0.5, 0.75});
  EXPECT_EQ(find_span(kv, 0.0), 2);
  EXPECT_EQ(find_span(kv, 1.0), kv.size() - 1);
  EXPECT_EQ(find_span(kv, 0.5), 5);  // U_5 = 0.5 <= t < U_6
  EXPECT_EQ(breaks(kv), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
}

TEST(Volume, DegreeOneIsTrilinearInterpolation) {
  SplineVolume v;
  for (int d = 0; d < 3; ++d) v.basis[size_t(d)] = knots(1, {});
  std::array<Vec3, 8> c = {Vec3(0, 0, 0), Vec3(2, 0.1, 0), Vec3(0.2, 1.5, 0.1), Vec3(1.8, 1.7, -0.2),
                           Vec3(0.1, 0, 1), Vec3(2.2, 0.3, 1.4), Vec3(0, 1.2, 0.9), Vec3(2, 2, 1.3)};
  v.control_points.resize(8, 3);
  for (int i = 0; i < 8; ++i) v.control_points.row(i) = c[size_t(i)].transpose();  // (i,j,k) = bits of i
  for (const Vec3& p : probe_points(30, 3)) {
    Vec3 x = Vec3::Zero();
    for (int q = 0; q < 8; ++q) {
      const double wu = (q & 1) ? p[0] : 1 - p[0], wv = (q & 2) ? p[1] : 1 - p[1], ww = (q & 4) ? p[2] : 1 - p[2];
      x += wu * wv * ww * c[size_t(q)];
    }
    EXPECT_LT((evaluate(v, p) - x).norm(), 1e-14);
  }
}

TEST(Volume, JacobianMatchesFiniteDifferences) {
  for (bool rat : {false, true}) {
    const SplineVolume v = random_volume(3, 2, 3, rat, 7);
    const double h = 1e-6;
    for (const Vec3& p : probe_points(20, 11)) {
      Eigen::Matrix3d J;
      const Vec3 x = evaluate_jacobian(v, p, J);
      EXPECT_LT((x - evaluate(v, p)).norm(), 1e-13);
      for (int d = 0; d < 3; ++d) {
        Vec3 a = p, b = p;
        a[d] = std::min(1.0, p[d] + h);
        b[d] = std::max(0.0, p[d] - h);
        const Vec3 fd = (evaluate(v, a) - evaluate(v, b)) / (a[d] - b[d]);
        // one-sided at the domain ends: O(h) error
        EXPECT_LT((J.col(d) - fd).norm(), 1e-4 * (1 + J.col(d).norm())) << "rational=" << rat << " d=" << d;
      }
    }
  }
}

TEST(Volume, JacobianGridHasTheBitsOfPointwiseEvaluation) {
  // vtk_bezier's DetJ relies on it: the grid evaluator must change no bit.
  for (bool rat : {false, true}) {
    const SplineVolume v = random_volume(3, 2, 4, rat, 9);
    std::array<std::vector<BasisAt>, 3> basis;
    std::array<std::vector<double>, 3> t;
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s <= 7 + d; ++s) {
        t[size_t(d)].push_back(double(s) / (7 + d) * (1 - 1e-3 * d) + std::sqrt(2.0) * 1e-4 * (s % 3));
        basis[size_t(d)].push_back(basis_at(v.basis[size_t(d)], t[size_t(d)].back()));
      }
    std::vector<int> seen(basis[0].size() * basis[1].size() * basis[2].size(), 0);
    std::mutex m;
    evaluate_jacobian_grid(v, basis, [&](int i, int j, int k, const Eigen::Matrix3d& J) {
      Eigen::Matrix3d want;
      evaluate_jacobian(v, Vec3(t[0][size_t(i)], t[1][size_t(j)], t[2][size_t(k)]), want);
      const std::lock_guard<std::mutex> lock(m);
      ++seen[size_t(i) + basis[0].size() * (size_t(j) + basis[1].size() * size_t(k))];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(J(r, c), want(r, c)) << "rational=" << rat;
    });
    for (int n : seen) EXPECT_EQ(n, 1);
  }
}

TEST(Refine, KnotInsertionKeepsGeometry) {
  for (bool rat : {false, true}) {
    const SplineVolume v = random_volume(3, 2, 4, rat, 5);
    SplineVolume r = insert_knots(v, 0, {0.1, 0.3, 0.55, 0.55, 0.9});
    r = insert_knots(r, 1, {0.25, 0.5});
    r = insert_knots(r, 2, {0.6});
    EXPECT_EQ(r.count(0), v.count(0) + 5);
    for (const Vec3& p : probe_points(40, 2)) EXPECT_LT((evaluate(r, p) - evaluate(v, p)).norm(), 1e-13);
  }
}

TEST(Refine, DegreeElevationKeepsGeometry) {
  for (bool rat : {false, true}) {
    const SplineVolume v = random_volume(2, 1, 3, rat, 9);
    SplineVolume r = elevate_degree(v, 0, 1);
    r = elevate_degree(r, 1, 2);
    r = elevate_degree(r, 2, 1);
    EXPECT_EQ(r.basis[0].degree, 3);
    EXPECT_EQ(r.basis[1].degree, 3);
    EXPECT_EQ(r.basis[2].degree, 4);
    for (const Vec3& p : probe_points(40, 4)) EXPECT_LT((evaluate(r, p) - evaluate(v, p)).norm(), 1e-13);
  }
}

TEST(Bezier, ExtractionReproducesTheVolume) {
  for (bool rat : {false, true}) {
    const SplineVolume v = random_volume(3, 2, 2, rat, 13);
    const std::vector<BezierElement> els = extract_bezier_elements(v);
    // u has breaks 0, .3, .7, 1 (3 elements); v 2; w 4
    ASSERT_EQ(els.size(), size_t(3 * 2 * 4));
    for (const BezierElement& el : els) {
      EXPECT_EQ(el.net.rows(), 4 * 3 * 3);
      for (const Vec3& s : probe_points(5, unsigned(el.element[0] + 7 * el.element[1] + 31 * el.element[2]))) {
        Vec3 uvw;
        for (int d = 0; d < 3; ++d) uvw[d] = el.lo[size_t(d)] + s[d] * (el.hi[size_t(d)] - el.lo[size_t(d)]);
        EXPECT_LT((evaluate_bezier(el, s) - evaluate(v, uvw)).norm(), 1e-13);
      }
    }
  }
}

TEST(Knots, ReversedBasisIsMirrored) {
  const KnotVector kv = fitting_knots(3, 7, {0, 0.1, 0.3, 0.35, 0.5, 0.62, 0.8, 0.9, 1});
  const KnotVector rv = reversed(kv);
  for (double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    const Eigen::MatrixXd A = collocation_matrix(kv, {t}), B = collocation_matrix(rv, {1 - t});
    for (int i = 0; i < kv.size(); ++i) EXPECT_NEAR(A(0, i), B(0, kv.size() - 1 - i), 1e-14);
  }
}
