#include "sweep/hexmesh_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "mesh/error.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"

namespace hexsweep {

double HexmeshPipelineResult::total_seconds() const {
  double s = 0;
  for (const auto& t : times) s += t.seconds;
  return s;
}

namespace {

double component_area(const SliceComponent& c) {
  double a = 0;
  for (int f = 0; f < c.F.rows(); ++f) {
    const Vec3 p = c.V.row(c.F(f, 0)), q = c.V.row(c.F(f, 1)), r = c.V.row(c.F(f, 2));
    a += 0.5 * (q - p).cross(r - p).norm();
  }
  return a;
}

}  // namespace

LayoutConfig sweep_layout_config(const std::vector<SliceComponent>& slices, const HexmeshPipelineConfig& config) {
  LayoutConfig lc = config.layout;
  if (lc.resolution.n_u <= 0 && !slices.empty()) {
    double h = lc.target_edge;
    if (h <= 0) {
      std::vector<double> areas;
      for (const auto& s : slices) areas.push_back(component_area(s));
      std::nth_element(areas.begin(), areas.begin() + long(areas.size() / 2), areas.end());
      h = std::sqrt(areas[areas.size() / 2]) / std::max(1.0, config.cells_across);
    }
    lc.resolution = choose_layout_resolution(slices, h);
    if (config.resolution_u > 0) lc.resolution.n_u = config.resolution_u;
    if (config.resolution_v > 0) {
      lc.resolution.n_ring = std::max(1, int(std::lround(double(lc.resolution.n_ring) * config.resolution_v /
                                                         std::max(1, lc.resolution.n_v))));
      lc.resolution.n_v = config.resolution_v;
    }
  }
  return lc;
}

HexmeshPipelineResult run_hexmesh_pipeline(const SurfaceMesh& input, const std::string& name,
                                           const HexmeshPipelineConfig& config) {
  using Clock = std::chrono::steady_clock;
  HexmeshPipelineResult r;
  r.name = name;
  auto t = Clock::now();
  auto lap = [&](const char* stage) {
    const auto now = Clock::now();
    r.times.push_back({stage, std::chrono::duration<double>(now - t).count()});
    t = now;
  };
  if (config.resolution_u < 0 || config.resolution_v < 0 || config.resolution_w < 0)
    throw ConfigError("resolution values must be positive (0: automatic)");

  // Progress: stage k of hexmesh_pipeline_stages, announced when it starts.
  int stage = 0;
  auto starting = [&](const char* what) {
    if (config.progress) config.progress(what, ++stage, hexmesh_pipeline_stages);
  };
  starting("validate");
  r.surface = validate_surface(input, name, config.validation);
  lap("validate");

  TetrahedralizeConfig tc = config.tetra;
  if (config.sweep.tet_size > 0) tc.tet_size = config.sweep.tet_size;
  starting("tetrahedralize");
  r.tets = tetrahedralize_input(r.surface.mesh, tc, name);
  lap("tetrahedralize");

  starting("field");
  // Config vertex indices are rows of the input file; validation may renumber.
  r.constraints = resolve_constraints(config.sweep, r.surface.mesh, r.tets, r.surface.input_vertex);
  r.field = solve_harmonic(r.tets, r.constraints.min_vertices, r.constraints.max_vertices);
  {
    std::vector<char> constrained(size_t(r.tets.V.rows()), 0);
    for (int v : r.constraints.min_vertices) constrained[size_t(v)] = 1;
    for (int v : r.constraints.max_vertices) constrained[size_t(v)] = 1;
    r.critical = classify_critical_points(r.tets, r.field.u, constrained);
  }
  lap("field");

  starting("slices");
  r.levels = extract_level_sets(r.tets, r.field.u, config.sweep.slices);
  for (const LevelSet& ls : r.levels)
    if (ls.components.size() != 1) {
      std::ostringstream msg;
      msg << name << ": level set " << ls.level << " (u = " << ls.value << ") has " << ls.components.size()
          << " components: the sweep bifurcates";
      if (!r.critical.saddles.empty()) msg << " (" << r.critical.saddles.size() << " saddles in the field)";
      msg << "; bifurcations are not supported yet, choose other min/max constraints";
      throw TopologyError(msg.str());
    }
  require_disk_slices(r.levels);
  flatten_level_sets(r.levels);
  for (const LevelSet& ls : r.levels) r.sweep_slices.push_back(ls.components[0]);
  lap("slices");

  starting("layouts");
  const LayoutConfig lc = sweep_layout_config(r.sweep_slices, config);
  r.layouts = build_layouts(r.sweep_slices, lc, &r.layout_stats);
  for (const DroppedSlice& d : r.layout_stats.dropped)
    r.warnings.push_back("slice " + std::to_string(d.level) + " left out of the sweep: its layout failed (" + d.reason +
                         ")");
  lap("layouts");

  starting("hexes");
  HexStageConfig hc = config.hex;
  if (config.resolution_w > 0) hc.assemble.n_w = config.resolution_w;
  const SurfaceProjector projector(r.surface.mesh);
  r.hex = hexmesh_from_layouts(chain_graph(r.layouts), r.surface.mesh, projector, hc);
  r.times.push_back({"assemble", r.hex.seconds_assemble});
  r.times.push_back({"optimize", r.hex.seconds_optimize});
  r.times.push_back({"quality", r.hex.seconds_quality});
  t = Clock::now();
  return r;
}

}  // namespace hexsweep
