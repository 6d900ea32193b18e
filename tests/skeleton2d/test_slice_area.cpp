// The default cell size's statistic (skeleton2d/build_layouts.h,
// median_slice_area) and the layout size guard (layout_topology): degenerate
// components neither set the cell size nor make a layout that cannot exist.
#include <gtest/gtest.h>

#include "mesh/error.h"
#include "skeleton2d/build_layouts.h"
#include "skeleton2d/layout_topology.h"

namespace hexsweep {
namespace {

// A square of side s in the plane z = 0 (two triangles).
SliceComponent square(double s) {
  SliceComponent c;
  c.V.resize(4, 3);
  c.V << 0, 0, 0, s, 0, 0, s, s, 0, 0, s, 0;
  c.F.resize(2, 3);
  c.F << 0, 1, 2, 0, 2, 3;
  return c;
}

TEST(MedianSliceArea, DegenerateComponentsDoNotCount) {
  // Three real sections (areas 1, 4, 9) and five slivers of side 1e-6 (as on
  // CGAL's repaired camel): the median of all would be 1e-12.
  std::vector<SliceComponent> slices = {square(1), square(2), square(3)};
  for (int i = 0; i < 5; ++i) slices.push_back(square(1e-6));
  EXPECT_NEAR(slice_area(slices.back()), 1e-12, 1e-24);
  EXPECT_DOUBLE_EQ(median_slice_area(slices), 4.0);
  // Small but real sections (a tip, 1e-4 of the largest) still count.
  std::vector<SliceComponent> tips = {square(1), square(0.01), square(0.01), square(0.01)};
  EXPECT_DOUBLE_EQ(median_slice_area(tips), slice_area(square(0.01)));
  EXPECT_EQ(median_slice_area({}), 0.0);
}

TEST(LayoutTopology, ResolutionBeyondAnyMeshIsATopologyError) {
  EXPECT_THROW(layout_topology(LayoutResolution{22190, 59387, 7362}), TopologyError);
  EXPECT_THROW(layout_topology(LayoutResolution{0, 4, 2}), ConfigError);
  EXPECT_EQ(layout_topology(LayoutResolution{4, 4, 2}).vertex_count, 25 + 2 * 16);
}

}  // namespace
}  // namespace hexsweep
