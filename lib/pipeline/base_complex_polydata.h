#pragma once
// base_complex.vtp content: the singular edges (kind 0, with their valence) and
// the 12 edges of every block (kind 1, polylines along the block grid), for
// ParaView. Points are the hex mesh vertices the lines use (nothing else), with
// point data `mesh_vertex`: the vertex id in the hex mesh.
#include "io/vtk_writer.h"
#include "quality/base_complex.h"

namespace hexsweep {

VtkPolyData base_complex_polydata(const HexMesh& mesh, const BaseComplex& complex);

}  // namespace hexsweep
