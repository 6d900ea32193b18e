#pragma once
// VTK XML unstructured grid (.vtu, file version 2.2) of rational Bezier
// hexahedra (cell type 79) from Bezier extraction, so ParaView (>= 5.8) shows
// the exact geometry. Cell data: HigherOrderDegrees (p q r), PatchId; point
// data: RationalWeights, DetJ (det of the Jacobian sampled at the parameter
// point of each Bezier control point). Write only.
#include <string>

#include "spline/multipatch.h"

namespace hexsweep {

// Offset into a Bezier/Lagrange hexahedron's connectivity of the node with
// lattice coordinates (i,j,k), 0 <= i <= p etc. (VTK >= 9.1 numbering,
// vtkHigherOrderHexahedron::PointIndexFromIJK).
int vtk_hex_point_index(int i, int j, int k, int p, int q, int r);

std::string vtk_bezier_string(const Multipatch& multipatch);
void write_vtk_bezier_file(const std::string& path, const Multipatch& multipatch);

}  // namespace hexsweep
