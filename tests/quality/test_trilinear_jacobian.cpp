// The trilinear det J test (quality/trilinear_jacobian.h): its 27 Bernstein
// coefficients against the spline module's exact Bernstein product for a
// degree-1 Bezier element, its soundness against dense sampling, and a hex
// that is valid at every corner but folds inside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "optimize/hex_objective.h"
#include "quality/trilinear_jacobian.h"
#include "spline/certify_jacobian.h"

using namespace hexsweep;

namespace {

const Vec3 kCube[8] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                       Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};

// det J of the trilinear map at (u, v, w), from the shape function derivatives.
double det_at(const Vec3* p, double u, double v, double w) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 8; ++k) {
    const Vec3& r = kCube[k];
    const double fu = r.x() > 0 ? u : 1 - u, fv = r.y() > 0 ? v : 1 - v, fw = r.z() > 0 ? w : 1 - w;
    const double su = r.x() > 0 ? 1 : -1, sv = r.y() > 0 ? 1 : -1, sw = r.z() > 0 ? 1 : -1;
    J.col(0) += su * fv * fw * p[k];
    J.col(1) += fu * sv * fw * p[k];
    J.col(2) += fu * fv * sw * p[k];
  }
  return J.determinant();
}

double sampled_min(const Vec3* p, int n) {
  double m = 1e300;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) m = std::min(m, det_at(p, double(i) / n, double(j) / n, double(k) / n));
  return m;
}

void perturbed_cube(std::mt19937& rng, double amplitude, Vec3 (&p)[8]) {
  std::uniform_real_distribution<double> d(-amplitude, amplitude);
  for (int k = 0; k < 8; ++k) p[k] = kCube[k] + Vec3(d(rng), d(rng), d(rng));
}

}  // namespace

TEST(TrilinearJacobian, AffineHexesHaveConstantDeterminant) {
  Vec3 p[8];
  for (int k = 0; k < 8; ++k) p[k] = kCube[k];
  EXPECT_NEAR(trilinear_jacobian_bernstein_min(p), 1.0, 1e-14);
  Eigen::Matrix3d A;
  A << 2, 0.5, 0.1, -0.3, 1, 0.2, 0.4, 0.1, 3;  // det > 0
  for (int k = 0; k < 8; ++k) p[k] = A * kCube[k] + Vec3(5, -2, 1);
  EXPECT_NEAR(trilinear_jacobian_bernstein_min(p), 1.0, 1e-12);
  EXPECT_TRUE(trilinear_jacobian_certified(p));
  // Mirrored: det J < 0 everywhere.
  for (int k = 0; k < 8; ++k) p[k] = Vec3(-kCube[k].x(), kCube[k].y(), kCube[k].z());
  EXPECT_NEAR(trilinear_jacobian_bernstein_min(p), -1.0, 1e-14);
  EXPECT_FALSE(trilinear_jacobian_certified(p));
}

// The 27 coefficients are those of the exact Bernstein product the patch
// certifier forms for a degree-1 element (spline/certify_jacobian.h), up to
// the common factor the relative minimum removes.
TEST(TrilinearJacobian, MinimumCoefficientMatchesTheCertifiersBernsteinForm) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 p[8];
    perturbed_cube(rng, 0.35, p);
    BezierElement el;
    el.degree = {1, 1, 1};
    el.net.resize(8, 3);
    for (int k = 0; k < 8; ++k) {
      const Vec3& r = kCube[k];
      el.net.row(el.index(int(r.x()), int(r.y()), int(r.z()))) = p[k].transpose();
    }
    double sp = 1, sn = 1;
    const Bernstein3 D = element_jacobian_determinant(el, sp, sn);
    ASSERT_EQ(D.c.size(), 27u);
    double lo = 1e300, big = 0;
    for (double c : D.c) lo = std::min(lo, c), big = std::max(big, std::abs(c));
    EXPECT_NEAR(trilinear_jacobian_bernstein_min(p), lo / big, 1e-12) << "trial " << trial;
  }
}

// A certified hex has no non-positive det J anywhere (sampled on 11^3 points).
TEST(TrilinearJacobian, CertifiedHexesArePositiveEverywhere) {
  std::mt19937 rng(11);
  int certified = 0, rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Vec3 p[8];
    perturbed_cube(rng, 0.45, p);
    if (trilinear_jacobian_certified(p)) {
      ++certified;
      EXPECT_GT(sampled_min(p, 10), 0) << "trial " << trial;
    } else {
      ++rejected;
    }
  }
  // Both kinds occur at this amplitude, so the test sees each.
  EXPECT_GT(certified, 50);
  EXPECT_GT(rejected, 10);
}

// Positive scaled Jacobian at all 8 corners, yet det J < 0 inside: what the
// corner measure cannot see, and what made patches of CGAL's pipe uncertifiable.
TEST(TrilinearJacobian, SeesAFoldThatTheCornersMiss) {
  const Vec3 p[8] = {Vec3(0.377, -0.17, -0.246), Vec3(1.252, 0.249, 0.079), Vec3(0.663, 0.884, -0.064),
                     Vec3(-0.163, 0.86, -0.31),  Vec3(0.316, 0.365, 1.128), Vec3(0.61, -0.242, 0.715),
                     Vec3(0.76, 0.724, 0.876),   Vec3(-0.292, 1.384, 0.695)};
  ASSERT_GT(hex_quality(p), 0);      // valid at every corner
  ASSERT_LT(sampled_min(p, 20), 0);  // folded inside
  EXPECT_FALSE(trilinear_jacobian_certified(p));
  EXPECT_LT(trilinear_jacobian_bernstein_min(p), 0);
}
