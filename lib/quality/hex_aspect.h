#pragma once
// Hex aspect ratio as Verdict defines it ("aspect ratio" of a hex: the largest
// ratio between the lengths of the three principal axes at the hex centre,
// X1 = (p1 - p0) + (p2 - p3) + (p5 - p4) + (p6 - p7), and so on); 1 for a cube,
// large for a slab or a needle. The scaled Jacobian does not see it: a hex
// 10 x 1 x 1 has scaled Jacobian 1.
//
// Also the hex edge ratio as Verdict's manual defines it, longest over
// shortest of the 12 edges (python3-vtk9's vtkMeshQuality EdgeRatio returns
// less on some hexes, as if it skipped edges; the definition is kept): it
// sees what the aspect ratio averages away, one edge collapsed to a point
// (the axes are sums of four edges each).
//
//   double hex_aspect_ratio(p)        p: the 8 VTK-ordered corners
//   double hex_edge_ratio(p)
//   AspectSummary summarize_aspect(mesh)   mean / max over all hexes
// A hex with a zero-length axis has aspect ratio +infinity (it is counted in
// `degenerate` and left out of the mean); a zero-length edge gives edge ratio
// +infinity.
#include "mesh/meshes.h"

namespace hexsweep {

double hex_aspect_ratio(const Vec3* p);
double hex_edge_ratio(const Vec3* p);

struct AspectSummary {
  double mean = 0, max = 0;  // aspect ratio
  int degenerate = 0;
  double edge_ratio_max = 0;
};

AspectSummary summarize_aspect(const HexMesh& mesh);

}  // namespace hexsweep
