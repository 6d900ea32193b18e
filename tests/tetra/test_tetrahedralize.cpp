#include <gtest/gtest.h>

#include "shapes/procedural.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

TEST(Tetrahedralize, CylinderTetsArePositiveAndFillTheVolume) {
  const SurfaceMesh s = shapes::cylinder(1.0, 4.0, 24);
  const TetMesh m = tetrahedralize(s);
  ASSERT_GT(m.T.rows(), 100);
  double vol = 0;
  for (Eigen::Index t = 0; t < m.T.rows(); ++t) {
    const double v = tet_volume(m.V.row(m.T(t, 0)), m.V.row(m.T(t, 1)), m.V.row(m.T(t, 2)), m.V.row(m.T(t, 3)));
    ASSERT_GT(v, 0.0);
    vol += v;
  }
  EXPECT_NEAR(vol, enclosed_volume(s), 1e-9 * enclosed_volume(s));
  for (Eigen::Index i = 0; i < s.V.rows(); ++i)
    EXPECT_EQ((m.V.row(m.input_vertex[i]) - s.V.row(i)).norm(), 0.0);
}
