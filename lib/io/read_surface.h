#pragma once
// Surface readers: OFF, OBJ, STL (ASCII and binary) and PLY (ASCII and binary)
// through OpenMesh's readers, plus the strict checks OpenMesh does not make
// (it silently accepts truncated files and wrong header counts).
#include <string>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// Reads the triangle surface in `path`; the format is chosen by the extension
// (case-insensitive .off .obj .stl .ply) and checked against the file's magic.
// Polygons with more than three corners are fan-triangulated and a note saying
// so is appended to `notes` (when given). Unreferenced vertices are kept (the
// validator reports them). Only reads: geometry checks are validate_surface's.
// Throws InputError(path, problem) for: a missing, unreadable or empty file; an
// unknown extension or wrong magic; a truncated file or header counts that do
// not match the data; face indices out of range or faces with fewer than three
// corners; non-finite coordinates; a mesh with no vertices or no faces.
SurfaceMesh read_surface(const std::string& path, std::vector<std::string>* notes = nullptr);

}  // namespace hexsweep
