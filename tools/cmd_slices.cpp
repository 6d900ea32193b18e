// `hexsweep slices [INPUT] [-c CONFIG] [--slices N] [--allow-holes] [--layout] -o DIR`:
// the sweep's level sets, each component as DIR/slice_<k>_<c>.vtp (3D points,
// flattened coordinates `uv` as point data) and DIR/slices.json (per-slice
// value, components, disk check, flattening method, distortion; saddles).
// With --layout also the five-patch quad layout of every slice
// (DIR/layout_<k>_<c>.vtp: quads with patch id, corners p_c and q_c, medial
// axis) and DIR/corners.vtp (the four corner chains, raw and smoothed), exactly
// as `hexsweep run` builds them (lib/skeleton2d, lib/sweep/hexmesh_pipeline.h);
// for a sweep that splits and merges, per branch (corners_<branch>.vtp, and
// "branches" in slices.json with each branch's levels and layout size), and
// the junctions' hexes as assembled (DIR/junctions.vtu: cell data
// layout_patch 7 W-to-part stacks, 8 crotch stacks on the saddle patches, 9
// bridges; scaled_jacobian before optimisation), the saddle patches as quads
// (DIR/saddle_patches.vtp) and their top rows, the separatrices across the
// saddles, as polylines (DIR/separatrices.vtp), both with cell data event,
// cut, arch ("saddle_patches" in slices.json).
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "geometry/surface_projector.h"
#include "io/vtk_writer.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"
#include "quality/scaled_jacobian.h"
#include "skeleton2d/layout_vtp.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"
#include "sweep/branching_sweep.h"
#include "sweep/hexmesh_pipeline.h"
#include "sweep_setup.h"

namespace hexsweep::cli {
namespace {

struct SlicesOptions {
  SweepSetupOptions setup;
  std::string output;
  int slices = 0;  // 0: config's (default 200)
  bool allow_holes = false;
  bool layout = false;
};

// The saddle patches as quads (saddle_patches.vtp) and their top rows, the
// separatrices across the saddles, as polylines (separatrices.vtp), with
// cell data event, cut and arch (bifurcation_junction.h); only the points
// they use. Returns the slices.json entry.
nlohmann::json write_saddle_patches(const BranchingSweep& bs, const std::string& dir) {
  const Eigen::MatrixXd& V = bs.hexes.mesh.V;
  std::vector<std::int64_t> compact(size_t(V.rows()), -1);
  std::vector<int> used;
  auto point = [&](int v) {
    if (compact[size_t(v)] < 0) compact[size_t(v)] = std::int64_t(used.size()), used.push_back(v);
    return compact[size_t(v)];
  };
  VtkPolyData quads, curves;
  std::vector<double> qe, qc, qa, ce, cc, ca;
  nlohmann::json list = nlohmann::json::array();
  for (const SaddlePatch& sp : bs.saddle_patches) {
    const Eigen::Index nr = sp.grid.rows() - 1, nv = sp.grid.cols() - 1;
    for (Eigen::Index r = 0; r < nr; ++r)
      for (Eigen::Index i = 0; i < nv; ++i) {
        quads.polys.push_back({point(sp.grid(r, i)), point(sp.grid(r, i + 1)), point(sp.grid(r + 1, i + 1)),
                               point(sp.grid(r + 1, i))});
        qe.push_back(sp.event), qc.push_back(sp.cut), qa.push_back(sp.arch);
      }
    std::vector<std::int64_t> line;
    for (Eigen::Index i = 0; i <= nv; ++i) line.push_back(point(sp.grid(nr, i)));
    curves.lines.push_back(std::move(line));
    ce.push_back(sp.event), cc.push_back(sp.cut), ca.push_back(sp.arch);
    const SweepEvent& e = bs.summary.structure.events[size_t(sp.event)];
    list.push_back({{"event", sp.event},
                    {"kind", e.kind == SweepEvent::Kind::split ? "split" : "merge"},
                    {"u", e.value},
                    {"cut", sp.cut},
                    {"arch", sp.arch},
                    {"cells", {nv, nr}}});
  }
  Eigen::MatrixX3d P(Eigen::Index(used.size()), 3);
  for (size_t k = 0; k < used.size(); ++k) P.row(Eigen::Index(k)) = V.row(used[k]);
  auto column = [](const std::vector<double>& x) {
    return Eigen::MatrixXd(Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size())));
  };
  quads.points = P;
  curves.points = P;
  quads.cell_data = {{"event", column(qe), true}, {"cut", column(qc), true}, {"arch", column(qa), true}};
  curves.cell_data = {{"event", column(ce), true}, {"cut", column(cc), true}, {"arch", column(ca), true}};
  write_vtp(dir + "/saddle_patches.vtp", quads);
  write_vtp(dir + "/separatrices.vtp", curves);
  return {{"file", "saddle_patches.vtp"}, {"separatrices", "separatrices.vtp"}, {"patches", list}};
}

