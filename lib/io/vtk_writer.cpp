// VTK XML writers (see vtk_writer.h). Format reference: "VTK File Formats"
// (XML section): <VTKFile type="UnstructuredGrid"|"PolyData">, one <Piece>,
// ascii DataArrays. Offsets are cumulative ends of cells, as VTK expects.
#include "io/vtk_writer.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>

#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

// Checks an array before anything is written, so a bad call never produces a file.
void check_array(const std::string& path, const VtkArray& a, Eigen::Index rows, const char* where) {
  if (a.name.empty()) throw InternalError(path + ": unnamed " + where + " array");
  if (a.values.rows() != rows)
    throw InternalError(path + ": " + where + " array '" + a.name + "' has " + std::to_string(a.values.rows()) +
                        " rows, expected " + std::to_string(rows));
  if (a.values.cols() < 1 || a.values.cols() > 9)
    throw InternalError(path + ": " + where + " array '" + a.name + "' needs 1..9 components");
}

void write_points(std::ostream& out, const Eigen::MatrixX3d& P) {
  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < P.rows(); ++i) out << "          " << P(i, 0) << ' ' << P(i, 1) << ' ' << P(i, 2) << '\n';
  out << "        </DataArray>\n      </Points>\n";
}

void write_arrays(std::ostream& out, const char* tag, const std::vector<VtkArray>& arrays) {
  if (arrays.empty()) return;
  out << "      <" << tag << ">\n";
  for (const VtkArray& a : arrays) {
    out << "        <DataArray type=\"" << (a.integer ? "Int32" : "Float64") << "\" Name=\"" << a.name
        << "\" NumberOfComponents=\"" << a.values.cols() << "\" format=\"ascii\">\n";
    for (Eigen::Index i = 0; i < a.values.rows(); ++i) {
      out << "          ";
      for (Eigen::Index c = 0; c < a.values.cols(); ++c) {
        if (c) out << ' ';
        if (a.integer)
          out << static_cast<long long>(std::llround(a.values(i, c)));
        else
          out << a.values(i, c);
      }
      out << '\n';
    }
    out << "        </DataArray>\n";
  }
  out << "      </" << tag << ">\n";
}

template <class Vec>
void write_int_array(std::ostream& out, const char* type, const char* name, const Vec& v) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i % 16 == 0) out << (i ? "\n" : "") << "          ";
    else out << ' ';
    out << static_cast<long long>(v[i]);
  }
  if (!v.empty()) out << '\n';
  out << "        </DataArray>\n";
}

void begin(std::ostream& out, const char* type) {
  out << std::setprecision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
      << "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" << type << ">\n";
}

void end(std::ostream& out, const char* type) { out << "  </" << type << ">\n</VTKFile>\n"; }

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

void write_vtu(const std::string& path, const VtkUnstructuredGrid& g) {
  const Eigen::Index np = g.points.rows(), nc = Eigen::Index(g.types.size());
  if (Eigen::Index(g.offsets.size()) != nc) throw InternalError(path + ": offsets and types differ in length");
  if (nc > 0 && g.offsets.back() != std::int64_t(g.connectivity.size()))
    throw InternalError(path + ": last offset does not match the connectivity length");
  check_ids(path, g.connectivity, np);
  for (const VtkArray& a : g.point_data) check_array(path, a, np, "point");
  for (const VtkArray& a : g.cell_data) check_array(path, a, nc, "cell");

  write_file_atomically(path, [&](std::ostream& out) {
    begin(out, "UnstructuredGrid");
    out << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfCells=\"" << nc << "\">\n";
    write_arrays(out, "PointData", g.point_data);
    write_arrays(out, "CellData", g.cell_data);
    write_points(out, g.points);
    out << "      <Cells>\n";
    write_int_array(out, "Int64", "connectivity", g.connectivity);
    write_int_array(out, "Int64", "offsets", g.offsets);
    write_int_array(out, "UInt8", "types", g.types);
    out << "      </Cells>\n    </Piece>\n";
    end(out, "UnstructuredGrid");
  });
}

void write_vtp(const std::string& path, const VtkPolyData& p) {
  const Eigen::Index np = p.points.rows();
  const Eigen::Index nc = Eigen::Index(p.verts.size() + p.lines.size() + p.polys.size());
  for (const auto* list : {&p.verts, &p.lines, &p.polys})
    for (const auto& cell : *list) check_ids(path, cell, np);
  for (const VtkArray& a : p.point_data) check_array(path, a, np, "point");
  for (const VtkArray& a : p.cell_data) check_array(path, a, nc, "cell");

  auto write_cells = [](std::ostream& out, const char* tag, const std::vector<std::vector<std::int64_t>>& cells) {
    std::vector<std::int64_t> conn, offs;
    for (const auto& c : cells) {
      conn.insert(conn.end(), c.begin(), c.end());
      offs.push_back(std::int64_t(conn.size()));
    }
    out << "      <" << tag << ">\n";
    write_int_array(out, "Int64", "connectivity", conn);
    write_int_array(out, "Int64", "offsets", offs);
    out << "      </" << tag << ">\n";
  };

  write_file_atomically(path, [&](std::ostream& out) {
    begin(out, "PolyData");
    out << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfVerts=\"" << p.verts.size() << "\" NumberOfLines=\""
        << p.lines.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << p.polys.size() << "\">\n";
    write_arrays(out, "PointData", p.point_data);
    write_arrays(out, "CellData", p.cell_data);
    write_points(out, p.points);
    write_cells(out, "Verts", p.verts);
    write_cells(out, "Lines", p.lines);
    write_cells(out, "Polys", p.polys);
    out << "    </Piece>\n";
    end(out, "PolyData");
  });
}

}  // namespace hexsweep
