#pragma once
// Surface writers: OFF or OBJ (chosen by the extension), 17 significant digits
// so read_surface(write_surface(m)) gives back exactly the same doubles.
#include <string>

#include "mesh/meshes.h"

namespace hexsweep {

// Writes `mesh` to `path` (.off or .obj, case-insensitive) atomically.
// Throws OutputError for another extension or when the file cannot be written.
void write_surface(const std::string& path, const SurfaceMesh& mesh);

}  // namespace hexsweep
