#include "pipeline/run_pipeline.h"

#include <tbb/task_group.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <sstream>

#include "field/sweep_config_json.h"
#include "iga_export/mfem_nurbs.h"
#include "iga_export/multipatch_io.h"
#include "io/read_surface.h"
#include "io/volume_mesh_io.h"
#include "io/vtk_writer.h"
#include "io/write_surface.h"
#include "mesh/error.h"
#include "pipeline/base_complex_polydata.h"
#include "pipeline/builtin_example.h"
#include "pipeline/stage_meter.h"
#include "pipeline/staged_directory.h"
#include "report/report_blocks.h"
#include "report/report_html.h"
#include "report/report_pictures.h"
#include "report/report_spline.h"
#include "spline/fit_multipatch.h"

namespace hexsweep {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The stages after the hex mesh, for progress lines (the hex-mesh pipeline's
// own stages come first).
constexpr int kLaterStages = 4;  // fit + certify, export, report, commit

// The sections from the slices on (input and tet come from their stages).
void fill_hex_sections(const HexmeshPipelineResult& r, RunReport& rep) {
  SlicesReport sl;
  sl.count = int(r.levels.size());
  for (const CriticalPoint& s : r.critical.saddles)
    sl.saddles.push_back(
        {s.value, {s.position.x(), s.position.y(), s.position.z()}, saddle_kind(s), s.on_boundary});
  rep.slices = sl;

  const HexStageResult& h = r.hex;
  HexReport hx;
  hx.elements = h.mesh.H.rows();
  hx.scaled_jacobian.min = h.quality.min;
  hx.scaled_jacobian.mean = h.quality.mean;
  hx.scaled_jacobian.histogram.edges = h.quality.bin_edges;
  for (int c : h.quality.histogram) hx.scaled_jacobian.histogram.counts.push_back(c);
  hx.inverted = h.quality.inverted;
  for (Eigen::Index e = 0; e < h.scaled_jacobian.size() && hx.inverted_ids.size() < 20; ++e)
    if (h.scaled_jacobian[e] <= 0) hx.inverted_ids.push_back(e);
  hx.folded_inside = (long long)h.folded_inside.size();
  for (size_t k = 0; k < h.folded_inside.size() && k < 20; ++k)
    hx.folded_inside_ids.push_back(h.folded_inside[k]);
  hx.volume_error = h.fidelity.volume_error;
  hx.input_to_hex = h.fidelity.input_to_hex;
  hx.hex_to_input = h.fidelity.hex_to_input;
  for (int end = 0; end < 2; ++end)
    hx.ends.push_back({end == 0 ? "min" : "max", h.sweep.padded[size_t(end)] ? "padded" : "cap",
                       h.sweep.rim_angle[size_t(end)], h.sweep.end_reason[size_t(end)]});
  hx.features = HexReport::Features{h.feature_chains, h.optimization.feature_chains_snapped,
                                    h.optimization.feature_chains_short, h.feature_corners,
                                    h.optimization.feature_corners_snapped};
  hx.shape = HexReport::Shape{h.aspect.mean, h.aspect.max, h.aspect.edge_ratio_max, h.shear.mean_deg,
                              h.shear.max_deg};
  hx.optimizer_rounds = h.optimization.rounds;
  if (h.optimization.untangle_ran) {
    HexReport::Untangle u{h.optimization.untangle_inverted_before,
                          h.optimization.untangle_inverted_after,
                          h.optimization.untangle_steps,
                          h.optimization.untangle_vertices,
                          {},
                          h.optimization.seconds_untangle};
    for (const UntangleRegion& g : h.optimization.untangle_regions)
      u.region_vertices.push_back(g.movable_vertices);
    hx.untangle = u;
  }
  if (r.branching) {
    const BranchingSummary& b = *r.branching;
    HexReport::Branching xb;
    xb.bifurcation = b.bifurcation;
    auto event_name = [&](int e) {
      return std::string(b.structure.events[size_t(e)].kind == SweepEvent::Kind::split ? "split " : "merge ") +
             std::to_string(e);
    };
    for (size_t i = 0; i < b.structure.branches.size(); ++i) {
      const SweepBranch& s = b.structure.branches[i];
      HexReport::Branching::Branch x;
      x.first_level = s.slices.front()[0];
      x.last_level = s.slices.back()[0];
      x.slices = i < b.slices.size() ? b.slices[i] : int(s.slices.size());
      x.layers = i < b.layers.size() ? b.layers[i] : 0;
      const LayoutResolution& res = b.resolution[i];
      x.resolution = {res.n_u, res.n_v, res.n_ring};
      x.start = s.start_event < 0 ? "min" : event_name(s.start_event);
      x.end = s.end_event < 0 ? "max" : event_name(s.end_event);
      for (const SweepClosure& c : b.closures) {
        if (c.to == int(i)) x.start = "cut " + c.where;
        if (c.from == int(i)) x.end = "cut " + c.where;
      }
      if (x.first_level >= 0 && x.last_level < int(r.levels.size()))
        x.u = {r.levels[size_t(x.first_level)].value, r.levels[size_t(x.last_level)].value};
      xb.branches.push_back(x);
    }
    for (size_t e = 0; e < b.structure.events.size(); ++e) {
      const SweepEvent& ev = b.structure.events[e];
      HexReport::Branching::Event x;
      x.kind = ev.kind == SweepEvent::Kind::split ? "split" : "merge";
      x.value = ev.value;
      x.below = ev.below;
      x.above = ev.above;
      if (e < b.junctions.size()) {
        x.hexes = b.junctions[e].hexes;
        x.crotch_hexes = b.junctions[e].crotch_hexes;
        x.bridge_hexes = b.junctions[e].bridge_hexes;
      }
      xb.events.push_back(x);
    }
    for (const SweepClosure& c : b.closures) xb.closures.push_back({c.where, c.from, c.to, c.rotation});
    hx.branching = xb;
  }
  rep.hex = hx;

  BaseComplexReport bc;
  bc.components = int(h.base_complex.blocks.size());
  bc.singular_edges = int(h.base_complex.singular_edges.size());
  bc.singular_curves = h.base_complex.singular_curves;
  bc.singular_nodes = int(h.base_complex.singular_nodes.size());
  rep.base_complex = bc;
}

// sweep.json's description: where the design came from.
std::string sweep_description(const HexmeshPipelineResult& r, const std::string& name) {
  return "sweep design of " + name + " (" + r.constraints.description + "), written by hexsweep " +
         HEXSWEEP_VERSION_STRING + "; pass it back with -c to reproduce the run's constraints";
}

SearchReport search_section(const AutomaticSearch& a) {
  SearchReport x;
  x.winner = a.winner;
  x.reason = a.reason;
  x.screened = a.screened;
  x.width = a.width;
  x.extremities = a.extremities;
  for (const CandidateRecord& c : a.candidates) {
    SearchReport::Candidate y;
    y.label = c.label;
    y.status = c.status;
    y.error = c.error;
    if (c.status == "ranked") {
      y.inverted = c.inverted;
      y.folded_inside = c.folded_inside;
      y.blocks = c.blocks;
      y.min_sj = c.min_sj;
      y.mean_sj = c.mean_sj;
      y.volume_error = c.volume_error;
      y.input_to_hex = c.input_to_hex;
      y.untangled = c.untangled;
    }
    if (c.status == "ranked" || c.status == "failed") y.seconds = c.seconds;
    x.candidates.push_back(y);
  }
  return x;
}

PatchesReport patches_section(const Multipatch& mp, const FitReport& fit, int degree) {
  PatchesReport p;
  p.count = int(mp.patches.size());
  p.degree = degree;
  p.jacobian.min_det_bound = fit.min_det_bound;
  p.jacobian.scaled_min = fit.scaled_jacobian_min;
  p.jacobian.scaled_mean = fit.scaled_jacobian_mean;
  bool all = !mp.patches.empty() && mp.quality.size() == mp.patches.size();
  for (size_t i = 0; i < mp.quality.size(); ++i) {
    const PatchQuality& q = mp.quality[i];
    PatchEntry e;
    e.id = int(i);
    e.status = q.status;
    e.min_det_bound = q.min_det_bound;
    e.scaled_min = q.scaled_jacobian_min;
    e.scaled_mean = q.scaled_jacobian_mean;
    if (q.deviation_max_rel >= 0) {
      e.deviation_max_rel = q.deviation_max_rel;
      e.deviation_rms_rel = q.deviation_rms_rel;
    }
    e.remedy = q.remedy;
    for (int d = 0; d < 3; ++d) e.degree[size_t(d)] = mp.patches[i].basis[size_t(d)].degree;
    all = all && q.status == "certified";
    p.per_patch.push_back(e);
  }
  p.jacobian.certified_positive = all;
  p.interface_gap_max = fit.interface_gap;
  if (fit.deviation_max_rel >= 0) p.surface_deviation = SurfaceDeviationReport{fit.deviation_max_rel, fit.deviation_rms_rel};
  return p;
}

InputReport input_section(const ValidatedSurface& v, const std::string& file) {
  InputReport in;
  in.file = file;
  in.vertices = v.mesh.V.rows();
  in.faces = v.mesh.F.rows();
  in.genus = v.genus;
  in.bbox_diagonal = bounding_box_diagonal(v.mesh.V);
  if (v.repairs) {
    const RepairCounts& c = *v.repairs;
    InputReport::Repairs x;
    x.counts = {{"merged_vertices", c.merged_vertices},
                {"duplicate_faces", c.duplicate_faces},
                {"degenerate_faces", c.degenerate_faces},
                {"unreferenced_vertices", c.unreferenced_vertices},
                {"reoriented_faces", c.reoriented_faces},
                {"split_vertices", c.split_vertices},
                {"stitched_edges", c.stitched_edges},
                {"needle_faces", c.needle_faces},
                {"filled_holes", c.filled_holes},
                {"hole_faces", c.hole_faces},
                {"open_holes", c.open_holes},
                {"self_intersecting_pairs", c.self_intersecting_pairs}};
    x.self_intersections_removed = c.self_intersections_removed;
    x.total = c.total();
    in.repairs = x;
  }
  return in;
}

const char* exit_code_name(ExitCode code) {
  switch (code) {
    case ExitCode::success: return "success";
    case ExitCode::usage: return "usage";
    case ExitCode::bad_input: return "bad_input";
    case ExitCode::bad_config: return "bad_config";
    case ExitCode::unsupported_topology: return "unsupported_topology";
    case ExitCode::quality_failure: return "quality_failure";
    case ExitCode::output_error: return "output_error";
    case ExitCode::internal_error: return "internal_error";
    case ExitCode::time_limit: return "time_limit";
  }
  return "unknown";
}

// What a run has computed so far, for the report of a run that stops early.
struct RunSoFar {
  RunReport report;
  std::string stage = "config";  // the stage running (progress name without its candidate tag)
  StageMeter meter;
  Clock::time_point started = Clock::now();
  void starting(const std::string& what) {
    meter.start(what);
    stage = what.substr(0, what.find(" ("));
  }
};

// A run that stopped with exit 2, 3, 4 or 8: report.json and report.html with
// what was computed before and the error, moved into the output folder
// atomically (only these two files; any other file there is an earlier run's).
// A failure to write them is a warning: the run's own error is what counts.
void write_failure_report(const RunConfig& rc, RunSoFar& so_far, const Error& e,
                          const std::function<void(const std::string&)>& say) {
  RunReport& rep = so_far.report;
  rep.error = ReportError{int(e.code()), exit_code_name(e.code()), e.what(), so_far.stage};
  if (e.code() == ExitCode::time_limit && rep.time_limit) {
    rep.time_limit->reached = true;
    rep.time_limit->stopped.push_back(e.what());
  }
  rep.output_files = {"report.json", "report.html"};
  rep.total_s = seconds_since(so_far.started);
  so_far.meter.finish();
  rep.stage_resources = so_far.meter.stages();
  rep.peak_memory_mb = std::max(so_far.meter.peak_mb().value_or(0.0), peak_memory_mb());
  try {
    StagedDirectory out(rc.output_dir);
    write_report_files(out.path(""), rep, ReportPictures{});
    out.commit();
  } catch (const std::exception& w) {
    say(std::string("warning: could not write the failure report: ") + w.what());
  }
}

}  // namespace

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

SweepEnd parse_sweep_end(const std::string& text) {
  if (text == "auto") return SweepEnd::automatic;
  if (text == "cap") return SweepEnd::cap;
  if (text == "padded") return SweepEnd::padded;
  throw ConfigError("--ends must be auto, cap or padded (got \"" + text + "\")");
}

HexmeshPipelineConfig hexmesh_config(const HexmeshSettings& s) {
  HexmeshPipelineConfig config;
  if (!s.config_file.empty()) config.sweep = read_sweep_config(s.config_file);
  parse_resolution(s.resolution, config);
  if (s.element_size < 0 || !std::isfinite(s.element_size))
    throw ConfigError("--element-size must be a positive length in model units");
  config.layout.target_edge = s.element_size;
  if (s.slices > 0) config.sweep.slices = s.slices;
  if (s.tet_size > 0) config.sweep.tet_size = s.tet_size;
  config.validation.largest_component = s.largest_component;
  config.validation.repair = s.repair || config.sweep.repair;
  if (!s.repaired_surface.empty()) {
    if (!config.validation.repair) throw ConfigError("--repaired-surface needs --repair (or \"repair\": true in the config)");
    // Written as soon as the surface is valid, so it is there even when a later
    // stage fails (e.g. an unsupported topology); atomically, like every output.
    const std::string file = s.repaired_surface;
    config.validation.on_valid = [file](const ValidatedSurface& v) { write_surface(file, v.mesh); };
  }
  config.hex.assemble.ends = parse_sweep_end(s.ends);
  if (!s.bifurcation.empty()) {
    if (s.bifurcation != "basic" && s.bifurcation != "valence5")
      throw ConfigError("--bifurcation must be basic or valence5 (got \"" + s.bifurcation + "\")");
    config.sweep.bifurcation = s.bifurcation;  // so sweep.json reproduces the run
  }
  if (!(s.feature_angle >= 0 && s.feature_angle < 180))
    throw ConfigError("--feature-angle must be in [0, 180) degrees (0: no feature snapping)");
  config.hex.feature_angle = s.feature_angle;
  if (!(s.search_budget >= 0 && std::isfinite(s.search_budget)))
    throw ConfigError("--search-budget must be a number of seconds (0: no budget)");
  config.automatic_budget_seconds = s.search_budget;
  if (s.search_width < 0) throw ConfigError("--search-width must be 0 (automatic) or a number of candidates");
  config.automatic_width = s.search_width;
  if (s.search_after_valid < -1)
    throw ConfigError("--search-after-valid must be -1 (rank every candidate) or a number of candidates");
  config.automatic_after_valid = s.search_after_valid;
  if (!(s.time_limit >= 0 && std::isfinite(s.time_limit)))
    throw ConfigError("--time-limit must be a number of seconds (0: no limit)");
  // The clock starts here, when the command's work starts.
  config.deadline = Deadline::in_seconds(s.time_limit > 0 ? s.time_limit : config.sweep.time_limit);
  return config;
}

SurfaceMesh load_input_surface(const std::string& input, SweepConfig& sweep, std::string& name,
                               const std::function<void(const std::string&)>& say) {
  if (input.empty()) {
    name = builtin_example_name();
    builtin_example_constraints(sweep);
    return builtin_example_surface();
  }
  name = input;
  std::vector<std::string> notes;
  SurfaceMesh surface = read_surface(input, &notes);
  for (const auto& n : notes) say(n);
  return surface;
}

namespace {

// run_pipeline's stages; `so_far` holds the report as far as it got.
RunResult run_stages(const RunConfig& rc, const std::function<void(const std::string&)>& say, RunSoFar& so_far) {
  const auto t_start = so_far.started;
  if (rc.degree < 1 || rc.degree > 6) throw ConfigError("--degree must be between 1 and 6");
  HexmeshPipelineConfig config = hexmesh_config(rc);
  // The fit, certification and export cannot stop half-way and take a time
  // that follows the mesh size (bunny on a loaded machine: 8 s of a 30 s
  // limit): the stages up to the hex mesh get three quarters of the limit.
  const Deadline whole_limit = config.deadline;
  config.deadline = whole_limit.share(0.75);

  // Fail on an unwritable output folder before hours of work, not after.
  StagedDirectory out(rc.output_dir);

  std::string name;
  StageMeter& meter = so_far.meter;
  so_far.starting("read");
  const auto t_read = Clock::now();
  const SurfaceMesh surface = load_input_surface(rc.input, config.sweep, name, say);
  const double seconds_read = seconds_since(t_read);

  RunResult result;
  RunReport& rep = so_far.report;
  rep.timings_s.push_back({"read", seconds_read});

  const int stage_count = hexmesh_pipeline_stages + kLaterStages;
  config.progress = [&](const std::string& what, int k, int) {
    so_far.starting(what);
    std::ostringstream line;
    line << "[" << k << "/" << stage_count << "] " << what << " (" << (100 * (k - 1)) / stage_count << "%)";
    say(line.str());
  };
  TetStageInfo tet_info;
  config.tetra.on_done = [&](const TetStageInfo& i) {
    tet_info = i;
    rep.tet = TetReport{i.vertices, i.tets, i.mesher, i.notes};
  };
  // The repair line goes out as soon as validation is done, so a run that
  // fails later (e.g. a bifurcating sweep) still says what was changed.
  std::string repair_line;
  const auto write_repaired = config.validation.on_valid;
  config.validation.on_valid = [&](const ValidatedSurface& v) {
    if (v.repairs && !v.warnings.empty()) {
      repair_line = v.warnings.front();
      say("warning: " + repair_line);
    }
    rep.input = input_section(v, rc.input);
    rep.warnings = v.warnings;
    if (write_repaired) write_repaired(v);
  };
  if (config.deadline.set()) rep.time_limit = TimeLimitReport{config.deadline.limit(), false, {}};
  const HexmeshPipelineResult r = run_hexmesh_pipeline(surface, name, config);
  rep.warnings.clear();  // collected again below, with the later stages' lines
  int stage = hexmesh_pipeline_stages;
  auto progress = [&](const std::string& what) {
    // The stages after the hex mesh start on a trimmed heap (their peaks would
    // otherwise include the hex stage's freed memory).
    release_free_heap();
    so_far.starting(what);
    ++stage;
    std::ostringstream line;
    line << "[" << stage << "/" << stage_count << "] " << what << " (" << (100 * (stage - 1)) / stage_count << "%)";
    say(line.str());
  };
  std::vector<std::string> all_warnings = r.surface.warnings;
  // The tet stage's work-arounds (fallback mesher, simplified copy) name the input.
  for (const std::string& n : tet_info.notes) all_warnings.push_back(name + ": " + n);
  if (!tet_info.mesher.empty() && tet_info.mesher != "TetGen") all_warnings.push_back(name + ": tets made by " + tet_info.mesher);
  all_warnings.insert(all_warnings.end(), r.warnings.begin(), r.warnings.end());
  for (const auto& w : all_warnings) {
    if (w != repair_line) say("warning: " + w);
    rep.warnings.push_back(w);
  }
  for (const auto& t : r.times) rep.timings_s.push_back({t.stage, t.seconds});
  fill_hex_sections(r, rep);
  if (r.search) rep.automatic_search = search_section(*r.search);
  rep.input = input_section(r.surface, rc.input);
  rep.tet = TetReport{r.tets.V.rows(), r.tets.T.rows(), tet_info.mesher, tet_info.notes};
  rep.resolution = std::array<int, 3>{r.layout_stats.resolution.n_u, r.layout_stats.resolution.n_v,
                                      r.hex.sweep.n_w};
  const HexStageResult& h = r.hex;

  if (rep.time_limit) {
    rep.time_limit->stopped = r.time_limit_notes;
    rep.time_limit->reached = !r.time_limit_notes.empty();
  }
  // What the limit cut short after the hex mesh: report, stderr and warnings.
  auto note_time_limit = [&](const std::string& n) {
    rep.time_limit->stopped.push_back(n);
    rep.time_limit->reached = true;
    say("warning: time limit: " + n);
    rep.warnings.push_back("time limit: " + n);
  };

  // Fit one patch per block; certification and deviation happen inside.
  progress("fit + certify");
  FitConfig fit;
  fit.degree = rc.degree;
  fit.spans = rc.spans;
  // The fit ends early enough for certification, the deviation measure and
  // the export, whose times follow the hex count: 4-19 us per hex measured on
  // 2 threads (the built-in U-tube at 1M hexes, cubic patches: 4.5 s; CGAL's
  // camel, 127k, trilinear: 1.4 s; CGAL's dino, 187k hexes of which 21k
  // inverted, trilinear: 3.5 s, its certification subdividing every
  // negative element).
  fit.deadline = whole_limit.earlier(0.5 + 15e-6 * double(h.mesh.H.rows()));
  FitReport fit_report;
  Multipatch mp = fit_multipatch(h.mesh, h.base_complex, fit, &r.surface.mesh, &fit_report);
  rep.timings_s.push_back({"fit", fit_report.seconds_fit});
  rep.timings_s.push_back({"certify", fit_report.seconds_certify + fit_report.seconds_measure});
  rep.patches = patches_section(mp, fit_report, rc.degree);
  if (fit_report.solve_stopped_at_deadline)
    note_time_limit(
        "no least-squares fit ended in the time left: every patch interpolates its hexes (degree 1)");
  if (fit_report.stopped_at_deadline) {
    note_time_limit("the fit's remedies for uncertified patches stopped at the time limit (after " +
                    std::to_string(fit_report.remedy_rounds) + " rounds)");
  }

  progress("export");
  auto t0 = Clock::now();
  // A closed sweep whose layout comes back turned has a knot-vector class
  // that meets itself reversed: G+Smo, GeoPDEs, VTK and HDF5 hold it, MFEM's
  // NURBS format (one direction for a patch's four parallel edges) cannot, so
  // that file is left out with a warning rather than failing the run. Open
  // sweeps can have such a class too (CGAL's turbine, genus 11, at its
  // time-limited automatic design): checked on every run, so the other files
  // and the report are still written.
  bool mfem_skipped = false;
  std::string mfem_text;  // checked here, written below as it is
  {
    try {
      mfem_text = mfem_nurbs_string(mp, "patches.mfem");
    } catch (const OutputError& e) {
      mfem_skipped = true;
      const std::string w = std::string("patches.mfem left out: ") + e.what();
      say("warning: " + w);
      rep.warnings.push_back(w);
    }
  }
  rep.output_files = {"hex.vtu",      "hex.mesh",           "base_complex.vtp", "patches.xml", "patches.mfem",
                      "patches_geopdes.txt", "patches.vtu", "patches.h5",       "sweep.json",  "report.json",
                      "report.html"};
  if (mfem_skipped) rep.output_files.erase(std::find(rep.output_files.begin(), rep.output_files.end(), "patches.mfem"));
  // Quality verdict: every hex checked (scaled Jacobian of all elements),
  // every patch certified by its Bernstein bound, and the hex mesh fills the
  // input (volume error and input->hex distance within fidelity_limit).
  std::ostringstream problem;
  if (h.quality.inverted > 0) problem << inverted_hex_summary(h);
  if (!fills_shape(h.fidelity, config.fidelity_limit))
    problem << (problem.tellp() > 0 ? ", " : "") << "the hex mesh misses part of the shape (volume error "
            << 100 * h.fidelity.volume_error << "%, input->hex distance " << 100 * h.fidelity.input_to_hex
            << "% of the diagonal; limit " << 100 * config.fidelity_limit << "%)";
  const int certified = certified_patch_count(*rep.patches);
  if (certified < rep.patches->count)
    problem << (problem.tellp() > 0 ? ", " : "") << (rep.patches->count - certified) << " of "
            << rep.patches->count << " patches not certified";
  result.quality_problem = problem.str();
  result.quality_ok = result.quality_problem.empty();
  if (!result.quality_ok) rep.warnings.push_back("quality: " + result.quality_problem);

  // The files, and beside them the report's tables and pictures (which read
  // the hex mesh and the patches, not the files): all independent, run
  // concurrently (each writer is itself parallel where it can be). The first
  // error is rethrown by wait(); every file is in the staging folder, so a
  // failure leaves the output folder as it was. report.json and report.html
  // are written after the files: they hold the export's time.
  ReportPictureSections page_pictures;
  double seconds_export = 0;
  {
    const VtkEncoding encoding = rc.ascii ? VtkEncoding::ascii : VtkEncoding::zlib;
    // Built in place (an initializer list would copy each per-hex array once more).
    std::vector<VtkArray> cell_data(4);
    cell_data[0] = {"scaled_jacobian", h.scaled_jacobian, false, true};
    cell_data[1] = {"block", h.base_complex.hex_block.cast<double>(), true};
    cell_data[2] = {"layout_patch", h.sweep.hex_patch.cast<double>(), true};
    cell_data[3] = {"layer", h.sweep.hex_layer.cast<double>(), true};
    std::mutex end_mutex;
    auto file = [&](std::function<void()> write) {
      return [&, write] {
        write();
        const double s = seconds_since(t0);
        const std::lock_guard<std::mutex> lock(end_mutex);
        seconds_export = std::max(seconds_export, s);
      };
    };
    tbb::task_group tasks;
    tasks.run([&] {
      add_worst_points(mp, *rep.patches);
      rep.base_complex->blocks = block_entries(h.base_complex, h.scaled_jacobian);
      const ReportPictures pictures = report_pictures_from_hex(
          h.mesh, h.base_complex.hex_block, h.base_complex.singular_edges, h.scaled_jacobian);
      page_pictures = render_report_picture_sections(rep, pictures);
    });
    tasks.run(file([&] { write_hex_mesh(out.path("hex.vtu"), h.mesh, {}, cell_data, encoding); }));
    tasks.run(file([&] { write_hex_mesh(out.path("hex.mesh"), h.mesh, {}, cell_data); }));
    tasks.run(file([&] {
      write_vtp(out.path("base_complex.vtp"), base_complex_polydata(h.mesh, h.base_complex), encoding);
    }));
    for (const char* iga : {"patches.xml", "patches_geopdes.txt", "patches.vtu", "patches.h5"})
      tasks.run(file([&, iga] { write_multipatch(out.path(iga), mp, encoding); }));
    if (!mfem_skipped)
      tasks.run(file([&] { write_mfem_nurbs_file(out.path("patches.mfem"), mp, mfem_text); }));
    // The sweep design as a config: `-c sweep.json` reproduces this run's constraints.
    tasks.run(
        file([&] { write_sweep_config(out.path("sweep.json"), r.sweep_used, sweep_description(r, name)); }));
    tasks.wait();
  }
  rep.timings_s.push_back({"export", seconds_export});

  progress("report");
  rep.total_s = seconds_since(t_start);
  if (rep.time_limit && whole_limit.expired()) {
    // With a hex mesh the run delivers it: fit, certify and export run to their end.
    std::ostringstream n;
    n << "the run took " << std::lround(*rep.total_s) << " s, over its " << whole_limit.limit()
      << " s time limit: the fit, certification and export do not stop at it";
    note_time_limit(n.str());
  }
  // Stage peaks reset the kernel's high-water mark: the run's peak is the
  // largest of them (or, where resets are refused, the process's own figure).
  meter.finish();
  rep.stage_resources = meter.stages();
  rep.peak_memory_mb = std::max(meter.peak_mb().value_or(0.0), peak_memory_mb());
  write_report_files(out.path(""), rep, page_pictures);

  progress("commit");
  result.files = out.commit();
  result.report = std::move(rep);
  return result;
}

}  // namespace

RunResult run_pipeline(const RunConfig& rc, const std::function<void(const std::string&)>& say) {
  RunSoFar so_far;
  so_far.report.tool_version = HEXSWEEP_VERSION_STRING;
  so_far.report.command_line = rc.command_line;
  so_far.report.degree = rc.degree;
  try {
    return run_stages(rc, say, so_far);
  } catch (const Error& e) {
    // Bad input, config or topology: a result for batch workflows, so the
    // report says what was computed and why the run stopped. Output and
    // internal errors write nothing (the folder may be the problem).
    if (e.code() == ExitCode::bad_input || e.code() == ExitCode::bad_config ||
        e.code() == ExitCode::unsupported_topology || e.code() == ExitCode::time_limit)
      write_failure_report(rc, so_far, e, say);
    throw;
  }
}

}  // namespace hexsweep
