// Our small evaluator (iga_export/volume_eval.h, used by check and the VTK
// DetJ samples) against the spline stage's (lib/spline/spline_eval.h): same
// points and Jacobians on rational, reoriented patches; and every volume our
// readers return passes the spline stage's check_volume (the precondition of
// certify_jacobian, which `hexsweep check` calls).
#include <gtest/gtest.h>

#include <random>

#include "iga_export/multipatch_io.h"
#include "iga_export/volume_eval.h"
#include "iga_test_shapes.h"
#include "spline/spline_eval.h"

using namespace hexsweep;

TEST(Evaluator, AgreesWithSplineStage) {
  const Multipatch mp = test::ogrid_cylinder(true);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  double worst_x = 0, worst_j = 0;
  for (const SplineVolume& v : mp.patches)
    for (int s = 0; s < 200; ++s) {
      Vec3 t(u(rng), u(rng), u(rng));
      if (s < 8) t = Vec3(s & 1, (s >> 1) & 1, s >> 2);  // corners: the end-of-domain spans
      const Vec3 uvw = iga::domain_lower(v) + t.cwiseProduct(iga::domain_upper(v) - iga::domain_lower(v));
      const iga::VolumeSample ours = iga::evaluate_volume(v, uvw);
      Eigen::Matrix3d J;
      const Vec3 x = evaluate_jacobian(v, uvw, J);
      worst_x = std::max(worst_x, (ours.x - x).norm());
      worst_j = std::max(worst_j, (ours.jacobian - J).norm() / std::max(1.0, J.norm()));
    }
  EXPECT_LE(worst_x, 1e-14);
  EXPECT_LE(worst_j, 1e-13);
}

TEST(Evaluator, ReadVolumesPassSplineCheck) {
  const Multipatch mp = test::ogrid_cylinder(true);
  for (const char* ext : {".xml", ".mfem", ".txt", ".h5"}) {
    const std::string path = test::temp_path(std::string("eval") + ext);
    write_multipatch(path, mp);
    for (const SplineVolume& v : read_multipatch(path).patches) EXPECT_NO_THROW(check_volume(v)) << ext;
  }
}
