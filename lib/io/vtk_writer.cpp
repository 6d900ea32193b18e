// VTK XML writers (see vtk_writer.h). Format reference: "VTK File Formats"
// (XML section): <VTKFile type="UnstructuredGrid"|"PolyData">, one <Piece>.
// Offsets are cumulative ends of cells, as VTK expects.
#include "io/vtk_writer.h"

#include <cstring>
#include <functional>
#include <limits>
#include <ostream>

#include "io/vtk_writer_arrays.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

using detail::VtkArrayWriter;

// Checks an array before anything is written, so a bad call never produces a file.
void check_array(const std::string& path, const VtkArray& a, Eigen::Index rows, const char* where) {
  if (a.name.empty()) throw InternalError(path + ": unnamed " + where + " array");
  if (a.values.rows() != rows)
    throw InternalError(path + ": " + where + " array '" + a.name + "' has " +
                        std::to_string(a.values.rows()) + " rows, expected " + std::to_string(rows));
  if (a.values.cols() < 1 || a.values.cols() > 9)
    throw InternalError(path + ": " + where + " array '" + a.name + "' needs 1..9 components");
}

void write_points(VtkArrayWriter& w, std::ostream& out, const Eigen::MatrixX3d& P) {
  out << "      <Points>\n";
  detail::add_points(w, out, 8, P);
  out << "      </Points>\n";
}

void write_arrays(VtkArrayWriter& w, std::ostream& out, const char* tag, const std::vector<VtkArray>& arrays,
                  const std::vector<std::pair<std::string, std::string>>& attributes,
                  const std::string& path) {
  if (arrays.empty()) return;
  out << "      <" << tag;
  for (const auto& [key, value] : attributes) out << ' ' << key << "=\"" << value << '"';
  out << ">\n";
  using detail::MatrixAs;
  for (const VtkArray& a : arrays)
    detail::add_matrix(w, out, 8, a.name, a.values,
                       a.integer  ? MatrixAs::int32
                       : a.single ? MatrixAs::float32
                                  : MatrixAs::float64,
                       path + ": array '" + a.name + "'");
  out << "      </" << tag << ">\n";
}

void begin(std::ostream& out, const VtkArrayWriter& w, const char* type, const std::string& version) {
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type << "\" version=\"" << version << '"'
      << w.file_attributes() << ">\n  <" << type << ">\n";
}

void end(std::ostream& out, VtkArrayWriter& w, const char* type) {
  out << "  </" << type << ">\n";
  w.finish(out);
  out << "</VTKFile>\n";
}

void check_ids(const std::string& path, const std::vector<std::int64_t>& ids, Eigen::Index n) {
  for (std::int64_t id : ids)
    if (id < 0 || id >= n) throw InternalError(path + ": cell refers to point " + std::to_string(id));
}

}  // namespace

void VtkUnstructuredGrid::add_cell(VtkCellType type, const std::vector<std::int64_t>& ids) {
  connectivity.insert(connectivity.end(), ids.begin(), ids.end());
  offsets.push_back(std::int64_t(connectivity.size()));
  types.push_back(type);
}

namespace {

// The parts of a .vtu that do not depend on how the cells are held; `cells`
// writes the three DataArrays of <Cells>.
void write_vtu_file(const std::string& path, const Eigen::MatrixX3d& points, Eigen::Index nc,
                    const std::string& version, const std::vector<VtkArray>& point_data,
                    const std::vector<VtkArray>& cell_data,
                    const std::vector<std::pair<std::string, std::string>>& point_attributes,
                    const std::vector<std::pair<std::string, std::string>>& cell_attributes,
                    VtkEncoding encoding, const std::function<void(VtkArrayWriter&, std::ostream&)>& cells) {
  const Eigen::Index np = points.rows();
  for (const VtkArray& a : point_data) check_array(path, a, np, "point");
  for (const VtkArray& a : cell_data) check_array(path, a, nc, "cell");
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        VtkArrayWriter w(encoding);
        begin(out, w, "UnstructuredGrid", version);
        out << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfCells=\"" << nc << "\">\n";
        write_arrays(w, out, "PointData", point_data, point_attributes, path);
        write_arrays(w, out, "CellData", cell_data, cell_attributes, path);
        write_points(w, out, points);
        out << "      <Cells>\n";
        cells(w, out);
        out << "      </Cells>\n    </Piece>\n";
        end(out, w, "UnstructuredGrid");
      },
      encoding != VtkEncoding::ascii);
}

}  // namespace

void write_vtu(const std::string& path, const VtkUnstructuredGrid& g, VtkEncoding encoding) {
  const Eigen::Index np = g.points.rows(), nc = Eigen::Index(g.types.size());
  if (Eigen::Index(g.offsets.size()) != nc)
    throw InternalError(path + ": offsets and types differ in length");
  if (nc > 0 && g.offsets.back() != std::int64_t(g.connectivity.size()))
    throw InternalError(path + ": last offset does not match the connectivity length");
  check_ids(path, g.connectivity, np);
  write_vtu_file(path, g.points, nc, g.version, g.point_data, g.cell_data, g.point_data_attributes,
                 g.cell_data_attributes, encoding, [&](VtkArrayWriter& w, std::ostream& out) {
                   detail::add_ids(w, out, 8, "connectivity", g.connectivity);
                   detail::add_ids(w, out, 8, "offsets", g.offsets);
                   w.add(out, 8, "types", 1, g.types, 16);
                 });
}

