#pragma once
// Internal to lib/io: the per-format hex readers behind read_hex_mesh. Each
// gets the whole file content and returns the cells in VTK order, unchecked
// beyond the format itself; read_hex_mesh does the common checks.
#include <string>

#include "mesh/meshes.h"

namespace hexsweep::detail {

HexMesh read_hex_medit(const std::string& path, const std::string& text);
HexMesh read_hex_vtk_legacy(const std::string& path, const std::string& text);
HexMesh read_hex_vtu(const std::string& path, const std::string& text);

}  // namespace hexsweep::detail
