#pragma once
// Reader for VTK XML data sets (.vtu UnstructuredGrid, .vtp PolyData) in every
// form VTK, ParaView, meshio and our writers produce: DataArrays in "ascii",
// inline "binary" (base64) or "appended" (raw or base64) format, header_type
// UInt32 or UInt64, little or big endian, uncompressed or zlib-compressed
// (vtkZLibDataCompressor). One Piece. Reference: "VTK File Formats", XML.
//
// Output: every DataArray of the piece by section, values converted to double
// (exact for all integer ids below 2^53). Throws InputError(path, problem) for
// malformed XML, unknown types or formats, truncated or corrupt binary data.
#include <map>
#include <string>
#include <vector>

namespace hexsweep {

struct VtkXmlArray {
  std::string name;    // "" for the Points array
  std::string type;    // VTK type name: Float64, Int32, UInt8, ...
  std::string format;  // "ascii", "binary" or "appended", as found in the file
  int components = 1;
  std::vector<double> values;  // tuples one after another
};

struct VtkXmlFile {
  std::string type;        // "UnstructuredGrid" or "PolyData"
  std::string compressor;  // "" or "vtkZLibDataCompressor"
  std::map<std::string, long long>
      counts;  // Piece attributes: NumberOfPoints, NumberOfCells, NumberOfLines, ...
  // Sections of the piece: PointData, CellData, Points, Cells, Verts, Lines, Strips, Polys.
  std::map<std::string, std::vector<VtkXmlArray>> sections;

  // The array `name` of `section` (for Points: the first array), or nullptr.
  const VtkXmlArray* find(const std::string& section, const std::string& name) const;
  long long count(const std::string& key) const;  // -1 when the piece lacks it
};

// `text` is the whole file content; `path` only names the file in errors.
VtkXmlFile parse_vtk_xml(const std::string& path, const std::string& text);
// Reads the file, then parse_vtk_xml; InputError when it cannot be read.
VtkXmlFile read_vtk_xml_file(const std::string& path);

}  // namespace hexsweep
