#pragma once
#include "quality/base_complex.h"

namespace hexsweep {

// Base complex of a conforming hex mesh (DESIGN.md). Preconditions: every hex
// has 8 distinct vertices; the mesh is conforming (faces shared by at most two
// hexes). Throws InputError("mesh", ...) for non-conforming meshes.
BaseComplex compute_base_complex(const HexMesh& mesh);

// The same with sheets forced through `seam_faces` (quads of mesh vertex ids,
// any order), grown like any sheet: a closed sweep's cut (sweep/closed_sweep.h)
// stays a block boundary there instead of wherever a ring block closes up.
// Each forced sheet counts in seam_sheets. Quads that are not interior faces of
// the mesh are ignored.
BaseComplex compute_base_complex(const HexMesh& mesh, const Eigen::MatrixX4i& seam_faces);

}  // namespace hexsweep
