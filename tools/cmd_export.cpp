// `hexsweep export IN -o OUT`: converts a multipatch spline volume between the
// IGA formats, chosen by extension (.xml G+Smo, .mfem MFEM NURBS mesh, .txt
// GeoPDEs, .h5 hexsweep HDF5; .vtu Bezier hexahedra is output only).
// --derive-topology fills interfaces/boundary from coinciding patch corners
// when the input has none (e.g. a G+Smo file without MultiPatch).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "iga_export/multipatch_io.h"
#include "iga_export/patch_topology.h"
#include "mesh/error.h"

namespace hexsweep::cli {
namespace {

struct ExportOptions {
  std::string input, output;
  bool derive_topology = false;
  bool ascii = false;  // .vtu as ASCII instead of zlib-compressed binary
};

void run_export(const ExportOptions& o, const GlobalOptions& global) {
  const auto t0 = std::chrono::steady_clock::now();
  Multipatch mp = read_multipatch(o.input);
  if (o.derive_topology && mp.interfaces.empty() && mp.boundary.empty()) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& v : mp.patches) {
      lo = lo.cwiseMin(v.control_points.colwise().minCoeff().transpose());
      hi = hi.cwiseMax(v.control_points.colwise().maxCoeff().transpose());
    }
    const auto ids = iga::corner_ids_from_geometry(mp, 1e-9 * (hi - lo).norm());
    if (!iga::topology_from_corner_ids(ids, mp.interfaces, mp.boundary))
      throw InputError(o.input, "cannot derive a conforming topology from the patch corners");
  }
  write_multipatch(o.output, mp, o.ascii ? VtkEncoding::ascii : VtkEncoding::zlib);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!global.quiet) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(o.output, ec);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", s);
    std::cout << "export: " << o.input << " -> " << o.output << ": " << mp.patches.size() << " patches, "
              << mp.interfaces.size() << " interfaces, " << mp.boundary.size() << " boundary faces, "
              << (ec ? 0 : bytes) << " bytes, " << buf << " s\n";
  }
}

}  // namespace

void add_export_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto opts = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "Convert a multipatch spline volume between IGA formats (by extension)");
  cmd->add_option("input", opts->input, "Spline file: .xml (G+Smo), .mfem/.mesh (MFEM NURBS), .txt (GeoPDEs), .h5")
      ->required();
  cmd->add_option("-o,--output", opts->output, "Output: .xml, .mfem, .txt, .vtu (Bezier hexahedra) or .h5")->required();
  cmd->add_flag("--ascii", opts->ascii, "Write a .vtu output as ASCII text instead of zlib-compressed binary");
  cmd->add_flag("--derive-topology", opts->derive_topology,
                "Derive interfaces and boundary from coinciding corners when the input has none");
  cmd->callback([opts, &run, &global] { run = [opts, &global] { run_export(*opts, global); }; });
}

}  // namespace hexsweep::cli
