#include "sweep/hexmesh_pipeline.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <sstream>
#include <tuple>

#include "field/selectors.h"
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

struct PrincipalAxes {
  std::array<Vec3, 3> axis;  // unit, largest spread first
};

// Principal axes of the surface (area-weighted triangle centroids).
PrincipalAxes principal_axes(const SurfaceMesh& s) {
  double total = 0;
  Vec3 mean = Vec3::Zero();
  std::vector<std::pair<Vec3, double>> pts;
  for (int f = 0; f < s.F.rows(); ++f) {
    const Vec3 a = s.V.row(s.F(f, 0)), b = s.V.row(s.F(f, 1)), c = s.V.row(s.F(f, 2));
    const double w = 0.5 * (b - a).cross(c - a).norm();
    pts.push_back({(a + b + c) / 3.0, w});
    mean += w * pts.back().first;
    total += w;
  }
  PrincipalAxes out{{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}};
  if (!(total > 0)) return out;
  mean /= total;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& [p, w] : pts) C += w * (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  for (int k = 0; k < 3; ++k) out.axis[size_t(k)] = eig.eigenvectors().col(2 - k).normalized();
  return out;
}

}  // namespace

bool fills_shape(const HexFidelity& f, double limit) {
  return f.volume_error <= limit && f.input_to_hex <= limit;
}

