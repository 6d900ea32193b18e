// Tet/hex mesh writers (.vtu via write_vtu, MEDIT .mesh here) and the
// read_hex_mesh dispatcher with the checks common to all formats.
#include "io/volume_mesh_io.h"

#include <cctype>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "io/hex_readers.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The first one-column integer cell array, as MEDIT reference ids (0 if none).
Eigen::VectorXi cell_refs(const std::vector<VtkArray>& cell_data, Eigen::Index n) {
  for (const VtkArray& a : cell_data)
    if (a.integer && a.values.cols() == 1 && a.values.rows() == n) return a.values.col(0).array().round().cast<int>();
  return Eigen::VectorXi::Zero(n);
}

// Numbers are formatted with std::to_chars into one buffer per line: the same
// text as `ostream << setprecision(17)` (printf "%.17g"), several times faster.
void append_number(std::string& line, double v) {
  char b[32];
  line.append(b, std::to_chars(b, b + sizeof b, v, std::chars_format::general, 17).ptr);
}
void append_number(std::string& line, long long v) {
  char b[24];
  line.append(b, std::to_chars(b, b + sizeof b, v).ptr);
}

void write_medit_vertices(std::ostream& out, const Eigen::MatrixX3d& V, const Eigen::VectorXi& refs) {
  out << "MeshVersionFormatted 2\nDimension 3\n\nVertices\n" << V.rows() << '\n';
  std::string line;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    line.clear();
    for (int d = 0; d < 3; ++d) {
      append_number(line, V(i, d));
      line += ' ';
    }
    append_number(line, (long long)refs[i]);
    line += '\n';
    out << line;
  }
}

template <class Cells>
void write_medit_cells(std::ostream& out, const char* keyword, const Cells& C, const Eigen::VectorXi& refs) {
  out << '\n' << keyword << '\n' << C.rows() << '\n';
  std::string line;
  for (Eigen::Index c = 0; c < C.rows(); ++c) {
    line.clear();
    for (Eigen::Index j = 0; j < C.cols(); ++j) {
      append_number(line, (long long)C(c, j) + 1);  // MEDIT is 1-based
      line += ' ';
    }
    append_number(line, (long long)refs[c]);
    line += '\n';
    out << line;
  }
}

void check_cells(const std::string& path, Eigen::Index nv, const Eigen::MatrixXi& C) {
  if (C.size() > 0 && (C.minCoeff() < 0 || C.maxCoeff() >= nv))
    throw InternalError(path + ": a cell refers to a vertex that does not exist");
}

}  // namespace

void write_tet_mesh(const std::string& path, const TetMesh& m, const std::vector<VtkArray>& point_data,
                    const std::vector<VtkArray>& cell_data, VtkEncoding encoding) {
  const std::string ext = extension(path);
  if (ext == ".vtu") return write_vtu(path, m.V, m.T, vtk_tetra, point_data, cell_data, encoding);
  if (ext != ".mesh") throw OutputError(path, "unknown tet mesh extension '" + ext + "' (use .mesh or .vtu)");
  check_cells(path, m.V.rows(), m.T);
  check_cells(path, m.V.rows(), m.boundary_faces);
  Eigen::VectorXi vref = Eigen::VectorXi::Zero(m.V.rows());
  for (Eigen::Index f = 0; f < m.boundary_faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) vref[m.boundary_faces(f, k)] = 1;
  Eigen::VectorXi fref = Eigen::VectorXi::Zero(m.boundary_faces.rows());
  if (m.boundary_face_triangle.size() == m.boundary_faces.rows()) fref = m.boundary_face_triangle.array() + 1;
  const Eigen::VectorXi tref = cell_refs(cell_data, m.T.rows());
  write_file_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(17);
    write_medit_vertices(out, m.V, vref);
    write_medit_cells(out, "Triangles", m.boundary_faces, fref);
    write_medit_cells(out, "Tetrahedra", m.T, tref);
    out << "\nEnd\n";
  });
}

void write_hex_mesh(const std::string& path, const HexMesh& m, const std::vector<VtkArray>& point_data,
                    const std::vector<VtkArray>& cell_data, VtkEncoding encoding) {
  const std::string ext = extension(path);
  if (ext == ".vtu") return write_vtu(path, m.V, m.H, vtk_hexahedron, point_data, cell_data, encoding);
  if (ext != ".mesh") throw OutputError(path, "unknown hex mesh extension '" + ext + "' (use .mesh or .vtu)");
  check_cells(path, m.V.rows(), m.H);
  const Eigen::VectorXi href = cell_refs(cell_data, m.H.rows());
  write_file_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(17);
    write_medit_vertices(out, m.V, Eigen::VectorXi::Zero(m.V.rows()));
    // Same node order as in memory: MEDIT and VTK agree (docs/mesh-formats.md).
    write_medit_cells(out, "Hexahedra", m.H, href);
    out << "\nEnd\n";
  });
}

HexMesh read_hex_mesh(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "file not found");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory, not a mesh file");
  const std::string ext = extension(path);
  if (ext != ".mesh" && ext != ".vtk" && ext != ".vtu")
    throw InputError(path, "unknown hex mesh extension '" + ext + "' (expected .mesh, .vtk or .vtu)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot read file (") + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, "empty file");

  HexMesh m = ext == ".mesh" ? detail::read_hex_medit(path, text)
              : ext == ".vtk" ? detail::read_hex_vtk_legacy(path, text)
                              : detail::read_hex_vtu(path, text);
  if (m.V.rows() == 0) throw InputError(path, "empty mesh (no vertices)");
  if (m.H.rows() == 0) throw InputError(path, "empty mesh (no hexahedra)");
  if (!m.V.allFinite()) throw InputError(path, "non-finite vertex coordinates");
  for (Eigen::Index h = 0; h < m.H.rows(); ++h)
    for (int k = 0; k < 8; ++k)
      if (m.H(h, k) < 0 || m.H(h, k) >= m.V.rows())
        throw InputError(path, "hexahedron " + std::to_string(h) + " refers to vertex " + std::to_string(m.H(h, k)) +
                                   (ext == ".mesh" ? " (0-based)" : "") + ", but there are " + std::to_string(m.V.rows()) +
                                   " vertices");
  return m;
}

}  // namespace hexsweep
