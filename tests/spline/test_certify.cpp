// det J certification: Bernstein arithmetic is exact, valid volumes are
// certified, folded ones are caught with a witness point, and the lower bound
// never exceeds sampled values.
#include <gtest/gtest.h>

#include <random>

#include "knot_fixture.h"
#include "spline/bernstein.h"
#include "spline/bezier_extraction.h"
#include "spline/certify_jacobian.h"
#include "spline/knot_vector.h"
#include "spline/spline_eval.h"

using namespace hexsweep;

namespace {

using test::knots;

SplineVolume perturbed_cube(int p, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  SplineVolume v;
  for (int d = 0; d < 3; ++d) v.basis[size_t(d)] = knots(p, {0.4, 0.7});
  const std::vector<double> g = greville(v.basis[0]);
  const int n = v.count(0);
  v.control_points.resize(n * n * n, 3);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        v.control_points.row(v.index(i, j, k)) << g[size_t(i)] * 2 + u(rng), g[size_t(j)] + u(rng),
            g[size_t(k)] * 1.5 + u(rng);
  return v;
}

double sampled_min_det(const SplineVolume& v, int n) {
  double mn = 1e300;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Eigen::Matrix3d J;
        evaluate_jacobian(v, Vec3(double(i) / n, double(j) / n, double(k) / n), J);
        mn = std::min(mn, J.determinant());
      }
  return mn;
}

Bernstein3 random_poly(std::array<int, 3> deg, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Bernstein3 f = Bernstein3::zero(deg);
  for (double& c : f.c) c = u(rng);
  return f;
}

}  // namespace

TEST(Bernstein, ProductSubdivisionAndDerivativeAreExact) {
  std::mt19937 rng(1);
  const Bernstein3 f = random_poly({2, 3, 1}, rng), g = random_poly({3, 1, 2}, rng);
  const Bernstein3 h = product(f, g);
  EXPECT_EQ(h.degree, (std::array<int, 3>{5, 4, 3}));
  Bernstein3 L, R;
  subdivide(h, 1, L, R);
  const Bernstein3 df = derivative(f, 0);
  for (double a : {0.0, 0.21, 0.5, 0.93})
    for (double b : {0.0, 0.37, 1.0})
      for (double c : {0.12, 0.66}) {
        EXPECT_NEAR(evaluate(h, {a, b, c}), evaluate(f, {a, b, c}) * evaluate(g, {a, b, c}), 1e-13);
        const double hv = evaluate(h, {a, b, c});
        if (b <= 0.5) {
          EXPECT_NEAR(evaluate(L, {a, 2 * b, c}), hv, 1e-13);
        } else {
          EXPECT_NEAR(evaluate(R, {a, 2 * b - 1, c}), hv, 1e-13);
        }
        const double e = 1e-6;
        const double fd = (evaluate(f, {std::min(1.0, a + e), b, c}) - evaluate(f, {std::max(0.0, a - e), b, c})) /
                          (std::min(1.0, a + e) - std::max(0.0, a - e));
        EXPECT_NEAR(evaluate(df, {a, b, c}), fd, 1e-5);  // one-sided at a = 0
      }
}

TEST(Certify, DeterminantPolynomialEqualsJacobianDeterminant) {
  for (bool rat : {false, true}) {
    SplineVolume v = perturbed_cube(3, 0.1, 3);
    if (rat) {
      std::mt19937 rng(4);
      std::uniform_real_distribution<double> w(0.6, 1.8);
      v.weights.resize(v.control_points.rows());
      for (Eigen::Index i = 0; i < v.weights.size(); ++i) v.weights[i] = w(rng);
    }
    for (const BezierElement& el : extract_bezier_elements(v)) {
      double sp, sn;
      const Bernstein3 D = element_jacobian_determinant(el, sp, sn);
      EXPECT_EQ(D.degree[0], rat ? 4 * 3 - 1 : 3 * 3 - 1);
      const double h = (el.hi[0] - el.lo[0]) * (el.hi[1] - el.lo[1]) * (el.hi[2] - el.lo[2]);
      for (const std::array<double, 3> s : {std::array<double, 3>{0.5, 0.5, 0.5}, {0.1, 0.9, 0.3}, {1, 0, 1}}) {
        Vec3 uvw;
        for (int d = 0; d < 3; ++d) uvw[d] = el.lo[size_t(d)] + s[size_t(d)] * (el.hi[size_t(d)] - el.lo[size_t(d)]);
        Eigen::Matrix3d J;
        evaluate_jacobian(v, uvw, J);
        double w = 1;
        if (rat) {
          // weight at s from the Bezier weights
          Bernstein3 W = Bernstein3::zero(el.degree);
          for (size_t i = 0; i < W.c.size(); ++i) W.c[i] = el.weights[Eigen::Index(i)];
          w = evaluate(W, s);
        }
        const double expect = J.determinant();
        EXPECT_NEAR(evaluate(D, s) / (h * std::pow(w, 4)), expect, 1e-9 * (1 + std::abs(expect)));
      }
    }
  }
}

TEST(Certify, ValidCurvedVolumeIsCertifiedWithASoundBound) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const SplineVolume v = perturbed_cube(3, 0.02, seed);
    ASSERT_GT(sampled_min_det(v, 12), 0);
    const JacobianCertificate c = certify_jacobian(v);
    EXPECT_EQ(c.status, "certified");
    EXPECT_GT(c.min_det_bound, 0);
    EXPECT_LE(c.min_det_bound, sampled_min_det(v, 24) + 1e-12);
    EXPECT_EQ(c.elements, 27);
  }
}

