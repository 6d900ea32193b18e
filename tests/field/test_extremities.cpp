// Extremity detection (field/extremities.h) on procedural shapes whose
// protrusions are known: the detected tips are exactly the arm tips, bumps
// are ignored, a cylinder and a box have exactly their two ends.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "field/constraints.h"
#include "field/extremities.h"
#include "shapes/branching.h"
#include "shapes/procedural.h"
#include "shapes/robust_shapes.h"

using namespace hexsweep;

namespace {

// The round end of an arm: the hemisphere of radius r around the axis end b
// of a capsule a-b.
struct ArmEnd {
  Vec3 a, b;
  double r;
  // On the end cap: beyond the cap's base plane, within 0.1 of the sphere
  // (the smooth union and the polygoniser move the surface slightly).
  bool holds(const Vec3& p) const {
    return (p - b).dot((b - a).normalized()) > 0.3 * r && std::abs((p - b).norm() - r) < 0.1;
  }
};

// Every arm end holds exactly one detected extremity, and there is no other.
void expect_tips(const Extremities& e, const std::vector<ArmEnd>& expected) {
  for (const Extremity& x : e.tips)
    std::cout << "  tip " << x.tip.transpose() << " persistence " << x.persistence << " region " << x.radius
              << "\n";
  ASSERT_EQ(e.tips.size(), expected.size());
  std::vector<int> matched(expected.size(), 0);
  for (const Extremity& x : e.tips) {
    int hits = 0;
    for (size_t k = 0; k < expected.size(); ++k)
      if (expected[k].holds(x.tip)) ++hits, ++matched[k];
    EXPECT_EQ(hits, 1) << "extremity at " << x.tip.transpose() << " (persistence " << x.persistence << ")";
  }
  for (size_t k = 0; k < expected.size(); ++k)
    EXPECT_EQ(matched[k], 1) << "arm end " << expected[k].b.transpose();
}

TEST(Extremities, YShapeHasItsThreeEnds) {
  const Extremities e = find_extremities(shapes::y_shape(0.08));
  expect_tips(e, {{Vec3::Zero(), Vec3(0, 0, -1.5), 0.5},
                  {Vec3::Zero(), Vec3(1.3, 0, 1.5), 0.45},
                  {Vec3::Zero(), Vec3(-1.3, 0, 1.5), 0.45}});
  // Regions stay on their tips: well under the arm's length, at least a couple of edges.
  for (const Extremity& x : e.tips) {
    EXPECT_GT(x.radius, 0.1);
    EXPECT_LT(x.radius, 0.05 * e.diameter + 1e-12);
  }
}

// The region floor (options.min_region; the pipeline passes two tet-boundary
// edges) is what it says, and no region reaches more than options.apart of
// the way to the nearest other tip, however large the floor: on CGAL's
// coarse tripod two input edges were half its geodesic diameter, min and max
// overlapped and every extremity design failed.
TEST(Extremities, RegionsKeepTheirFloorAndNeverMeet) {
  const SurfaceMesh y = shapes::y_shape(0.08);
  ExtremityOptions o;
  o.min_region = 0.3;
  const Extremities floored = find_extremities(y, o);
  ASSERT_EQ(floored.tips.size(), 3u);
  for (const Extremity& x : floored.tips) EXPECT_NEAR(x.radius, 0.3, 1e-12);
  o.min_region = 10;  // larger than the Y
  const Extremities e = find_extremities(y, o);
  ASSERT_EQ(e.tips.size(), 3u);
  for (size_t i = 0; i < e.tips.size(); ++i) {
    const std::vector<double> d = surface_edge_distances(y, {e.tips[i].vertex});
    double nearest = 1e300;
    for (size_t j = 0; j < e.tips.size(); ++j)
      if (j != i) nearest = std::min(nearest, d[size_t(e.tips[j].vertex)]);
    EXPECT_NEAR(e.tips[i].radius, o.apart * nearest, 1e-9 * nearest);
  }
}

TEST(Extremities, TridentHasItsFourEnds) {
  const Extremities e = find_extremities(shapes::branching_shapes()[2].surface);
  expect_tips(e, {{Vec3::Zero(), Vec3(0, 0, -1.5), 0.55},
                  {Vec3::Zero(), Vec3(1.4, 0, 1.4), 0.4},
                  {Vec3::Zero(), Vec3(0, 0, 1.6), 0.4},
                  {Vec3::Zero(), Vec3(-1.4, 0, 1.4), 0.4}});
}

TEST(Extremities, HandHasWristFingersAndThumb) {
  // hand_shape's capsules (shapes/branching.cpp): wrist, thumb, four fingers.
  std::vector<ArmEnd> ends = {{Vec3(0, 0, 0), Vec3(0, 0, -1.0), 0.55},
                              {Vec3(-0.9, 0, 0.9), Vec3(-2.2, 0, 2.0), 0.27}};
  const double fx[4] = {-0.9, -0.3, 0.3, 0.9}, len[4] = {1.6, 2.0, 1.9, 1.4};
  for (int i = 0; i < 4; ++i) ends.push_back({Vec3(fx[i], 0, 2.0), Vec3(fx[i] * 1.3, 0, 2.0 + len[i]), 0.24});
  const Extremities e = find_extremities(shapes::hand_shape(0.07));
  expect_tips(e, ends);
  // Each region stays on its finger: under a third of the finger's length.
  for (const Extremity& x : e.tips) EXPECT_LT(x.radius, 0.55);
}

TEST(Extremities, FiveArmedStarHasItsFiveTips) {
  // Five arms of unequal length in a plane, 72 degrees apart, from a round hub.
  std::vector<ArmEnd> ends;
  for (int k = 0; k < 5; ++k) {
    const double phi = 2 * M_PI * k / 5;
    ends.push_back({Vec3::Zero(), shapes::star_arm_length(k) * Vec3(std::cos(phi), std::sin(phi), 0), 0.3});
  }
  expect_tips(find_extremities(shapes::star_shape()), ends);
}

TEST(Extremities, UTubeHasItsTwoLegEnds) {
  // Legs along y from y = 0 to the bend at y = 3, at x = -2 and x = 2 (flat ends).
  const SurfaceMesh u = shapes::u_tube(2.0, 0.8, 3.0);
  const Extremities e = find_extremities(u);
  ASSERT_EQ(e.tips.size(), 2u);
  for (const Extremity& x : e.tips) {
    EXPECT_LT(x.tip.y(), 0.8) << "an extremity off the leg ends: " << x.tip.transpose();
    EXPECT_NEAR(std::abs(x.tip.x()), 2.0, 0.81);
  }
  EXPECT_LT(e.tips[0].tip.x() * e.tips[1].tip.x(), 0) << "not one per leg";
}

TEST(Extremities, CylinderAndBoxHaveExactlyTwo) {
  for (const SurfaceMesh& s : {shapes::cylinder(1.0, 4.0, 32), shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6),
                               shapes::box(Vec3::Zero(), Vec3(1, 1, 1), 8)}) {
    const Extremities e = find_extremities(s);
    ASSERT_EQ(e.tips.size(), 2u);
    // The two ends of the geodesic diameter, on opposite ends of the long axis.
    const double length = (s.V.colwise().maxCoeff() - s.V.colwise().minCoeff()).maxCoeff();
    EXPECT_GT((e.tips[0].tip - e.tips[1].tip).norm(), 0.9 * length);
    EXPECT_GE(e.diameter, length);
  }
}

TEST(Extremities, BumpsAreIgnored) {
  // A capsule with eight round bumps 0.2 high on its side: only its two ends count.
  std::vector<shapes::Capsule> c = {{Vec3(0, 0, -2), Vec3(0, 0, 2), 0.7}};
  for (int k = 0; k < 8; ++k) {
    const double phi = 0.8 * k, z = -1.5 + 3.0 * k / 7.0;
    const Vec3 p(0.7 * std::cos(phi), 0.7 * std::sin(phi), z);
    c.push_back({p, p, 0.2});
  }
  const SurfaceMesh bumpy = shapes::capsule_union(c, 0.05, 0.08);
  const Extremities e = find_extremities(bumpy);
  EXPECT_GT(e.candidates, 2) << "the bumps should be local maxima of the distance, below the threshold";
  expect_tips(e, {{Vec3(0, 0, 0), Vec3(0, 0, -2), 0.7}, {Vec3(0, 0, 0), Vec3(0, 0, 2), 0.7}});
}

TEST(Extremities, DegenerateInputGivesNone) { EXPECT_TRUE(find_extremities(SurfaceMesh{}).tips.empty()); }

}  // namespace
