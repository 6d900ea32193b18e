#pragma once
// VTK XML writers (.vtu unstructured grids, .vtp poly data) for ParaView,
// python3-vtk9 and meshio. Written atomically. By default every DataArray is
// binary in one <AppendedData encoding="raw"> section, zlib-compressed in
// blocks (vtkZLibDataCompressor, header_type UInt64): VTK's own default form,
// exact (doubles stay doubles; only arrays declared `single` are Float32) and
// about 5-10x smaller than ASCII. On request
// the arrays are appended uncompressed, or written inline as ASCII with 17
// significant digits (deterministic, exact, readable by eye).
//
// Inputs: a grid / poly data whose cells refer to existing points and whose
// arrays have one row per point (cell). Throws InternalError for inconsistent
// input (nothing is written then) and OutputError when the file cannot be written.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// A named data array: one row per point (or cell), 1..9 components (columns).
struct VtkArray {
  std::string name;
  Eigen::MatrixXd values;
  bool integer = false;  // write as Int32 (ids, labels) instead of Float64
  // Write as Float32 (values rounded to the nearest float, in every encoding):
  // for derived diagnostics such as a per-cell quality, never for geometry.
  bool single = false;
};

// VTK cell types used here.
enum VtkCellType : std::uint8_t {
  vtk_vertex = 1,
  vtk_line = 3,
  vtk_triangle = 5,
  vtk_polygon = 7,
  vtk_quad = 9,
  vtk_tetra = 10,
  vtk_hexahedron = 12,
  vtk_bezier_hexahedron = 79,
};

// How DataArrays are stored (docs/formats.md, "VTK XML files").
enum class VtkEncoding {
  zlib,   // appended raw binary, zlib-compressed blocks (default)
  raw,    // appended raw binary, uncompressed
  ascii,  // inline ASCII (--ascii)
};

struct VtkUnstructuredGrid {
  Eigen::MatrixX3d points;
  std::vector<std::int64_t> connectivity;  // all cells' point ids, concatenated
  std::vector<std::int64_t> offsets;       // end of each cell in `connectivity`
  std::vector<std::uint8_t> types;         // VtkCellType per cell
  std::vector<VtkArray> point_data, cell_data;
  // Attribute designations of the PointData / CellData elements, e.g.
  // {"RationalWeights", "RationalWeights"} or {"Scalars", "scaled_jacobian"}.
  std::vector<std::pair<std::string, std::string>> point_data_attributes, cell_data_attributes;
  std::string version = "1.0";  // VTKFile version; 2.2 for VTK >= 9.1 higher-order node order
  void add_cell(VtkCellType type, const std::vector<std::int64_t>& ids);
};

struct VtkPolyData {
  Eigen::MatrixX3d points;
  std::vector<std::vector<std::int64_t>> verts, lines, polys;
  // Cell data rows follow VTK's order: all verts, then lines, then polys.
  std::vector<VtkArray> point_data, cell_data;
};

void write_vtu(const std::string& path, const VtkUnstructuredGrid& grid,
               VtkEncoding encoding = VtkEncoding::zlib);
// The file write_vtu writes for a grid of `points` whose cells are the rows of
// `cells` (each a cell of `type` with cells.cols() points, version 1.0, no
// attribute designations), written without building that grid: no copy of
// the points, ids or arrays (the hex and tet mesh writers).
void write_vtu(const std::string& path, const Eigen::MatrixX3d& points,
               const Eigen::Ref<const Eigen::MatrixXi>& cells, VtkCellType type,
               const std::vector<VtkArray>& point_data, const std::vector<VtkArray>& cell_data,
               VtkEncoding encoding = VtkEncoding::zlib);
void write_vtp(const std::string& path, const VtkPolyData& poly, VtkEncoding encoding = VtkEncoding::zlib);

}  // namespace hexsweep
