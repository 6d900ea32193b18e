#pragma once
// The geometry of report.html's 3D view as compact JSON (<script id="view-data">),
// read by lib/report/viewer/viewer.js. Sizes stay bounded whatever the mesh:
// the faces are a DisplayMesh already reduced to a face budget, positions are
// quantized to 16 bits per coordinate over the bounding box (error <= 1/131070
// of the box side, far below a pixel), arrays are base64 typed arrays.
//
// Layout (every array is {"type": "u8|u16|u32|i16|i32|f32", "data": base64 little-endian}):
//   origin, scale   [3]: position = origin + q * scale per coordinate
//   extent          [3]: bounding-box side lengths (for the camera's axes)
//   positions       u16, 3 per vertex
//   polygons        u16/u32, 4 vertex ids per polygon (a triangle repeats its third)
//   block           u16/i32 block (or patch) id per polygon
//   value           i16 per polygon, value = stored * value.scale (absent: no values); value_name
//   block_edges, singular_edges: {points: u16 3 per point, offsets: u32 polyline starts + end}
//   faces, source_faces, block_label, table (id of the table rows link to)
#include <nlohmann/json.hpp>
#include <string>

#include "report/svg_mesh_view.h"

namespace hexsweep {

// `table_id`: id of the page table whose rows carry data-pick="<block id>" ("" for none).
nlohmann::json view_data_json(const DisplayMesh& mesh, const ReportPictures& source,
                              const std::string& table_id);

// RFC 4648 base64 of raw bytes.
std::string base64(const void* data, size_t bytes);

}  // namespace hexsweep