void write_vtu(const std::string& path, const Eigen::MatrixX3d& points,
               const Eigen::Ref<const Eigen::MatrixXi>& cells, VtkCellType type,
               const std::vector<VtkArray>& point_data, const std::vector<VtkArray>& cell_data,
               VtkEncoding encoding) {
  const Eigen::Index np = points.rows(), nc = cells.rows(), k = cells.cols();
  if (cells.size() > 0 && (cells.minCoeff() < 0 || cells.maxCoeff() >= np))
    for (Eigen::Index c = 0; c < nc; ++c)  // the message of write_vtu's check
      for (Eigen::Index j = 0; j < k; ++j)
        if (cells(c, j) < 0 || cells(c, j) >= np)
          throw InternalError(path + ": cell refers to point " + std::to_string(cells(c, j)));
  if (encoding == VtkEncoding::ascii) {  // through the grid: the ASCII text of write_vtu
    VtkUnstructuredGrid g;
    g.points = points;
    g.connectivity.resize(size_t(nc * k));
    g.offsets.resize(size_t(nc));
    g.types.assign(size_t(nc), type);
    for (Eigen::Index c = 0; c < nc; ++c) {
      for (Eigen::Index j = 0; j < k; ++j) g.connectivity[size_t(c * k + j)] = cells(c, j);
      g.offsets[size_t(c)] = (c + 1) * k;
    }
    g.point_data = point_data;
    g.cell_data = cell_data;
    return write_vtu(path, g, encoding);
  }
  // Binary: the Int32 arrays write_vtu would write (every id and offset fits
  // an Int32 here), produced block by block from the matrix.
  if (nc * k > std::int64_t(std::numeric_limits<std::int32_t>::max()))
    throw InternalError(path + ": too many cell corners for Int32 offsets");
  write_vtu_file(path, points, nc, "1.0", point_data, cell_data, {}, {}, encoding,
                 [&](VtkArrayWriter& w, std::ostream& out) {
                   w.add_filled(out, 8, "Int32", "connectivity", 1, 4, size_t(nc * k),
                                [&](size_t first, size_t n, void* o) {
                                  detail::copy_row_major(cells, first, n, static_cast<std::int32_t*>(o),
                                                         [](int id) { return std::int32_t(id); });
                                });
                   w.add_filled(out, 8, "Int32", "offsets", 1, 4, size_t(nc),
                                [&](size_t first, size_t n, void* o) {
                                  auto* v = static_cast<std::int32_t*>(o);
                                  for (size_t e = 0; e < n; ++e)
                                    v[e] = std::int32_t((Eigen::Index(first + e) + 1) * k);
                                });
                   w.add_filled(out, 8, "UInt8", "types", 1, 1, size_t(nc),
                                [&](size_t, size_t n, void* o) { std::memset(o, type, n); });
                 });
}

void write_vtp(const std::string& path, const VtkPolyData& p, VtkEncoding encoding) {
  const Eigen::Index np = p.points.rows();
  const Eigen::Index nc = Eigen::Index(p.verts.size() + p.lines.size() + p.polys.size());
  for (const auto* list : {&p.verts, &p.lines, &p.polys})
    for (const auto& cell : *list) check_ids(path, cell, np);
  for (const VtkArray& a : p.point_data) check_array(path, a, np, "point");
  for (const VtkArray& a : p.cell_data) check_array(path, a, nc, "cell");

  auto write_cells = [](VtkArrayWriter& w, std::ostream& out, const char* tag,
                        const std::vector<std::vector<std::int64_t>>& cells) {
    std::vector<std::int64_t> conn, offs;
    for (const auto& c : cells) {
      conn.insert(conn.end(), c.begin(), c.end());
      offs.push_back(std::int64_t(conn.size()));
    }
    out << "      <" << tag << ">\n";
    detail::add_ids(w, out, 8, "connectivity", conn);
    detail::add_ids(w, out, 8, "offsets", offs);
    out << "      </" << tag << ">\n";
  };

  write_file_atomically(
      path,
      [&](std::ostream& out) {
        VtkArrayWriter w(encoding);
        begin(out, w, "PolyData", "1.0");
        out << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfVerts=\"" << p.verts.size()
            << "\" NumberOfLines=\"" << p.lines.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\""
            << p.polys.size() << "\">\n";
        write_arrays(w, out, "PointData", p.point_data, {}, path);
        write_arrays(w, out, "CellData", p.cell_data, {}, path);
        write_points(w, out, p.points);
        write_cells(w, out, "Verts", p.verts);
        write_cells(w, out, "Lines", p.lines);
        write_cells(w, out, "Polys", p.polys);
        out << "    </Piece>\n";
        end(out, w, "PolyData");
      },
      encoding != VtkEncoding::ascii);
}

}  // namespace hexsweep