// Layouts of the sweep as `run` builds them, written as .vtp: one chain, or
// with splits and merges (or several cuts) per branch (branching_sweep.h), the
// corner chains then in corners_<branch>.vtp, the junctions' hexes and (into
// *saddle_patches, the slices.json entry) the saddle patches. Returns the
// branches for slices.json (empty for one chain).
nlohmann::json write_layouts(const std::vector<LevelSet>& levels, const SweepSetup& s, const std::string& dir,
                             nlohmann::json* saddle_patches) {
  std::vector<SliceComponent> all;
  bool chain = true;
  for (const LevelSet& ls : levels) {
    chain = chain && ls.components.size() == 1;
    for (const SliceComponent& c : ls.components) {
      if (!c.is_disk)
        throw TopologyError("--layout: level set " + std::to_string(ls.level) + " (u = " +
                            std::to_string(ls.value) + ") component " + std::to_string(c.component) +
                            " is not a disk; layouts need every slice to be one");
      all.push_back(c);
    }
  }
  const LayoutConfig config = sweep_layout_config(all, HexmeshPipelineConfig{});
  if (chain) {
    LayoutStats stats;
    const std::vector<SliceLayout> layouts = build_layouts(all, config, &stats);
    write_layouts_vtp(dir, layouts, &stats, &all);
    return nlohmann::json::array();
  }
  const SurfaceProjector projector(s.surface);
  const BranchingSweep bs = branching_sweep(levels, s.tet, s.field.u, projector, config, AssembleConfig{},
                                            sweep_cuts(s.tet, s.cuts));
  nlohmann::json branches = nlohmann::json::array();
  for (size_t b = 0; b < bs.layouts.size(); ++b) {
    const std::string corners = "corners_" + std::to_string(b) + ".vtp";
    write_layouts_vtp(dir, bs.layouts[b], &bs.stats[b], &bs.slices[b], corners);
    const LayoutResolution& res = bs.summary.resolution[b];
    const SweepBranch& br = bs.summary.structure.branches[b];
    branches.push_back({{"branch", b},
                        {"levels", {br.slices.front()[0], br.slices.back()[0]}},
                        {"resolution", {res.n_u, res.n_v, res.n_ring}},
                        {"layouts", bs.layouts[b].size()},
                        {"corners", corners}});
  }
  // The junctions as assembled (before optimisation): the W-to-part stacks,
  // the crotch stacks on the saddle patches and the bridges.
  const HexMesh& m = bs.hexes.mesh;
  std::vector<int> junction;
  for (Eigen::Index h = 0; h < m.H.rows(); ++h)
    if (bs.hexes.hex_patch[h] >= 7) junction.push_back(int(h));
  if (!junction.empty()) {
    Eigen::MatrixXi cells(Eigen::Index(junction.size()), 8);
    Eigen::MatrixXd patch(Eigen::Index(junction.size()), 1), sj(Eigen::Index(junction.size()), 1);
    const Eigen::VectorXd all_sj = scaled_jacobians(m);
    for (size_t k = 0; k < junction.size(); ++k) {
      cells.row(Eigen::Index(k)) = m.H.row(junction[k]);
      patch(Eigen::Index(k), 0) = bs.hexes.hex_patch[junction[k]];
      sj(Eigen::Index(k), 0) = all_sj[junction[k]];
    }
    write_vtu(dir + "/junctions.vtu", m.V, cells, vtk_hexahedron, {},
              {{"layout_patch", patch, true}, {"scaled_jacobian", sj, false, true}});
  }
  if (!bs.saddle_patches.empty()) *saddle_patches = write_saddle_patches(bs, dir);
  return branches;
}

nlohmann::json point_json(const CriticalPoint& p) {
  return {{"vertex", p.vertex},
          {"u", p.value},
          {"position", {p.position.x(), p.position.y(), p.position.z()}},
          {"type", critical_type_name(p.type)},
          {"split", p.split_multiplicity},
          {"merge", p.merge_multiplicity},
          {"on_surface", p.on_boundary}};
}

void write_component(const std::string& path, const SliceComponent& c) {
  VtkPolyData poly;
  poly.points = c.V;
  for (int f = 0; f < c.F.rows(); ++f) poly.polys.push_back({c.F(f, 0), c.F(f, 1), c.F(f, 2)});
  if (c.uv.rows() == c.V.rows()) poly.point_data.push_back({"uv", c.uv, false});
  poly.point_data.push_back({"t", c.t, false});
  poly.point_data.push_back({"tet_edge", c.edge.cast<double>(), true});
  poly.cell_data.push_back({"tet", c.tet.cast<double>(), true});
  write_vtp(path, poly);
}

