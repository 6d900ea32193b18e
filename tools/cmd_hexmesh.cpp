// `hexsweep hexmesh [INPUT] [-c CONFIG] [--resolution U,V,W] -o hex.(vtu|mesh)`:
// surface -> structured all-hex mesh by the bifurcation-free generalized sweep
// (lib/sweep/hexmesh_pipeline.h). Writes the mesh with cell data
// `scaled_jacobian` and `block` (base-complex block id), and base_complex.vtp
// (singular edges and block edges) in the same folder. Exits 5
// (quality_failure) after writing if inverted hexes remain. Without INPUT the
// built-in twisted U-tube is swept from one leg's end cap to the other's.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "io/read_surface.h"
#include "io/volume_mesh_io.h"
#include "io/vtk_writer.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "sweep/hexmesh_pipeline.h"

namespace hexsweep::cli {
namespace {

struct HexmeshOptions {
  std::string input, output, config, resolution;
  int slices = 0;
  double tet_size = 0;
  bool no_optimize = false;
  bool largest_component = false;
};

// "U,V,W" with non-negative integers (0: automatic).
void parse_resolution(const std::string& text, HexmeshPipelineConfig& c) {
  if (text.empty()) return;
  int v[3] = {0, 0, 0};
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d,%d,%d%c", &v[0], &v[1], &v[2], &tail) != 3 || v[0] < 0 || v[1] < 0 || v[2] < 0)
    throw ConfigError("--resolution: expected U,V,W (non-negative integers, 0 = automatic), got '" + text + "'");
  c.resolution_u = v[0];
  c.resolution_v = v[1];
  c.resolution_w = v[2];
}

Selector halfspace(const Vec3& normal, double offset) {
  Selector s;
  s.kind = Selector::Kind::halfspace;
  s.normal = normal.normalized();
  s.offset = offset;
  return s;
}

// The built-in example's sweep: the two leg ends of shapes::twisted_u_tube()
// lie in the plane y = 0, one at x < 0 and one at x > 0.
void builtin_constraints(SweepConfig& sweep) {
  Selector lo, hi;
  lo.kind = hi.kind = Selector::Kind::all;
  lo.children = {halfspace({0, 1, 0}, 1e-3), halfspace({1, 0, 0}, 0)};
  hi.children = {halfspace({0, 1, 0}, 1e-3), halfspace({-1, 0, 0}, 0)};
  lo.where = "built-in min";
  hi.where = "built-in max";
  sweep.min = {lo};
  sweep.max = {hi};
}

// Singular edges (kind 0, their valence) and the 12 edges of every block
// (kind 1, polylines along the block's grid), for ParaView.
VtkPolyData base_complex_polydata(const HexMesh& mesh, const BaseComplex& bc) {
  VtkPolyData p;
  p.points = mesh.V;
  std::vector<double> kind, valence, block;
  for (size_t e = 0; e < bc.singular_edges.size(); ++e) {
    p.lines.push_back({bc.singular_edges[e][0], bc.singular_edges[e][1]});
    kind.push_back(0);
    valence.push_back(bc.singular_edge_valence[e]);
    block.push_back(-1);
  }
  for (size_t b = 0; b < bc.blocks.size(); ++b) {
    const BaseComplexBlock& B = bc.blocks[b];
    const int n[3] = {B.a, B.b, B.c};
    for (int axis = 0; axis < 3; ++axis)
      for (int s = 0; s < 4; ++s) {
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        std::vector<std::int64_t> line;
        for (int t = 0; t <= n[axis]; ++t) {
          int ijk[3];
          ijk[axis] = t;
          ijk[a1] = (s & 1) ? n[a1] : 0;
          ijk[a2] = (s & 2) ? n[a2] : 0;
          line.push_back(B.vertex(ijk[0], ijk[1], ijk[2]));
        }
        p.lines.push_back(line);
        kind.push_back(1);
        valence.push_back(-1);
        block.push_back(double(b));
      }
  }
  auto column = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())).eval();
  };
  p.cell_data.push_back({"kind", column(kind), true});
  p.cell_data.push_back({"valence", column(valence), true});
  p.cell_data.push_back({"block", column(block), true});
  return p;
}

