// Every volume our readers return passes the spline stage's check_volume (the
// precondition of evaluate/evaluate_jacobian and certify_jacobian, which
// `hexsweep check` and the VTK writer call).
#include <gtest/gtest.h>

#include "iga_export/multipatch_io.h"
#include "iga_test_shapes.h"
#include "spline/spline_eval.h"

using namespace hexsweep;

TEST(Evaluator, ReadVolumesPassSplineCheck) {
  const Multipatch mp = test::ogrid_cylinder(true);
  for (const char* ext : {".xml", ".mfem", ".txt", ".h5"}) {
    const std::string path = test::temp_path(std::string("eval") + ext);
    write_multipatch(path, mp);
    for (const SplineVolume& v : read_multipatch(path).patches) EXPECT_NO_THROW(check_volume(v)) << ext;
  }
}
