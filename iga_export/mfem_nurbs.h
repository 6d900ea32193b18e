#pragma once
// MFEM NURBS meshes ("MFEM NURBS mesh v1.0"): patch topology (elements,
// boundary, explicit edges with knot-vector index and direction, vertex count)
// followed by the per-patch `patches` form, as MFEM's data/*-nurbs.mesh and
// miniapps/nurbs/meshes/*.mesh (docs/formats.md).
#include <string>

#include "spline/multipatch.h"

namespace hexsweep {

// Text of the mesh. Throws OutputError when the multipatch cannot be expressed:
// a patch whose corners coincide, or edge classes whose knot vectors
// (degree, count) differ or whose directions cannot be made consistent.
std::string mfem_nurbs_string(const Multipatch& multipatch, const std::string& path_for_errors = "mfem");
void write_mfem_nurbs_file(const std::string& path, const Multipatch& multipatch);
// The same with the text already built (mfem_nurbs_string of `multipatch`):
// the caller that checked it first does not build it twice.
void write_mfem_nurbs_file(const std::string& path, const Multipatch& multipatch, const std::string& text);

// Reads the `patches` form (controlpoints, controlpoints_homogeneous or
// controlpoints_cartesian) and MFEM's global form (`knotvectors`, `weights`,
// FiniteElementSpace of NURBS nodes, as data/*-nurbs.mesh) with MFEM's own
// DOF numbering (GenerateOffsets / NURBSPatchMap: vertices, edge, face and
// patch interiors with edge and face orientations). Interfaces come from
// shared patch faces (corner vertex ids), boundary from the boundary section
// or, when it is empty, from the faces no other patch shares.
Multipatch read_mfem_nurbs(const std::string& text, const std::string& name);
Multipatch read_mfem_nurbs_file(const std::string& path);

}  // namespace hexsweep
