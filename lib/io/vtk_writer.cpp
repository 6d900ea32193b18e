// VTK XML writers (see vtk_writer.h). Format reference: "VTK File Formats"
// (XML section): <VTKFile type="UnstructuredGrid"|"PolyData">, one <Piece>.
// Offsets are cumulative ends of cells, as VTK expects.
#include "io/vtk_writer.h"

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
  w.add(out, 8, "", 3, detail::row_major(P), 3);
  out << "      </Points>\n";
}

void write_arrays(VtkArrayWriter& w, std::ostream& out, const char* tag, const std::vector<VtkArray>& arrays,
                  const std::vector<std::pair<std::string, std::string>>& attributes,
                  const std::string& path) {
  if (arrays.empty()) return;
  out << "      <" << tag;
  for (const auto& [key, value] : attributes) out << ' ' << key << "=\"" << value << '"';
  out << ">\n";
  for (const VtkArray& a : arrays) {
    const int nc = int(a.values.cols());
    if (a.integer)
      w.add(out, 8, a.name, nc, detail::row_major_int32(a.values, path + ": array '" + a.name + "'"), nc);
    else if (a.single)
      w.add(out, 8, a.name, nc, detail::row_major_float(a.values), nc);
    else
      w.add(out, 8, a.name, nc, detail::row_major(a.values), nc);
  }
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

void write_vtu(const std::string& path, const VtkUnstructuredGrid& g, VtkEncoding encoding) {
  const Eigen::Index np = g.points.rows(), nc = Eigen::Index(g.types.size());
  if (Eigen::Index(g.offsets.size()) != nc)
    throw InternalError(path + ": offsets and types differ in length");
  if (nc > 0 && g.offsets.back() != std::int64_t(g.connectivity.size()))
    throw InternalError(path + ": last offset does not match the connectivity length");
  check_ids(path, g.connectivity, np);
  for (const VtkArray& a : g.point_data) check_array(path, a, np, "point");
  for (const VtkArray& a : g.cell_data) check_array(path, a, nc, "cell");

  write_file_atomically(
      path,
      [&](std::ostream& out) {
        VtkArrayWriter w(encoding);
        begin(out, w, "UnstructuredGrid", g.version);
        out << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfCells=\"" << nc << "\">\n";
        write_arrays(w, out, "PointData", g.point_data, g.point_data_attributes, path);
        write_arrays(w, out, "CellData", g.cell_data, g.cell_data_attributes, path);
        write_points(w, out, g.points);
        out << "      <Cells>\n";
        detail::add_ids(w, out, 8, "connectivity", g.connectivity);
        detail::add_ids(w, out, 8, "offsets", g.offsets);
        w.add(out, 8, "types", 1, g.types, 16);
        out << "      </Cells>\n    </Piece>\n";
        end(out, w, "UnstructuredGrid");
      },
      encoding != VtkEncoding::ascii);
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
