#pragma once
// VTK XML unstructured grid (.vtu, file version 2.2) of rational Bezier
// hexahedra (cell type 79) from Bezier extraction, so ParaView (>= 5.8) shows
// the exact geometry. Cell data: HigherOrderDegrees (p q r), PatchId; point
// data: RationalWeights, DetJ (det of the Jacobian sampled at the parameter
// point of each Bezier control point). Write only. Binary (appended, zlib)
// by default, ASCII on request (io/vtk_writer.h).
#include <string>

#include "io/vtk_writer.h"
#include "spline/multipatch.h"

namespace hexsweep {

// Offset into a Bezier/Lagrange hexahedron's connectivity of the node with
// lattice coordinates (i,j,k), 0 <= i <= p etc. (VTK >= 9.1 numbering,
// vtkHigherOrderHexahedron::PointIndexFromIJK).
int vtk_hex_point_index(int i, int j, int k, int p, int q, int r);

// The grid written to .vtu: all patches' Bezier elements (e0 fastest per patch).
VtkUnstructuredGrid vtk_bezier_grid(const Multipatch& multipatch);
// Written atomically in `encoding` (default: appended zlib-compressed binary).
void write_vtk_bezier_file(const std::string& path, const Multipatch& multipatch,
                           VtkEncoding encoding = VtkEncoding::zlib);

}  // namespace hexsweep
