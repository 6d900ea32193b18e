#pragma once
// The procedural shapes the robust sweep core is measured on (issue 12), each
// with the sweep config a user would write for it: flat end face to flat end
// face, or tip to tip on round ends. Shared by the tests and
// bench/bench_robust_shapes.
//
//   std::vector<RobustShape> robust_shapes()
//     twisted_bar:   elliptic bar 2:1, twisted 90 degrees, flat ends with a
//                    fillet of 1/20 of its width;
//     finned_tube:   tube ending in a flat fin three times its diameter wide;
//     bulged_tube:   tube with two one-sided bulges the level sets must enter;
//     round_u_tube:  twisted elliptic U-tube with ellipsoidal domes at both ends;
//     capsule:       cylinder with hemispherical ends, swept tip to tip.
#include <string>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep::shapes {

struct RobustShape {
  std::string name;
  SurfaceMesh surface;
  std::string config_json;  // docs/config.md
};

std::vector<RobustShape> robust_shapes();

// One of them by name; throws std::out_of_range for an unknown name.
RobustShape robust_shape(const std::string& name);

}  // namespace hexsweep::shapes

namespace hexsweep::shapes {

// The procedural shapes of the generalized sweep (issue 13), with their configs:
//   y_split:  Y (branching.h), stem bottom -> both tips: one split;
//   y_merge:  the same swept tips -> stem bottom: one merge;
//   trident:  stem with three prongs from one point: a 3-way split;
//   ring:     flat torus swept from one side to the other: a split, then a merge
//             (the two arcs around the hole);
//   hand:     palm and five fingers, wrist -> fingertips: four splits.
std::vector<RobustShape> branching_shapes();

}  // namespace hexsweep::shapes

namespace hexsweep::shapes {

// The procedural shapes of sweeps closed across cuts (issue 15), with configs:
//   theta:        theta_shape (genus 2), one cut across the top bar and one
//                 across the bottom bar, both with u = 0 on their x < 0 side:
//                 the sweep merges at the left side and splits at the right;
//   armed_ring:   flat torus with two stub arms sticking out of its outer
//                 side, cut across the ring between them; one arm's tip a
//                 minimum, the other's a maximum: the loop takes a merge
//                 and a split of equal size.
std::vector<RobustShape> cut_shapes();

}  // namespace hexsweep::shapes
