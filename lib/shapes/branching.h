#pragma once
// Branching procedural shapes (Y, hand, theta) for the saddle tests: the smooth union
// of capsules, polygonised by marching tetrahedra on a grid. CGAL is not
// linked to this module, so the polygoniser is written here.
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep::shapes {

struct Capsule {
  Vec3 a, b;      // axis end points
  double radius;  // capsule = points within `radius` of segment ab
};

// Closed, manifold, outward-oriented surface of the zero set of the smooth union
//   f(p) = -blend * log(sum_i exp(-(|p - seg_i| - r_i) / blend))
// (f < 0 inside). `cell`: grid spacing; each cube is split into the 6 Kuhn
// tets (conforming across cubes), grid values that are exactly 0 are nudged,
// so the zero set is a PL 2-manifold. Then `smoothing` rounds of Laplacian
// smoothing + Newton projection back onto f = 0 improve triangle shapes; a round
// that would flip a triangle normal by more than 90 degrees is not applied.
SurfaceMesh capsule_union(const std::vector<Capsule>& capsules, double blend, double cell, int smoothing = 5);

// Y shape: stem along z from (0,0,-1.5) to the origin (radius 0.5), two
// branches from the origin to (+-1.3, 0, 1.5) (radius 0.45). The crotch (the
// expected split saddle of a bottom-to-tips sweep) is near (0, 0, 0.7).
SurfaceMesh y_shape(double cell = 0.08);

// Five-armed star in the plane z = 0: a round hub (radius 0.6) and five arms
// (radius 0.3) at 72 degrees, arm k along angle 2 pi k / 5 to length
// star_arm_length(k) = 1.6, 1.9, 1.7, 2.0, 1.8 from the origin.
SurfaceMesh star_shape(double cell = 0.07);
double star_arm_length(int k);

// Hand-like shape: a palm (flattened chain of capsules along z, z in [0, 2]),
// four fingers up from the palm top and a thumb to the side.
SurfaceMesh hand_shape(double cell = 0.08);

// Theta shape (genus 2) in the plane z = 0: a rounded rectangle loop of bars
// (x in [-2, 2], y in [-1.5, 1.5], radius 0.4) with a middle bar along y = 0
// joining its two sides: two holes, each opened by one cut across the top or
// the bottom bar.
SurfaceMesh theta_shape(double cell = 0.08);

}  // namespace hexsweep::shapes