LayoutConfig sweep_layout_config(const std::vector<SliceComponent>& slices, const HexmeshPipelineConfig& config) {
  LayoutConfig lc = config.layout;
  if (lc.resolution.n_u <= 0 && !slices.empty()) {
    // build_layouts chooses the cells from the matched corners (square cells
    // of edge h along the layout's own sides); the user's directions override.
    if (!(lc.target_edge > 0)) {
      std::vector<double> areas;
      for (const auto& s : slices) areas.push_back(slice_area(s));
      std::nth_element(areas.begin(), areas.begin() + long(areas.size() / 2), areas.end());
      lc.target_edge = std::sqrt(areas[areas.size() / 2]) / std::max(1.0, config.cells_across);
    }
    lc.override_u = config.resolution_u;
    lc.override_v = config.resolution_v;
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

  // Stages 3-6 for one set of sweep constraints.
  auto run_sweep = [&](HexmeshPipelineResult& r, const SweepConfig& sweep, const std::string& tag) {
    auto starting = [&](const char* what) {
      if (config.progress) config.progress(tag.empty() ? std::string(what) : std::string(what) + " " + tag, ++stage,
                                           hexmesh_pipeline_stages);
    };
    auto lap = [&](const char* what) {
      const auto now = Clock::now();
      r.times.push_back({what, std::chrono::duration<double>(now - t).count()});
      t = now;
    };
    starting("field");
    // Config vertex indices are rows of the input file; validation may renumber.
    r.constraints = resolve_constraints(sweep, r.surface.mesh, r.tets, r.surface.input_vertex);
    r.field = solve_harmonic(r.tets, r.constraints.min_vertices, r.constraints.max_vertices);
    {
      std::vector<char> constrained(size_t(r.tets.V.rows()), 0);
      for (int v : r.constraints.min_vertices) constrained[size_t(v)] = 1;
      for (int v : r.constraints.max_vertices) constrained[size_t(v)] = 1;
      r.critical = classify_critical_points(r.tets, r.field.u, constrained);
    }
    lap("field");

    starting("slices");
    r.levels = extract_level_sets(r.tets, r.field.u, sweep.slices);
    bool branching = false;
    for (const LevelSet& ls : r.levels) branching = branching || ls.components.size() != 1;
    require_disk_slices(r.levels);
    flatten_level_sets(r.levels);
    for (const LevelSet& ls : r.levels)
      for (const SliceComponent& c : ls.components) r.sweep_slices.push_back(c);
    lap("slices");

    starting("layouts");
    const LayoutConfig lc = sweep_layout_config(r.sweep_slices, config);
    HexStageConfig hc = config.hex;
    if (config.resolution_w > 0) hc.assemble.n_w = config.resolution_w;
    const SurfaceProjector projector(r.surface.mesh);
    if (branching) {
      // Splits and merges (paper §5): branches, junctions, one mesh.
      BranchingSweep bs = branching_sweep(r.levels, r.tets, r.field.u, projector, lc, hc.assemble);
      r.layouts.clear();
      for (auto& b : bs.layouts)
        for (auto& L : b) r.layouts.push_back(std::move(L));
      r.layout_stats = std::move(bs.stats.front());
      r.warnings.insert(r.warnings.end(), bs.warnings.begin(), bs.warnings.end());
      std::ostringstream what;
      what << "the sweep branches: " << describe(bs.summary.structure) << "; layouts";
      for (size_t b = 0; b < bs.summary.resolution.size(); ++b) {
        const LayoutResolution& res = bs.summary.resolution[b];
        what << (b ? ", " : " ") << res.n_u << "x" << res.n_v << "+" << res.n_ring;
      }
      if (config.resolution_w > 0) what << "; the W resolution is ignored (every branch takes its layers from its length)";
      r.warnings.push_back(what.str());
      r.branching = bs.summary;
      r.times.push_back({"layouts", bs.seconds_layouts});
      t = Clock::now();
      starting("hexes");
      r.hex = finish_hex_stage(std::move(bs.hexes), bs.seconds_assemble, r.surface.mesh, projector, hc);
    } else {
      r.layouts = build_layouts(r.sweep_slices, lc, &r.layout_stats);
      for (const DroppedSlice& d : r.layout_stats.dropped)
        r.warnings.push_back("slice " + std::to_string(d.level) + " left out of the sweep: its layout failed (" +
                             d.reason + ")");
      lap("layouts");
      starting("hexes");
      r.hex = hexmesh_from_layouts(chain_graph(r.layouts), r.surface.mesh, projector, hc);
    }
    r.times.push_back({"assemble", r.hex.seconds_assemble});
    r.times.push_back({"optimize", r.hex.seconds_optimize});
    r.times.push_back({"quality", r.hex.seconds_quality});
  };

  if (!config.sweep.automatic() || (config.automatic_radii.size() < 2 && !config.automatic_axes)) {
    SweepConfig sweep = config.sweep;
    if (sweep.automatic() && !config.automatic_radii.empty()) sweep.automatic_radius = config.automatic_radii.front();
    run_sweep(r, sweep, "");
    return r;
  }
  // Automatic constraints: the end regions' size decides how the sweep starts
  // and ends (tiny regions give tiny bowl-shaped end slices, large ones cut
  // into the shape), and no single size suits every shape. Try the candidates
  // in order and keep the first with no inverted hex and a minimum scaled
  // Jacobian of at least automatic_good_enough, else the best seen (fewest
  // inverted hexes, then highest minimum); a candidate that fails (a
  // bifurcation, a layout) is skipped; if all fail, the first one's error stands.
  // Candidates: geodesic-diameter end regions of each radius, then slabs at
  // both ends of each principal axis of the surface (largest first): the
  // natural sweep of a box or a beam is face to face, not corner to corner.
  struct Candidate {
    SweepConfig sweep;
    std::string label;
  };
  std::vector<Candidate> candidates;
  for (double radius : config.automatic_radii) {
    Candidate c{config.sweep, ""};
    c.sweep.automatic_radius = radius;
    std::ostringstream l;
    l << "end regions " << 100 * radius << "%";
    c.label = l.str();
    candidates.push_back(c);
  }
  if (config.automatic_axes) {
    const PrincipalAxes axes = principal_axes(r.surface.mesh);
    for (int k = 0; k < 3; ++k) {
      const Vec3 n = axes.axis[k];
      double lo = 1e300, hi = -1e300;
      for (int v = 0; v < r.surface.mesh.V.rows(); ++v) {
        const double p = n.dot(r.surface.mesh.V.row(v).transpose());
        lo = std::min(lo, p);
        hi = std::max(hi, p);
      }
      const double slab = config.automatic_slab * (hi - lo);
      Candidate c{config.sweep, ""};
      c.sweep.min = {halfspace_selector(n, lo + slab)};
      c.sweep.max = {halfspace_selector(-n, -(hi - slab))};
      std::ostringstream l;
      l << "slabs across principal axis " << k + 1 << " (" << n.x() << ", " << n.y() << ", " << n.z() << ")";
      c.label = l.str();
      candidates.push_back(c);
    }
  }
  const HexmeshPipelineResult base = r;
  const int base_stage = stage;
  std::optional<HexmeshPipelineResult> best;
  std::string best_label;
  std::exception_ptr first_error;
  std::ostringstream tried;
  double other_seconds = 0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const SweepConfig& sweep = candidates[i].sweep;
    HexmeshPipelineResult candidate = base;
    stage = base_stage;
    std::ostringstream tag;
    tag << "(automatic, " << candidates[i].label << ", " << i + 1 << " of " << candidates.size() << ")";
    const auto started = Clock::now();
    t = started;
    tried << (i ? "; " : "") << candidates[i].label << ": ";
    try {
      run_sweep(candidate, sweep, tag.str());
    } catch (const Error& e) {
      if (e.code() != ExitCode::unsupported_topology && e.code() != ExitCode::bad_config) throw;
      if (!first_error) first_error = std::current_exception();
      tried << e.what();
      other_seconds += std::chrono::duration<double>(Clock::now() - started).count();
      continue;
    }
    const QualitySummary& q = candidate.hex.quality;
    const HexFidelity& f = candidate.hex.fidelity;
    tried << q.inverted << " inverted, min SJ " << q.min << ", volume error " << 100 * f.volume_error << "%";
    // Fewest inverted hexes, then a mesh that fills the shape (with the best
    // minimum), else the one that misses least of it.
    const auto rank = [&](const HexStageResult& h) {
      const bool fills = fills_shape(h.fidelity, config.fidelity_limit);
      const double miss = std::max(h.fidelity.volume_error, h.fidelity.input_to_hex);
      return std::make_tuple(-h.quality.inverted, fills, fills ? h.quality.min : -miss);
    };
    const bool filled = fills_shape(f, config.fidelity_limit);
    if (!best || rank(candidate.hex) > rank(best->hex)) {
      if (best) other_seconds += best->total_seconds() - base.total_seconds();
      best = std::move(candidate);
      best_label = candidates[i].label;
    } else {
      other_seconds += std::chrono::duration<double>(Clock::now() - started).count();
    }
    if (q.inverted == 0 && q.min >= config.automatic_good_enough && filled) break;
  }
  if (!best) std::rethrow_exception(first_error);
  r = std::move(*best);
  r.constraints.description = "automatic: " + best_label;
  r.warnings.push_back("automatic constraints tried: " + tried.str() + "; kept " + best_label);
  if (other_seconds > 0) r.times.push_back({"other candidates", other_seconds});
  return r;
}

}  // namespace hexsweep
