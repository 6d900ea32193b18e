#pragma once
// Two-sided distance between the outer faces of a multipatch and a triangle
// surface (CGAL AABB tree via SurfaceProjector):
//  * patch -> surface: points sampled on every outer face (a grid of
//    `samples` x `samples` per element face) projected onto the surface;
//  * surface -> patch: every surface vertex and triangle centroid to the dense
//    triangulation of the sampled outer faces, then refined by Newton steps on
//    the spline face itself (so the chord error of the triangulation does not count).
#include <vector>

#include "spline/multipatch.h"

namespace hexsweep {

struct DeviationResult {
  double max_abs = 0, rms_abs = 0;       // over both sides' samples
  double patch_to_surface_max = 0, surface_to_patch_max = 0;
  double diagonal = 0;                   // bounding-box diagonal of the surface
  std::vector<double> patch_max, patch_rms;  // absolute, -1 for patches with no outer face
};

// Precondition: multipatch.boundary lists outer faces; surface non-empty.
// At most `max_surface_samples` surface points are used (an even stride over
// vertices then centroids), which bounds the cost on very fine input surfaces.
DeviationResult surface_deviation(const Multipatch& multipatch, const SurfaceMesh& surface, int samples = 4,
                                  int max_surface_samples = 200000);

}  // namespace hexsweep
