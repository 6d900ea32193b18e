// VTK XML UnstructuredGrid (.vtu) hex reader: the arrays come from
// parse_vtk_xml (every encoding VTK, ParaView, meshio and we write); here only
// the cells are checked and the hexahedra kept.
#include <array>
#include <string>

#include "io/hex_readers.h"
#include "io/read_vtk_xml.h"
#include "mesh/error.h"

namespace hexsweep::detail {

HexMesh read_hex_vtu(const std::string& path, const std::string& text) {
  const VtkXmlFile f = parse_vtk_xml(path, text);
  if (f.type != "UnstructuredGrid")
    throw InputError(path, "VTK XML file of type '" + f.type + "' (expected UnstructuredGrid)");
  const long long np = f.count("NumberOfPoints"), nc = f.count("NumberOfCells");
  if (np < 0 || nc < 0) throw InputError(path, "VTU: Piece lacks NumberOfPoints/NumberOfCells");
  const VtkXmlArray *pts = f.find("Points", ""), *conn_a = f.find("Cells", "connectivity"),
                    *off_a = f.find("Cells", "offsets"), *type_a = f.find("Cells", "types");
  if (!pts || !conn_a || !off_a || !type_a) throw InputError(path, "VTU: Points or Cells arrays missing");
  const std::vector<double>&P = pts->values, &conn = conn_a->values, &off = off_a->values,
        &types = type_a->values;
  if (static_cast<long long>(P.size()) != 3 * np)
    throw InputError(
        path, "VTU: " + std::to_string(P.size()) + " point coordinates, expected 3 x " + std::to_string(np));
  if (static_cast<long long>(off.size()) != nc || static_cast<long long>(types.size()) != nc)
    throw InputError(path, "VTU: offsets/types arrays do not have NumberOfCells entries (truncated?)");

  HexMesh m;
  m.V.resize(Eigen::Index(np), 3);
  for (long long i = 0; i < np; ++i)
    for (int d = 0; d < 3; ++d) m.V(Eigen::Index(i), d) = P[size_t(3 * i + d)];
  long long hexes = 0;
  for (long long i = 0; i < nc; ++i) hexes += int(types[size_t(i)]) == 12;
  m.H.resize(Eigen::Index(hexes), 8);
  Eigen::Index h = 0;
  double begin = 0;
  for (long long i = 0; i < nc; ++i) {
    const double end = off[size_t(i)];
    if (end < begin || end > double(conn.size()))
      throw InputError(path, "VTU: bad offsets (truncated connectivity?)");
    const int t = int(types[size_t(i)]);
    if (t == 12) {
      if (end - begin != 8)
        throw InputError(path, "VTU: hexahedron " + std::to_string(i) + " does not have 8 nodes");
      for (int k = 0; k < 8; ++k) {
        const double id = conn[size_t(begin) + size_t(k)];
        // Out-of-range ids are reported by read_hex_mesh; only keep them out of int overflow here.
        m.H(h, k) = id >= -1 && id < 2147483647.0 ? int(id) : -1;
      }
      ++h;
    } else if (t < 1 || t > 9) {
      throw InputError(path, "VTU: cell " + std::to_string(i) + " has VTK type " + std::to_string(t) +
                                 " (only all-hex meshes can be read)");
    }
    begin = end;
  }
  return m;
}

}  // namespace hexsweep::detail
