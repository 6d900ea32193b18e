// `hexsweep field [INPUT] [-c CONFIG] -o field.vtu`: the harmonic sweep field on
// the tet mesh (point data u, critical type), its critical points as
// <output stem>_critical.vtp, the constraints used as a config that reproduces
// them with -c as <output stem>_sweep.json, and a summary on stdout (saddles listed).
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "field/sweep_config_json.h"
#include "io/vtk_writer.h"
#include "mesh/error.h"
#include "sweep_setup.h"

namespace hexsweep::cli {
namespace {

struct FieldOptions {
  SweepSetupOptions setup;
  std::string output;
};

void run_field(const FieldOptions& o, const GlobalOptions& global) {
  auto say = [&](const std::string& line) {
    if (!global.quiet) std::cerr << "hexsweep: " << line << "\n";
  };
  const SweepSetup s = prepare_sweep(o.setup, say);
  const TetMesh& m = s.tet;
  VtkUnstructuredGrid grid;
  grid.points = m.V;
  for (int t = 0; t < m.T.rows(); ++t)
    grid.add_cell(vtk_tetra, {m.T(t, 0), m.T(t, 1), m.T(t, 2), m.T(t, 3)});
  Eigen::MatrixXd type(m.V.rows(), 1);
  for (int v = 0; v < m.V.rows(); ++v) type(v, 0) = int(s.critical.type[v]);
  grid.point_data.push_back({"u", s.field.u, false});
  // 0 regular, 1 minimum, 2 maximum, 3 saddle, 4 constrained (docs/config.md).
  grid.point_data.push_back({"critical_type", type, true});
  write_vtu(o.output, grid);

  VtkPolyData pts;
  std::vector<CriticalPoint> all = s.critical.saddles;
  all.insert(all.end(), s.critical.unintended_extrema.begin(), s.critical.unintended_extrema.end());
  pts.points.resize(all.size(), 3);
  Eigen::MatrixXd u(all.size(), 1), ty(all.size(), 1), split(all.size(), 1), merge(all.size(), 1), vid(all.size(), 1);
  for (size_t i = 0; i < all.size(); ++i) {
    pts.points.row(i) = all[i].position;
    pts.verts.push_back({std::int64_t(i)});
    u(i, 0) = all[i].value;
    ty(i, 0) = int(all[i].type);
    split(i, 0) = all[i].split_multiplicity;
    merge(i, 0) = all[i].merge_multiplicity;
    vid(i, 0) = all[i].vertex;
  }
  pts.point_data = {{"u", u, false}, {"critical_type", ty, true}, {"split", split, true},
                    {"merge", merge, true}, {"tet_vertex", vid, true}};
  const std::filesystem::path out(o.output);
  const std::string crit = (out.parent_path() / (out.stem().string() + "_critical.vtp")).string();
  write_vtp(crit, pts);
  const std::string sweep_file = (out.parent_path() / (out.stem().string() + "_sweep.json")).string();
  SweepConfig used = explicit_sweep_config(s.config, s.constraints, s.surface, s.tet);
  if (o.setup.tet_size > 0) used.tet_size = o.setup.tet_size;
  used.repair = o.setup.repair || s.config.repair;
  write_sweep_config(sweep_file, used,
                     "sweep design of " + s.name + " (" + s.constraints.description +
                         "), written by hexsweep field; pass it back with -c to reproduce these constraints");

  char line[1024];
  std::snprintf(line, sizeof line,
                "%s: %ld tet vertices, %ld tets; %s; %zu min / %zu max vertices; solver %s, residual %.2e, "
                "max principle violation %.2e, negative cot weights %d of %d; %zu saddles (%d splits, %d merges), "
                "%zu unintended extrema; tetrahedralize %.2fs, field %.2fs -> %s, %s, %s",
                s.name.c_str(), long(m.V.rows()), long(m.T.rows()), s.constraints.description.c_str(),
                s.constraints.min_vertices.size(), s.constraints.max_vertices.size(), s.field.solver.c_str(),
                s.field.residual, s.field.max_principle_violation, s.field.negative_weights, s.field.edges,
                s.critical.saddles.size(), s.critical.splits(), s.critical.merges(),
                s.critical.unintended_extrema.size(), s.seconds_tet, s.seconds_field, o.output.c_str(), crit.c_str(), sweep_file.c_str());
  std::cout << line << "\n";
  for (const auto& p : s.critical.saddles) std::cout << "  " << describe_point(p) << "\n";
  std::cout.flush();
}

}  // namespace

void add_field_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto opts = std::make_shared<FieldOptions>();
  auto* cmd = app.add_subcommand("field", "Harmonic sweep field u on the tet mesh, with its critical points");
  add_sweep_setup_options(cmd, opts->setup);
  cmd->add_option("-o,--output", opts->output, "Tet mesh with point data u (.vtu)")
      ->required()
      ->check(CLI::Validator(
          [](std::string& p) -> std::string {
            return std::filesystem::path(p).extension() == ".vtu" ? "" : "the output must end in .vtu";
          },
          "OUT.vtu"));
  cmd->callback([opts, &run, &global] { run = [opts, &global] { run_field(*opts, global); }; });
}

}  // namespace hexsweep::cli
