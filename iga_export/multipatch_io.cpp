#include "iga_export/multipatch_io.h"

#include <algorithm>
#include <filesystem>

#include "iga_export/geopdes_txt.h"
#include "iga_export/gismo_xml.h"
#include "iga_export/hdf5_layout.h"
#include "iga_export/mfem_nurbs.h"
#include "iga_export/vtk_bezier.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

}  // namespace

void write_multipatch(const std::string& path, const Multipatch& multipatch, VtkEncoding vtk_encoding) {
  const std::string e = extension(path);
  if (e == ".xml") return write_gismo_xml_file(path, multipatch);
  if (e == ".mfem" || e == ".mesh") return write_mfem_nurbs_file(path, multipatch);
  if (e == ".txt") return write_geopdes_txt_file(path, multipatch);
  if (e == ".vtu") return write_vtk_bezier_file(path, multipatch, vtk_encoding);
  if (e == ".h5" || e == ".hdf5") return write_hdf5_multipatch(path, multipatch);
  throw OutputError(path, "unknown spline file extension '" + e + "' (use .xml, .mfem, .txt, .vtu or .h5)");
}

Multipatch read_multipatch(const std::string& path) {
  const std::string e = extension(path);
  if (e == ".xml") return read_gismo_xml_file(path);
  if (e == ".mfem" || e == ".mesh") return read_mfem_nurbs_file(path);
  if (e == ".txt") return read_geopdes_txt_file(path);
  if (e == ".h5" || e == ".hdf5") return read_hdf5_multipatch(path);
  if (e == ".vtu") throw InputError(path, ".vtu Bezier files are write-only (Bezier extraction loses the knot vectors)");
  throw InputError(path, "unknown spline file extension '" + e + "' (use .xml, .mfem/.mesh, .txt or .h5)");
}

}  // namespace hexsweep
