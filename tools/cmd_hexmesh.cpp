// `hexsweep hexmesh [INPUT] [-c CONFIG] [--resolution U,V,W] -o hex.(vtu|mesh)`:
// surface -> structured all-hex mesh by the bifurcation-free generalized sweep
// (lib/sweep/hexmesh_pipeline.h). Writes the mesh with cell data
// `scaled_jacobian` and `block` (base-complex block id), and base_complex.vtp
// (singular edges and block edges) in the same folder. Exits 5
// (quality_failure) after writing if inverted hexes remain. Without INPUT the
// built-in twisted U-tube is swept from one leg's end cap to the other's.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "hexmesh_options.h"
#include "mesh_output_validator.h"
#include "io/volume_mesh_io.h"
#include "io/vtk_writer.h"
#include "mesh/error.h"
#include "pipeline/base_complex_polydata.h"
#include "pipeline/run_pipeline.h"
#include "sweep/hexmesh_pipeline.h"

namespace hexsweep::cli {
namespace {

struct HexmeshOptions : HexmeshSettings {
  std::string output;
  bool no_optimize = false;
};

void run_hexmesh(const HexmeshOptions& o, const GlobalOptions& global) {
  auto say = [&](const std::string& line) {
    if (!global.quiet) std::cerr << "hexsweep: " << line << "\n";
  };
  require_output_folder(o.output);
  HexmeshPipelineConfig config = hexmesh_config(o);
  config.hex.optimize_mesh = !o.no_optimize;
  std::string name;
  const SurfaceMesh surface = load_input_surface(o.input, config.sweep, name, say);
  const HexmeshPipelineResult r = run_hexmesh_pipeline(surface, name, config);
  for (const auto& w : r.surface.warnings) say("warning: " + w);
  for (const auto& w : r.warnings) say("warning: " + w);
  const HexStageResult& h = r.hex;

  Eigen::MatrixXd block = h.base_complex.hex_block.cast<double>();
  Eigen::MatrixXd patch = h.sweep.hex_patch.cast<double>(), layer = h.sweep.hex_layer.cast<double>();
  const VtkEncoding encoding = o.ascii ? VtkEncoding::ascii : VtkEncoding::zlib;
  write_hex_mesh(o.output, h.mesh, {},
                 {{"scaled_jacobian", h.scaled_jacobian, false, true}, {"block", block, true},
                  {"layout_patch", patch, true}, {"layer", layer, true}},
                 encoding);
  const std::filesystem::path out(o.output);
  const std::string vtp = (out.parent_path() / "base_complex.vtp").string();
  write_vtp(vtp, base_complex_polydata(h.mesh, h.base_complex), encoding);

  std::ostringstream line;
  line.precision(4);
  line << name << ": " << h.mesh.H.rows() << " hexes (" << r.layout_stats.resolution.n_u << "x"
       << r.layout_stats.resolution.n_v << "+" << r.layout_stats.resolution.n_ring << " layout, " << h.sweep.n_w
       << " layers), scaled Jacobian min " << h.quality.min << " mean " << h.quality.mean << ", inverted "
       << h.quality.inverted << ", blocks " << h.base_complex.blocks.size() << ", singular curves "
       << h.base_complex.singular_curves << ", volume error " << 100 * h.fidelity.volume_error
       << "%, input->hex distance " << 100 * h.fidelity.input_to_hex << "% of diagonal, feature curves "
       << h.optimization.feature_chains_snapped << "/" << h.feature_chains << " ("
       << h.optimization.feature_chains_short << " below the mesh resolution) and corners "
       << h.optimization.feature_corners_snapped << "/" << h.feature_corners << " snapped; times";
  for (const auto& t : r.times) line << " " << t.stage << " " << t.seconds << "s";
  line << " -> " << o.output << ", " << vtp;
  std::cout << line.str() << std::endl;
  if (h.quality.inverted > 0) {
    std::ostringstream ids;
    int listed = 0;
    for (Eigen::Index e = 0; e < h.scaled_jacobian.size() && listed < 10; ++e)
      if (h.scaled_jacobian[e] <= 0) ids << (listed++ ? " " : "") << e;
    throw QualityError(inverted_hex_summary(h) + " (first ids: " + ids.str() +
                       "); the mesh was written for inspection");
  }
}

}  // namespace

void add_hexmesh_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto opts = std::make_shared<HexmeshOptions>();
  auto* cmd = app.add_subcommand("hexmesh", "Structured all-hex mesh of a closed surface by generalized sweeping");
  add_hexmesh_options(cmd, *opts);
  cmd->add_flag("--no-optimize", opts->no_optimize, "Skip smoothing and optimisation (the assembled mesh)");
  cmd->add_option("-o,--output", opts->output, "Hex mesh to write (.vtu or .mesh)")
      ->required()
      ->check(mesh_output_validator("hex.(vtu|mesh)"));
  cmd->callback([opts, &run, &global] { run = [opts, &global] { run_hexmesh(*opts, global); }; });
}

}  // namespace hexsweep::cli