TEST(Certify, FoldedVolumeIsNegativeWithAWitness) {
  SplineVolume v = perturbed_cube(2, 0.0, 1);
  // Push an interior control point through its neighbour along u: the map folds.
  const int i = 2, j = 2, k = 2;
  v.control_points.row(v.index(i, j, k)) = v.control_points.row(v.index(i + 2, j, k)) + Eigen::RowVector3d(0.5, 0, 0);
  const JacobianCertificate c = certify_jacobian(v);
  EXPECT_EQ(c.status, "negative");
  Eigen::Matrix3d J;
  evaluate_jacobian(v, c.negative_point, J);
  EXPECT_LE(J.determinant(), 0);
  EXPECT_LE(c.min_det_bound, 0);
}

TEST(Certify, SubdivisionProvesAPositiveDeterminantWithNegativeCoarseCoefficients) {
  // x(u) cubic with x'(u) = (1-u)^2 - 1.8 u (1-u) + u^2 > 0 (minimum 0.05 at u = 1/2),
  // y = v, z = w: det J = x'(u), whose degree-8 Bernstein coefficients are not all
  // positive, so only subdivision can prove it.
  SplineVolume v;
  for (int d = 0; d < 3; ++d) v.basis[size_t(d)] = knots(3, {});
  const double X[4] = {0, 1.0 / 3, 1.0 / 3 - 0.3, 2.0 / 3 - 0.3};
  v.control_points.resize(64, 3);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) v.control_points.row(v.index(i, j, k)) << X[i], j / 3.0, k / 3.0;
  const JacobianCertificate c = certify_jacobian(v);
  EXPECT_EQ(c.status, "certified");
  EXPECT_EQ(c.subdivided_elements, 1);
  EXPECT_GT(c.min_det_bound, 0);
  EXPECT_LE(c.min_det_bound, 0.05 + 1e-12);
  CertifyConfig no_split;
  no_split.max_depth = 0;
  EXPECT_EQ(certify_jacobian(v, no_split).status, "undecided");
}

TEST(Certify, SubdivisionDecidesWhatCoarseCoefficientsCannot) {
  // A strongly curved but valid volume: some coarse Bernstein coefficients of
  // det J are negative, so certification needs subdivision; the result must still
  // agree with dense sampling.
  int subdivided = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const SplineVolume v = perturbed_cube(3, 0.2, seed);
    const JacobianCertificate c = certify_jacobian(v);
    const double smin = sampled_min_det(v, 30);
    if (c.status == "certified") {
      EXPECT_GT(smin, 0);
    }
    if (smin <= 0) {
      EXPECT_NE(c.status, "certified");
    }
    if (c.status == "negative") {
      Eigen::Matrix3d J;
      evaluate_jacobian(v, c.negative_point, J);
      EXPECT_LE(J.determinant(), 0);
    }
    EXPECT_LE(c.min_det_bound, smin + 1e-12);
    subdivided += c.subdivided_elements;
  }
  EXPECT_GT(subdivided, 0);
}

TEST(Certify, ScaledJacobianOfAnAffineBoxIsOne) {
  const SplineVolume v = perturbed_cube(3, 0.0, 1);
  double mn, mean;
  scaled_jacobian_gauss(v, mn, mean);
  EXPECT_NEAR(mn, 1.0, 1e-12);
  EXPECT_NEAR(mean, 1.0, 1e-12);
}

TEST(Certify, GaussNodesAreLegendreRoots) {
  const std::vector<double> x = gauss_legendre_nodes(3);
  ASSERT_EQ(x.size(), 3u);
  EXPECT_NEAR(x[0], 0.5 - 0.5 * std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(x[1], 0.5, 1e-15);
  EXPECT_NEAR(x[2], 0.5 + 0.5 * std::sqrt(0.6), 1e-15);
}

TEST(Certify, ExactNurbsQuarterShellIsCertified) {
  // Quarter of a thick cylinder shell, exact with weights (1, 1/sqrt2, 1) along the
  // arc: det J = r * dtheta/du * (r1 - r0) * h > 0, and the rational bound must hold.
  SplineVolume v;
  v.basis[0] = knots(2, {});
  v.basis[1] = knots(1, {});
  v.basis[2] = knots(1, {});
  const double r[2] = {2.0, 1.0}, h = 0.5, s = std::sqrt(0.5);  // v runs inwards: right-handed
  v.control_points.resize(3 * 2 * 2, 3);
  v.weights.resize(12);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j) {
      const double R = r[j];
      v.control_points.row(v.index(0, j, k)) << R, 0, h * k;
      v.control_points.row(v.index(1, j, k)) << R, R, h * k;
      v.control_points.row(v.index(2, j, k)) << 0, R, h * k;
      v.weights[v.index(0, j, k)] = 1;
      v.weights[v.index(1, j, k)] = s;
      v.weights[v.index(2, j, k)] = 1;
    }
  // exactly on the circle
  for (double u : {0.0, 0.3, 0.5, 0.9}) EXPECT_NEAR(evaluate(v, Vec3(u, 0, 0)).head<2>().norm(), 2.0, 1e-14);
  const JacobianCertificate c = certify_jacobian(v);
  EXPECT_EQ(c.status, "certified");
  EXPECT_GT(c.min_det_bound, 0);
  EXPECT_LE(c.min_det_bound, sampled_min_det(v, 20) + 1e-12);
  // Mirror one arc control point through the centre: the map folds.
  SplineVolume bad = v;
  for (int k = 0; k < 2; ++k) bad.control_points.row(bad.index(1, 0, k)) << -1.0, -1.0, h * k;
  EXPECT_NE(certify_jacobian(bad).status, "certified");
}
