#pragma once
// Cut surfaces (docs/config.md, "cuts"): the tet mesh is split along each cut
// disk and the disk's vertices are duplicated, so the sweep field can be solved
// on the cut-open volume with u = 0 on one side of the cut and u = 1 on the
// other (a periodic sweep around a handle, paper Fig. 5).
//
//   CutTets cut_tets(tet, cuts, source)
//     tet: a valid tet mesh (tetrahedralize.h postconditions); cuts: parsed
//     config cuts; source: the config file name for messages.
//     Per cut, in order:
//       1. vertices closer to the plane than a fifth of their smallest incident
//          tet height are moved onto it (no incident tet loses more than a
//          fifth of its volume or flips), so no split makes a sliver;
//       2. the plane section of the mesh (one convex polygon per tet the plane
//          crosses, and the interior faces lying in the plane) is split into
//          connected pieces; the pieces within `radius` of `point` must be
//          exactly one, lie wholly within the radius (so the disk's rim is on the
//          surface and the cut separates) and be a disk (Euler characteristic 1,
//          one boundary loop);
//       3. every tet of that piece is split by the plane into convex pieces,
//          tetrahedralised by coning from their lowest-numbered corner with
//          quadrilateral faces split at their lowest-numbered corner (so shared
//          faces agree between neighbours); every vertex on the disk gets a
//          second copy, the copies on the side the normal points away from
//          keeping the tets there (`low`, u = 0) and the others the rest
//          (`high`, u = 1).
//     The result's boundary_faces are the input surface only (split where the
//     disk meets it); the disk's two sides are faces of one tet each but not
//     listed. Vertices keep their ids (new ones are appended), so input_vertex
//     stays valid; vertex_surface_triangle is set for new vertices on the surface.
//   Throws ConfigError "<source>: cuts[i]: <problem>" when the plane meets the
//   shape nowhere within the radius, when the section there is not one disk,
//   when it reaches beyond the radius (the cut would not separate), or when it
//   crosses an earlier cut.
#include <string>
#include <vector>

#include "field/sweep_config.h"
#include "mesh/meshes.h"

namespace hexsweep {

struct CutSide {
  std::string where;         // "cuts[i]"
  std::vector<int> low, high;  // tet-vertex ids on the disk: u = 0 side, u = 1 side (sorted)
  Eigen::MatrixX3i low_faces;  // the disk's triangles in `low` ids, oriented along the normal
  int split_tets = 0;          // tets of the input split by the plane
  int snapped = 0;             // vertices moved onto the plane
  double area = 0;             // of the disk
};

struct CutTets {
  TetMesh tets;
  std::vector<CutSide> cuts;
};

CutTets cut_tets(const TetMesh& tet, const std::vector<Cut>& cuts, const std::string& source);

}  // namespace hexsweep