void run_hexmesh(const HexmeshOptions& o, const GlobalOptions& global) {
  auto say = [&](const std::string& line) {
    if (!global.quiet) std::cerr << "hexsweep: " << line << "\n";
  };
  HexmeshPipelineConfig config;
  if (!o.config.empty()) config.sweep = read_sweep_config(o.config);
  parse_resolution(o.resolution, config);
  if (o.slices > 0) config.sweep.slices = o.slices;
  if (o.tet_size > 0) config.sweep.tet_size = o.tet_size;
  config.hex.optimize_mesh = !o.no_optimize;
  config.validation.largest_component = o.largest_component;

  SurfaceMesh surface;
  std::string name = o.input;
  if (o.input.empty()) {
    surface = shapes::twisted_u_tube();
    name = "built-in twisted U-tube";
    if (config.sweep.automatic()) builtin_constraints(config.sweep);
  } else {
    std::vector<std::string> notes;
    surface = read_surface(o.input, &notes);
    for (const auto& n : notes) say(n);
  }
  const HexmeshPipelineResult r = run_hexmesh_pipeline(surface, name, config);
  for (const auto& w : r.surface.warnings) say("warning: " + w);
  const HexStageResult& h = r.hex;

  Eigen::MatrixXd block = h.base_complex.hex_block.cast<double>();
  Eigen::MatrixXd patch = h.sweep.hex_patch.cast<double>(), layer = h.sweep.hex_layer.cast<double>();
  write_hex_mesh(o.output, h.mesh, {},
                 {{"scaled_jacobian", h.scaled_jacobian, false}, {"block", block, true},
                  {"layout_patch", patch, true}, {"layer", layer, true}});
  const std::filesystem::path out(o.output);
  const std::string vtp = (out.parent_path() / "base_complex.vtp").string();
  write_vtp(vtp, base_complex_polydata(h.mesh, h.base_complex));

  std::ostringstream line;
  line.precision(4);
  line << name << ": " << h.mesh.H.rows() << " hexes (" << r.layout_stats.resolution.n_u << "x"
       << r.layout_stats.resolution.n_v << "+" << r.layout_stats.resolution.n_ring << " layout, " << h.sweep.n_w
       << " layers), scaled Jacobian min " << h.quality.min << " mean " << h.quality.mean << ", inverted "
       << h.quality.inverted << ", blocks " << h.base_complex.blocks.size() << ", singular curves "
       << h.base_complex.singular_curves << ", volume error " << 100 * h.fidelity.volume_error
       << "%, input->hex distance " << 100 * h.fidelity.input_to_hex << "% of diagonal; times";
  for (const auto& t : r.times) line << " " << t.stage << " " << t.seconds << "s";
  line << " -> " << o.output << ", " << vtp;
  std::cout << line.str() << std::endl;
  if (h.quality.inverted > 0) {
    std::ostringstream ids;
    for (size_t i = 0; i < h.optimization.inverted_hexes.size() && i < 10; ++i)
      ids << (i ? " " : "") << h.optimization.inverted_hexes[i];
    throw QualityError(std::to_string(h.quality.inverted) + " inverted hexes remain (first ids: " + ids.str() +
                       "); the mesh was written for inspection");
  }
}

}  // namespace

void add_hexmesh_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto opts = std::make_shared<HexmeshOptions>();
  auto* cmd = app.add_subcommand("hexmesh", "Structured all-hex mesh of a closed surface by generalized sweeping");
  cmd->add_option("input", opts->input,
                  "Closed surface (.off .obj .stl .ply); without it the built-in twisted U-tube is used");
  cmd->add_option("-c,--config", opts->config, "Sweep config JSON (min/max constraints, slices; docs/config.md)");
  cmd->add_option("--resolution", opts->resolution,
                  "U,V,W: inner-quad cells U x V per slice and W layers along the sweep (0: automatic)");
  cmd->add_option("--slices", opts->slices, "Number of level sets (overrides the config)")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--tet-size", opts->tet_size, "Tet edge length relative to the bounding-box diagonal")
      ->check(CLI::Range(0.002, 1.0));
  cmd->add_flag("--no-optimize", opts->no_optimize, "Skip smoothing and optimisation (the assembled mesh)");
  cmd->add_flag("--largest-component", opts->largest_component,
                "Keep only the component enclosing the largest volume instead of failing");
  cmd->add_option("-o,--output", opts->output, "Hex mesh to write (.vtu or .mesh)")
      ->required()
      ->check(CLI::Validator(
          [](std::string& p) -> std::string {
            std::string ext = std::filesystem::path(p).extension().string();
            for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
            return ext == ".mesh" || ext == ".vtu" ? "" : "the output must end in .mesh or .vtu";
          },
          "hex.(vtu|mesh)"));
  cmd->callback([opts, &run, &global] { run = [opts, &global] { run_hexmesh(*opts, global); }; });
}

}  // namespace hexsweep::cli
