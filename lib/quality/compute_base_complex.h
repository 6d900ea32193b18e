#pragma once
#include "quality/base_complex.h"

namespace hexsweep {

// Base complex of a conforming hex mesh (DESIGN.md). Preconditions: every hex
// has 8 distinct vertices; the mesh is conforming (faces shared by at most two
// hexes). Throws InputError("mesh", ...) for non-conforming meshes.
BaseComplex compute_base_complex(const HexMesh& mesh);

}  // namespace hexsweep
