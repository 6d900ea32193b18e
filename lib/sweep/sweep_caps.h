#pragma once
// Closing the ends of a sweep (paper §6). The level sets stop short of the
// extremes of u: at a minimum or maximum that is a surface region the region
// itself is the level set u = u_min, and the first slice lies a little above
// it; at a point extremum the surface beyond the last slice is a small dome.
// Either way the end layout is carried onto "the surface beyond it": every
// interior layout vertex travels along the end's mean sweep direction (the
// mean of the vertex motions from the neighbour layout to the end layout; one
// direction for all, so no two rays cross) until the ray leaves the volume,
// which lands on the region or the dome; boundary vertices, already on the
// surface, move by the travel of their inner neighbour along it and are
// projected back onto the surface.
// The carried layout becomes the new end of the chain, so the hex layers reach
// the surface: thin gaps merge into the first/last layer, thick domes get as
// many layers as arc-length resampling gives them. No gap, no sliver.
#include <vector>

#include "geometry/surface_projector.h"
#include "skeleton2d/slice_layout.h"

namespace hexsweep {

struct CapResult {
  SliceLayout layout;      // the end layout carried onto the surface
  double mean_travel = 0;  // mean vertex displacement from `end`
  double max_travel = 0;
  int ray_misses = 0;      // interior vertices whose ray found no exit (closest point used)
};

// `end` is the first (or last) layout of the chain, `neighbour` the one next to
// it, so the sweep leaves the volume in the direction neighbour -> end.
// Preconditions: same numbering; `projector` built on the closed input surface
// enclosing both layouts.
CapResult cap_layout(const SliceLayout& end, const SliceLayout& neighbour, const SurfaceProjector& projector);

// Where each ray origins[i] + t dirs[i] (t >= 0, dirs unit) first meets the
// surface (brute force over the triangles near the origins' box, in parallel);
// a ray that meets none gets the closest surface point and counts in `misses`.
std::vector<Vec3> first_exits(const std::vector<Vec3>& origins, const std::vector<Vec3>& dirs,
                              const SurfaceProjector& projector, int* misses = nullptr);

}  // namespace hexsweep
