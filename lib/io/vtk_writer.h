#pragma once
// VTK XML writers (.vtu unstructured grids, .vtp poly data) for ParaView and
// python3-vtk9. Written atomically; ASCII for small files is not needed: data
// is written as "ascii" DataArrays with 17 significant digits so files are
// deterministic and exact.
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// A named data array: one row per point (or cell), 1..9 components (columns).
struct VtkArray {
  std::string name;
  Eigen::MatrixXd values;
  bool integer = false;  // write as Int32 (ids, labels) instead of Float64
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

struct VtkUnstructuredGrid {
  Eigen::MatrixX3d points;
  std::vector<std::int64_t> connectivity;  // all cells' point ids, concatenated
  std::vector<std::int64_t> offsets;       // end of each cell in `connectivity`
  std::vector<std::uint8_t> types;         // VtkCellType per cell
  std::vector<VtkArray> point_data, cell_data;
  void add_cell(VtkCellType type, const std::vector<std::int64_t>& ids);
};

struct VtkPolyData {
  Eigen::MatrixX3d points;
  std::vector<std::vector<std::int64_t>> verts, lines, polys;
  // Cell data rows follow VTK's order: all verts, then lines, then polys.
  std::vector<VtkArray> point_data, cell_data;
};

void write_vtu(const std::string& path, const VtkUnstructuredGrid& grid);
void write_vtp(const std::string& path, const VtkPolyData& poly);

}  // namespace hexsweep
