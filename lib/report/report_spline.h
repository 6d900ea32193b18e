#pragma once
// Report pieces of a multipatch spline volume (for `hexsweep check FILE.xml|.mfem|.txt|.h5`
// and `hexsweep run`): the pictures the page draws and where each patch is worst.
#include "report/report_pictures.h"
#include "report/run_report.h"
#include "spline/multipatch.h"

namespace hexsweep {

// Outer faces of the patches as quads for the pictures and the 3D view.
// Inputs:
//   mp         multipatch (valid volumes); outer faces are mp.boundary, or every
//              side of every patch when the file has no topology
//   max_quads  budget: each outer face is sampled on an n x n parameter grid
//              with n = floor(sqrt(max_quads / faces)) clamped to [2, 24]
// Output: welded vertices, quads oriented outwards for right-handed patches,
// quad_block = patch id, quad_value = scaled Jacobian at the quad's centre
// (on the face), block_edges = the 12 edges of every patch (shared ones
// once), singular_edges = patch edges of the multipatch's base complex with
// valence != 4 inside or != 2 on the boundary (none when there is no topology).
ReportPictures report_pictures_from_multipatch(const Multipatch& mp, int max_quads = 20000);

// Where det J is smallest on a patch: the minimum over an (n+1)^3 uniform
// grid of parameters (evaluated with the spline itself).
WorstPoint min_det_point(const SplineVolume& volume, int n = 8);

// A parameter point with its value (e.g. certify's det J <= 0 witness) as a WorstPoint.
WorstPoint worst_point_at(const SplineVolume& volume, const Vec3& parameter, double value,
                          const std::string& what);

// Fills worst_point of every entry of `patches` whose status is not "certified":
// the witness of mp.quality[i] for "negative", otherwise min_det_point.
// Entry ids index mp.patches.
void add_worst_points(const Multipatch& mp, PatchesReport& patches);

}  // namespace hexsweep
