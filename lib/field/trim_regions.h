#pragma once
// Dirichlet regions that swallow part of the wall, trimmed to their tips.
//
// A sweep ends where its min or max region begins: the level sets close to a
// region hug its boundary. When a region is a shallow cap (a flat end face, a
// small ball at a tip) the last slice lies just below it and the end is capped
// or padded cleanly. When the region bulges far beyond the disk its rim spans
// (a ball larger than the protrusion it sits on: the hemisphere of a fingertip
// plus a band of the finger's wall), the sweep stops at the band's foot and a
// single end layer must fill a dome taller than it is wide: its hexes fold.
//
//   trim_bulging_regions(tet, region, trigger, target, trims)
//     region: tet-vertex ids of one min or max set (sorted). Per connected
//       patch of it on the tet mesh's boundary (tet.boundary_faces), with
//       A = the area of its triangles and a = the rms distance of its rim
//       vertices from their centroid within their best-fit plane, the
//       bulge is A / (pi a^2): 1 for a flat disk, 2 for a hemisphere, more
//       when wall is included. A patch with bulge > trigger is replaced by its
//       largest outer cap (the vertices beyond a plane parallel to the rim's,
//       connected to the patch's outermost vertex) whose bulge is at most
//       `target`; other patches and vertices off the boundary are kept.
//       What the cap leaves out must be wall: where it holds another lobe
//       (outward-facing surface, within 30 degrees of the rim's normal, over
//       more than half the first cap's area), that lobe gets its own cap at
//       its outermost vertex, and so on (at most 8 caps per patch; only
//       surface reaching to within 1.5 rim radii of the first tip counts).
//     Returns the kept vertices, sorted; `trims` (optional) gets one entry per
//     trimmed patch.
// Preconditions: tet.boundary_faces index tet.V; trigger >= target >= 1.
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

struct RegionTrim {
  Vec3 centre = Vec3::Zero();  // centroid of the patch's rim before trimming
  double bulge_before = 0, bulge_after = 0;
  int vertices_before = 0, vertices_after = 0;
  int caps = 1;  // lobes of the patch, one cap each
};

std::vector<int> trim_bulging_regions(const TetMesh& tet, const std::vector<int>& region, double trigger,
                                      double target, std::vector<RegionTrim>* trims = nullptr);

}  // namespace hexsweep
