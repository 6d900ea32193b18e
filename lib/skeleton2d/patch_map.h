#pragma once
// Floater mean value map of a four-sided patch onto a rectangle (paper §6).
//
// The patch is the simple CCW polygon formed by four side polylines (side k runs
// from corner k to corner k+1, consecutive sides share their end points). It
// goes to the rectangle [0,W] x [0,H]: side 0 to the bottom (0,0)->(W,0), side 1
// to the right (W,0)->(W,H), side 2 to the top (W,H)->(0,H), side 3 to the left,
// each side by chord length. The patch is triangulated (CGAL constrained
// Delaunay of resampled sides plus a lattice of interior points; edges joining
// two vertices of the same side are split, so the map is one-to-one by
// Floater's theorem), interior vertices get mean value coordinates, and the
// interior integer grid points (i, j), 0 < i < W, 0 < j < H, are mapped back to
// the patch by barycentric interpolation in the image triangle holding them.
//
//   Eigen::MatrixX2d map_patch_grid(sides, W, H, spacing, stats)
//   Returns (W-1)(H-1) rows, row (j-1)(W-1) + (i-1) = uv of grid point (i, j).
//   spacing: target triangle edge in uv (<= 0: chosen from the perimeter).
#include <array>

#include "mesh/meshes.h"

namespace hexsweep {

struct PatchMapStats {
  int triangles = 0;
  int interior_vertices = 0;
  int flipped_image_triangles = 0;  // should be 0 (bijective map)
  int unlocated_points = 0;         // grid points placed by the nearest-triangle fallback
};

Eigen::MatrixX2d map_patch_grid(const std::array<Eigen::MatrixX2d, 4>& sides, int W, int H, double spacing,
                                PatchMapStats* stats = nullptr);

}  // namespace hexsweep
