#include "sweep_setup.h"

#include <chrono>
#include <cstdio>

#include "io/read_surface.h"
#include "shapes/procedural.h"
#include "tetra/tetrahedralize.h"
#include "validate/validate_surface.h"

namespace hexsweep::cli {

SweepSetup prepare_sweep(const SweepSetupOptions& o, const std::function<void(const std::string&)>& say) {
  using clock = std::chrono::steady_clock;
  auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  SweepSetup s;
  const auto t0 = clock::now();
  // Config first: a bad config fails before any expensive work.
  if (!o.config.empty()) s.config = read_sweep_config(o.config);
  SurfaceMesh raw;
  if (o.input.empty()) {
    raw = shapes::twisted_u_tube();
    s.name = "built-in twisted U-tube";
  } else {
    std::vector<std::string> notes;
    raw = read_surface(o.input, &notes);
    for (const auto& n : notes) say(n);
    s.name = o.input;
  }
  ValidationOptions vopt;
  vopt.largest_component = o.largest_component;
  vopt.repair = o.repair || s.config.repair;
  const ValidatedSurface valid = validate_surface(raw, s.name, vopt);
  for (const auto& w : valid.warnings) say("warning: " + w);
  s.surface = valid.mesh;
  const auto t1 = clock::now();
  TetrahedralizeConfig tc;
  if (o.tet_size > 0) tc.tet_size = o.tet_size;
  else if (s.config.tet_size > 0) tc.tet_size = s.config.tet_size;
  s.tet = tetrahedralize_input(s.surface, tc, s.name);
  // Cuts (docs/config.md): the field is solved on the cut-open tets.
  if (!s.config.cuts.empty()) {
    CutTets cut = cut_tets(s.tet, s.config.cuts, s.config.source);
    s.tet = std::move(cut.tets);
    s.cuts = std::move(cut.cuts);
  }
  const auto t2 = clock::now();
  s.constraints = resolve_constraints(s.config, s.surface, s.tet, valid.input_vertex, s.cuts);
  for (const auto& n : s.constraints.notes) say("warning: " + n);
  s.field = solve_harmonic(s.tet, s.constraints.min_vertices, s.constraints.max_vertices);
  std::vector<char> fixed(s.tet.V.rows(), 0);
  for (int v : s.constraints.min_vertices) fixed[v] = 1;
  for (int v : s.constraints.max_vertices) fixed[v] = 1;
  s.critical = classify_critical_points(s.tet, s.field.u, fixed);
  const auto t3 = clock::now();
  s.seconds_read = sec(t0, t1);
  s.seconds_tet = sec(t1, t2);
  s.seconds_field = sec(t2, t3);
  if (s.field.max_principle_violation > 1e-9) {
    char line[160];
    std::snprintf(line, sizeof line, "warning: the field leaves [0, 1] by %.3g (maximum principle)",
                  s.field.max_principle_violation);
    say(line);
  }
  for (const auto& p : s.critical.unintended_extrema)
    say("warning: unintended " + describe_point(p) + " (a local extremum away from the constraints)");
  return s;
}

std::string describe_point(const CriticalPoint& p) {
  char line[256];
  const std::string kind =
      p.type == CriticalType::saddle ? std::string(saddle_kind(p)) + " saddle" : critical_type_name(p.type);
  std::snprintf(line, sizeof line, "%s at vertex %d, u = %.6f, (%.6g, %.6g, %.6g)%s", kind.c_str(), p.vertex,
                p.value, p.position.x(), p.position.y(), p.position.z(),
                p.on_boundary ? " on the surface" : " inside");
  std::string s = line;
  if (p.split_multiplicity > 1 || p.merge_multiplicity > 1)
    s += " (multiplicity " + std::to_string(std::max(p.split_multiplicity, p.merge_multiplicity)) + ")";
  return s;
}

void add_sweep_setup_options(CLI::App* cmd, SweepSetupOptions& o) {
  cmd->add_option("input", o.input,
                  "Closed surface (.off .obj .stl .ply); without it the built-in twisted U-tube is used");
  cmd->add_option("-c,--config", o.config, "Sweep config JSON (docs/config.md); default: automatic constraints");
  cmd->add_option("--tet-size", o.tet_size,
                  "Target tet edge length relative to the bounding-box diagonal (default: config or 0.03)")
      ->check(CLI::Range(0.002, 1.0));
  cmd->add_flag("--largest-component", o.largest_component,
                "Keep only the component enclosing the largest volume instead of failing");
  cmd->add_flag("--repair", o.repair, "Repair the input surface first (as in hexsweep run --repair)");
}

}  // namespace hexsweep::cli