void run_slices(const SlicesOptions& o, const GlobalOptions& global) {
  auto say = [&](const std::string& line) {
    if (!global.quiet) std::cerr << "hexsweep: " << line << "\n";
  };
  const SweepSetup s = prepare_sweep(o.setup, say);
  const int n = o.slices > 0 ? o.slices : s.config.slices;
  const bool allow_holes = o.allow_holes || s.config.allow_holes;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::vector<double> saddles;  // the same levels as hexmesh and run
  for (const CriticalPoint& p : s.critical.saddles) saddles.push_back(p.value);
  std::vector<LevelSet> levels = extract_level_sets(s.tet, s.field.u, sweep_level_values(n, saddles));
  if (!allow_holes) require_disk_slices(levels);
  const auto t1 = clock::now();
  flatten_level_sets(levels);
  const auto t2 = clock::now();

  std::error_code ec;
  std::filesystem::create_directories(o.output, ec);
  if (ec) throw OutputError(o.output, "cannot create the directory: " + ec.message());
  nlohmann::json j;
  j["model"] = s.name;
  j["config"] = o.setup.config.empty() ? nlohmann::json() : nlohmann::json(o.setup.config);
  j["constraints"] = {{"description", s.constraints.description},
                      {"min_vertices", s.constraints.min_vertices.size()},
                      {"max_vertices", s.constraints.max_vertices.size()}};
  j["tet_mesh"] = {{"vertices", s.tet.V.rows()}, {"tets", s.tet.T.rows()}};
  j["field"] = {{"solver", s.field.solver},
                {"residual", s.field.residual},
                {"max_principle_violation", s.field.max_principle_violation},
                {"negative_cot_weights", s.field.negative_weights},
                {"edges", s.field.edges}};
  j["saddles"] = nlohmann::json::array();
  for (const auto& p : s.critical.saddles) j["saddles"].push_back(point_json(p));
  j["unintended_extrema"] = nlohmann::json::array();
  for (const auto& p : s.critical.unintended_extrema) j["unintended_extrema"].push_back(point_json(p));
  j["slices"] = nlohmann::json::array();
  int comps = 0, disks = 0, tutte = 0;
  for (const LevelSet& ls : levels) {
    nlohmann::json lj = {{"level", ls.level}, {"value", ls.value}, {"components", nlohmann::json::array()}};
    for (const SliceComponent& c : ls.components) {
      const std::string file = "slice_" + std::to_string(ls.level) + "_" + std::to_string(c.component) + ".vtp";
      write_component((std::filesystem::path(o.output) / file).string(), c);
      ++comps;
      disks += c.is_disk;
      tutte += c.flattening == "tutte";
      lj["components"].push_back({{"component", c.component},
                                  {"file", file},
                                  {"vertices", c.V.rows()},
                                  {"triangles", c.F.rows()},
                                  {"is_disk", c.is_disk},
                                  {"boundary_loops", c.boundary_loops.size()},
                                  {"euler_characteristic", euler_characteristic(c)},
                                  {"flattening", c.flattening},
                                  {"area_distortion", c.area_distortion},
                                  {"angle_distortion", c.angle_distortion}});
    }
    j["slices"].push_back(lj);
  }
  if (o.layout) {
    nlohmann::json saddle_patches;
    j["branches"] = write_layouts(levels, s, o.output, &saddle_patches);
    if (!saddle_patches.is_null()) j["saddle_patches"] = saddle_patches;
  }
  const std::string summary = (std::filesystem::path(o.output) / "slices.json").string();
  write_file_atomically(summary, [&](std::ostream& out) { out << std::setw(1) << j << "\n"; });
  const auto t3 = clock::now();
  auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: %d slices, %d components (%d disks, %d flattened by the Tutte fallback); %zu saddles "
                "(%d splits, %d merges); tetrahedralize %.2fs, field %.2fs, slices %.2fs, flattening %.2fs, "
                "write %.2fs -> %s",
                s.name.c_str(), n, comps, disks, tutte, s.critical.saddles.size(), s.critical.splits(),
                s.critical.merges(), s.seconds_tet, s.seconds_field, sec(t0, t1), sec(t1, t2), sec(t2, t3),
                summary.c_str());
  std::cout << line << "\n";
  for (const auto& p : s.critical.saddles) std::cout << "  " << describe_point(p) << "\n";
  std::cout.flush();
}

}  // namespace

void add_slices_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto opts = std::make_shared<SlicesOptions>();
  auto* cmd = app.add_subcommand("slices", "Level-set slices of the sweep field, flattened (LSCM)");
  add_sweep_setup_options(cmd, opts->setup);
  cmd->add_option("--slices", opts->slices, "Number of level sets (default: config's \"slices\", else 200)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--allow-holes", opts->allow_holes, "Keep slices with holes (for inspection) instead of failing");
  cmd->add_flag("--layout", opts->layout,
                "Also write the five-patch quad layout of every slice and the corner chains (layout_*.vtp, corners.vtp)");
  cmd->add_option("-o,--output", opts->output, "Output directory")->required();
  cmd->callback([opts, &run, &global] { run = [opts, &global] { run_slices(*opts, global); }; });
}

}  // namespace hexsweep::cli
