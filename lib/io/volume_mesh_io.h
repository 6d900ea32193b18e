#pragma once
// Tet and hex mesh files: MEDIT .mesh (HexaLab, Gmsh, MMG) and VTK XML .vtu
// (ParaView) for writing; .mesh, legacy .vtk and .vtu for reading hex meshes
// made by other tools. Node orders are converted at this boundary: in memory
// hexes are always VTK-ordered (mesh/meshes.h). docs/mesh-formats.md has the
// exact rules.
#include <string>
#include <vector>

#include "io/vtk_writer.h"
#include "mesh/meshes.h"

namespace hexsweep {

// Writes a tet mesh; the format follows the extension (.vtu or .mesh,
// case-insensitive), atomically. point_data / cell_data rows follow V / T.
// .vtu: all arrays are written. .mesh: MEDIT has no named data; the first
// one-column integer cell array (if any) becomes the tets' reference ids
// (else 0), vertex refs are 1 on the boundary and 0 inside, and the boundary
// faces are written as Triangles whose ref is the input triangle index + 1.
// Throws OutputError for another extension or when the file cannot be written.
// .vtu data arrays are stored in `encoding` (io/vtk_writer.h; default zlib-compressed binary).
void write_tet_mesh(const std::string& path, const TetMesh& mesh, const std::vector<VtkArray>& point_data = {},
                    const std::vector<VtkArray>& cell_data = {}, VtkEncoding encoding = VtkEncoding::zlib);

// Writes a hex mesh (.vtu or .mesh) like write_tet_mesh; in .mesh the first
// one-column integer cell array (e.g. block id) becomes the hexes' reference ids.
void write_hex_mesh(const std::string& path, const HexMesh& mesh, const std::vector<VtkArray>& point_data = {},
                    const std::vector<VtkArray>& cell_data = {}, VtkEncoding encoding = VtkEncoding::zlib);

// Reads an all-hex mesh from .mesh (MEDIT ASCII), .vtk (legacy, ASCII or
// BINARY, versions 2-5.1) or .vtu (VTK XML: ascii, base64 binary, appended
// raw or base64; uncompressed or zlib-compressed). Lower-dimensional cells
// (vertices, edges, triangles, quads) are ignored; other volume cells are an
// error. Throws InputError(path, problem) on a missing/unreadable file, an
// unknown extension or wrong magic, truncation, indices out of range,
// non-finite coordinates, or a file without hexahedra.
HexMesh read_hex_mesh(const std::string& path);

}  // namespace hexsweep
