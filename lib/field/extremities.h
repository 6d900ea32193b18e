#pragma once
// The protrusions of a closed surface (fingers, ears, legs, tails, horns),
// found from the surface alone, for the automatic sweep design
// (sweep/automatic_candidates.h): the minimum goes on one extremity, the
// maxima on the others, so dead-end bulges become branches of the sweep.
//
//   find_extremities(surface, options) -> Extremities
//     On the largest connected component of `surface` (by vertex count):
//     f = the mean geodesic distance (Dijkstra along edges) to
//     options.samples farthest-point samples, the first two being the ends
//     of the geodesic diameter D. The extremities are the local maxima of f
//     whose persistence (0-dimensional, of the superlevel sets of f: the
//     peak's height above the saddle where its region joins a higher one)
//     is at least options.min_prominence x D, plus the global maximum
//     (persistence max f - min f). A finger's tip stands about its length
//     above the palm; a bump stands its small height and is ignored.
//     Each extremity's region is the geodesic disk around its tip of radius
//     clamp(options.region_fraction x persistence, floor, options.max_region
//     x D), floor = options.min_region (0: 2 x the mean edge length): a
//     quarter of a protrusion's length stays on its tip (it never reaches the
//     saddle where the protrusion starts), and the region is never so small
//     that it is a point source; then at most options.apart x the geodesic
//     distance (along edges) to the nearest other tip, so no two regions meet.
//   Order: decreasing persistence (ties: vertex id).
//
// Inputs: a closed, manifold surface (validated). Degenerate input (no
// vertex, no edge) gives no extremity.
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

struct ExtremityOptions {
  double min_prominence = 0.06;   // of the geodesic diameter
  double region_fraction = 0.25;  // of the extremity's persistence
  double max_region = 0.05;       // of the geodesic diameter
  int samples = 12;               // farthest-point samples of the mean distance
  // Smallest region radius in model units (0: 2 x the surface's mean edge
  // length). The pipeline passes 2 x the tet mesh's mean boundary edge: the
  // regions are selected on that finer surface, and a coarse input (a CAD
  // part's long triangles) would otherwise make them huge.
  double min_region = 0;
  double apart = 0.4;  // of the geodesic distance to the nearest other tip
};

struct Extremity {
  int vertex = -1;  // vertex of `surface` at the tip
  Vec3 tip = Vec3::Zero();
  double persistence = 0;  // model units (geodesic)
  double radius = 0;       // geodesic radius of its region, model units
};

struct Extremities {
  std::vector<Extremity> tips;
  double diameter = 0;  // geodesic diameter D of the component, model units
  int candidates = 0;   // local maxima of f before the persistence threshold
};

Extremities find_extremities(const SurfaceMesh& surface, const ExtremityOptions& options = {});

}  // namespace hexsweep
