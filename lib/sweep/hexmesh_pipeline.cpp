#include "sweep/hexmesh_pipeline.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <iomanip>
#include <mutex>
#include <optional>
#include <sstream>

#include "field/sweep_config_json.h"
#include "mesh/error.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"
#include "sweep/automatic_candidates.h"
#include "sweep/closed_sweep.h"

namespace hexsweep {

double HexmeshPipelineResult::total_seconds() const {
  double s = 0;
  for (const auto& t : times) s += t.seconds;
  return s;
}

bool fills_shape(const HexFidelity& f, double limit) {
  return f.volume_error <= limit && f.input_to_hex <= limit;
}

LayoutConfig sweep_layout_config(const std::vector<SliceComponent>& slices, const HexmeshPipelineConfig& config) {
  LayoutConfig lc = config.layout;
  if (lc.resolution.n_u <= 0 && !slices.empty()) {
    // build_layouts chooses the cells from the matched corners (square cells
    // of edge h along the layout's own sides); the user's directions override.
    if (!(lc.target_edge > 0)) {
      lc.target_edge = std::sqrt(median_slice_area(slices)) / std::max(1.0, config.cells_across);
    }
    lc.override_u = config.resolution_u;
    lc.override_v = config.resolution_v;
  }
  return lc;
}

static void check_mesh_size(const SurfaceMesh& surface, const HexmeshPipelineConfig& config) {
  // A length in the wrong units (millimetres for a model in metres) asks for
  // billions of hexes and the run dies out of memory, not with a message.
  const double limit = config.max_hexes;
  std::ostringstream m;
  m.precision(3);
  if (const double h = config.layout.target_edge; h > 0) {
    const double volume = std::abs(enclosed_volume(surface));
    if (volume / (h * h * h) > limit) {
      m << "--element-size " << h << " asks for about " << volume / (h * h * h)
        << " hexes (the shape's volume is " << volume << " cubic model units); at most " << limit
        << " are allowed: use an element size of at least " << std::cbrt(volume / limit);
      throw ConfigError(m.str());
    }
  }
  const double u = config.resolution_u, v = config.resolution_v, w = config.resolution_w;
  if (u > 0 && v > 0 && w > 0 && u * v * w > limit) {
    m << "--resolution " << config.resolution_u << "," << config.resolution_v << "," << config.resolution_w
      << " asks for more than " << u * v * w << " hexes; at most " << limit << " are allowed";
    throw ConfigError(m.str());
  }
}

TimeLimitError time_limit_error(const std::string& stage, const Deadline& deadline, const std::string& detail,
                                const std::string& next) {
  const std::string where = next.empty() ? "in stage " + stage : "after stage " + stage + " (before " + next + ")";
  std::ostringstream m;
  if (deadline.span() < 0.999 * deadline.limit())  // a share (hexsweep run keeps the rest for the fit)
    m << "time limit reached " << where << " before a hex mesh existed (the stages up to the hex mesh had "
      << std::setprecision(3) << deadline.span() << " s of the " << deadline.limit() << " s limit)";
  else
    m << "time limit of " << deadline.limit() << " s reached " << where << " before a hex mesh existed";
  if (!detail.empty()) m << " (" << detail << ")";
  m << "; raise --time-limit (\"time_limit\" in the config)";
  // What else makes the stage cheaper (the one that was to start, if any).
  const std::string& key = next.empty() ? stage : next;
  if (key == "validate")
    m << ", or repair the surface once (--repair --repaired-surface FILE) and run on the repaired file";
  else if (key == "tetrahedralize")
    m << ", or use a larger --tet-size";
  else
    m << ", or give a sweep config (-c, e.g. a sweep.json of an earlier run) so that no automatic search "
         "runs, "
         "or fewer --slices";
  return TimeLimitError(m.str());
}

namespace {
// Candidates side by side: automatic_width, else the threads TBB may use
// (--threads), at most 4; never more than there are candidates.
size_t search_width(const HexmeshPipelineConfig& config, size_t candidates) {
  size_t w = config.automatic_width > 0
                 ? size_t(config.automatic_width)
                 : std::min<size_t>(
                       4, tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  return std::max<size_t>(1, std::min(w, candidates));
}

// Hexes no certified patch can interpolate (inverted, or folded inside)
// among those `where` holds for (a hex id).
template <typename Where>
int unprovable_hexes(const HexStageResult& h, Where where) {
  int count = 0;
  for (Eigen::Index e = 0; e < h.scaled_jacobian.size(); ++e) count += h.scaled_jacobian[e] <= 0 && where(e);
  for (int e : h.folded_inside) count += where(Eigen::Index(e));
  return count;
}

// The hex stage's own time (assembly, optimisation, quality).
double hex_stage_seconds(const HexStageResult& h) {
  return h.seconds_assemble + h.seconds_optimize + h.seconds_quality;
}

// " n_u x n_v + n_ring" per branch, comma separated (after "layouts").
std::string layout_sizes(const BranchingSummary& b) {
  std::ostringstream s;
  for (size_t k = 0; k < b.resolution.size(); ++k) {
    const LayoutResolution& res = b.resolution[k];
    s << (k ? ", " : " ") << res.n_u << "x" << res.n_v << "+" << res.n_ring;
  }
  return s.str();
}
}  // namespace

HexmeshPipelineResult run_hexmesh_pipeline(const SurfaceMesh& input, const std::string& name,
                                           const HexmeshPipelineConfig& given) {
  using Clock = std::chrono::steady_clock;
  // The stages read this copy; the automatic search switches its untangler
  // off while it screens candidates (automatic_screening).
  HexmeshPipelineConfig config = given;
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
  const Deadline& deadline = config.deadline;
  starting("validate");
  r.surface = validate_surface(input, name, config.validation);
  lap("validate");
  if (deadline.expired()) throw time_limit_error("validate", deadline);

  TetrahedralizeConfig tc = config.tetra;
  if (config.sweep.tet_size > 0) tc.tet_size = config.sweep.tet_size;
  // Half of the time left: a mesher slower than that leaves too little for
  // the sweep anyway.
  tc.deadline = deadline.share(0.5);
  check_mesh_size(r.surface.mesh, config);
  starting("tetrahedralize");
  try {
    r.tets = tetrahedralize_input(r.surface.mesh, tc, name);
  } catch (const TimeLimitError& e) {
    throw time_limit_error("tetrahedralize", deadline, e.what());
  }
  lap("tetrahedralize");
  if (deadline.expired()) throw time_limit_error("tetrahedralize", deadline);
  if (!config.sweep.cuts.empty()) {
    CutTets cut = cut_tets(r.tets, config.sweep.cuts, config.sweep.source);
    r.tets = std::move(cut.tets);
    r.cuts = std::move(cut.cuts);
    lap("cut");
  }

  // One stiffness matrix for every candidate, and one factorisation for the
  // candidates that constrain the same vertices (field/harmonic_field.h).
  // The automatic search runs candidates side by side: the cache and the
  // progress callback are shared, so each is used under its own lock (the
  // solve inside an isolated task arena, so that a thread waiting in it
  // never picks up another candidate that would wait for the same lock).
  HarmonicCache harmonic_cache;
  std::mutex harmonic_mutex, progress_mutex;
  // Stages 3-6 for one set of sweep constraints, announced as stages
  // first_stage + 1, ...; re-entrant (everything it changes is in `r` or
  // its own locals), so candidates can run concurrently.
  auto run_sweep = [&](HexmeshPipelineResult& r, const SweepConfig& sweep, const std::string& tag,
                       int first_stage) {
    auto t = Clock::now();
    int stage = first_stage;
    // The stage that ran last (the failure report's stage when the limit
    // comes before the next one starts; a cut is part of tetrahedralize in
    // the progress lines).
    std::string ran = "tetrahedralize";
    auto starting = [&](const char* what) {
      // No sweep stage starts after the time limit (the search keeps the best
      // candidate so far; without one the run ends here).
      if (deadline.expired()) throw time_limit_error(ran, deadline, "", what);
      ran = what;
      const std::lock_guard<std::mutex> lock(progress_mutex);
      if (config.progress)
        config.progress(tag.empty() ? std::string(what) : std::string(what) + " " + tag, ++stage,
                        hexmesh_pipeline_stages);
    };
    auto lap = [&](const char* what) {
      const auto now = Clock::now();
      r.times.push_back({what, std::chrono::duration<double>(now - t).count()});
      t = now;
    };
    starting("field");
    // Config vertex indices are rows of the input file; validation may renumber.
    r.constraints = resolve_constraints(sweep, r.surface.mesh, r.tets, r.surface.input_vertex, r.cuts);
    r.warnings.insert(r.warnings.end(), r.constraints.notes.begin(), r.constraints.notes.end());
    r.sweep_used = explicit_sweep_config(sweep, r.constraints, r.surface.mesh, r.tets);
    r.sweep_used.repair = config.validation.repair;
    {
      const std::lock_guard<std::mutex> lock(harmonic_mutex);
      tbb::this_task_arena::isolate([&] {
        r.field = solve_harmonic(r.tets, r.constraints.min_vertices, r.constraints.max_vertices,
                                 SparseSolver::cholmod_supernodal, &harmonic_cache);
      });
    }
    {
      std::vector<char> constrained(size_t(r.tets.V.rows()), 0);
      for (int v : r.constraints.min_vertices) constrained[size_t(v)] = 1;
      for (int v : r.constraints.max_vertices) constrained[size_t(v)] = 1;
      r.critical = classify_critical_points(r.tets, r.field.u, constrained);
    }
    lap("field");

    starting("slices");
    {
      std::vector<double> saddles;
      for (const CriticalPoint& p : r.critical.saddles) saddles.push_back(p.value);
      r.levels = extract_level_sets(r.tets, r.field.u, sweep_level_values(sweep.slices, saddles));
    }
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
    hc.optimize.deadline = deadline;
    // The sweep config is the one place the junction style is chosen (it
    // goes into sweep.json with the rest of the design).
    hc.assemble.bifurcation =
        sweep.bifurcation == "valence5" ? BifurcationStyle::valence5 : BifurcationStyle::basic;
    if (config.resolution_w > 0) hc.assemble.n_w = config.resolution_w;
    const SurfaceProjector projector(r.surface.mesh);
    if (!r.cuts.empty() && !branching) {
      // A ring around the cut: the first and last layouts meet across it.
      LayoutConfig ring = lc;
      r.layouts = build_layouts(r.sweep_slices, ring, &r.layout_stats);
      lap("layouts");
      starting("hexes");
      // Assembly time includes a rebuild of the layouts if the ring needs one.
      const auto t_assemble = Clock::now();
      SweepHexes hexes;
      try {
        hexes = assemble_closed_chain(r.layouts, hc.assemble);
      } catch (const TopologyError&) {
        // The corners came back turned by a quarter: square inner quads.
        const LayoutResolution got = r.layouts.front().resolution;
        const int n = (got.n_u + got.n_v + 1) / 2;
        ring.resolution = LayoutResolution{n, n, got.n_ring};
        r.warnings.push_back("the layout comes back around the loop turned by a quarter: layouts rebuilt with " +
                             std::to_string(n) + " x " + std::to_string(n) + " inner cells (were " +
                             std::to_string(got.n_u) + " x " + std::to_string(got.n_v) + ")");
        r.layouts = build_layouts(r.sweep_slices, ring, &r.layout_stats);
        hexes = assemble_closed_chain(r.layouts, hc.assemble);
      }
      for (const DroppedSlice& d : r.layout_stats.dropped)
        r.warnings.push_back("slice " + std::to_string(d.level) + " left out of the sweep: its layout failed (" +
                             d.reason + ")");
      const double seconds_assemble = std::chrono::duration<double>(Clock::now() - t_assemble).count();
      r.hex = finish_hex_stage(std::move(hexes), seconds_assemble, r.surface.mesh, projector, hc);
    } else if (branching) {
      // Splits and merges (paper §5): branches, junctions, one mesh.
      // With cuts, it closes across each of them.
      const std::vector<SweepCut> cuts = sweep_cuts(r.tets, r.cuts);
      BranchingSweep bs;
      try {
        bs = branching_sweep(r.levels, r.tets, r.field.u, projector, lc, hc.assemble, cuts);
      } catch (const TopologyError& e) {
        // A cut's own problem names the config file, as its other errors do.
        if (std::string(e.what()).rfind("cuts[", 0) != 0) throw;
        throw TopologyError(sweep.source + ": " + e.what());
      }
      r.layouts.clear();
      for (auto& b : bs.layouts)
        for (auto& L : b) r.layouts.push_back(std::move(L));
      r.layout_stats = std::move(bs.stats.front());
      r.warnings.insert(r.warnings.end(), bs.warnings.begin(), bs.warnings.end());
      std::ostringstream what;
      what << "the sweep branches: " << describe(bs.summary.structure) << "; layouts"
           << layout_sizes(bs.summary);
      for (const SweepClosure& c : bs.summary.closures)
        what << "; closed across " << c.where << " (branch " << c.from << " meets branch " << c.to
             << (c.rotation ? ", turned by " + std::to_string(c.rotation) + " quarter(s)" : std::string())
             << ")";
      if (config.resolution_w > 0)
        what << "; the W resolution is ignored (every branch takes its layers from its length)";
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
    // Free ends (SweepEndZone) that keep hexes no certified patch can take,
    // inverted or folded inside, in the layers near them: each such automatic
    // end is built again in the other style (capped -> padded; padded ->
    // capped only when the choice was borderline, below) and, per end,
    // the style that leaves fewer of them there is kept. Which style suits an
    // end is not always what its rim angle says: CGAL's bear swept from a
    // foot to the other feet, the head and the ears capped its min foot (rim
    // 89 degrees, a crease by the angle) and two feet near the threshold and
    // kept 7 folded rim hexes; padded, those ends were clean (74 / 74 patches).
    // The blade's tip stub (rim 114, threshold 120): capped 2 inverted,
    // padded 0. Clean meshes are never remeshed. (Not while screening
    // automatic candidates: the full run of the winner does it.)
    HexStageConfig kept_config = hc;
    const bool closed_chain = !r.cuts.empty() && !branching;
    if (!closed_chain && hc.assemble.ends == SweepEnd::automatic && hc.optimize.untangle) {
      auto rebuild = [&](const HexStageConfig& c) {
        if (branching) {
          BranchingSweep bs = branching_sweep(r.levels, r.tets, r.field.u, projector, lc, c.assemble,
                                              sweep_cuts(r.tets, r.cuts));
          return finish_hex_stage(std::move(bs.hexes), bs.seconds_assemble, r.surface.mesh, projector, c);
        }
        return hexmesh_from_layouts(chain_graph(r.layouts), r.surface.mesh, projector, c);
      };
      // Hexes no patch can take in the layers of end zone z.
      auto bad_at = [](const HexStageResult& h, size_t z) {
        const SweepEndZone& zone = h.sweep.end_zones[z];
        return unprovable_hexes(h, [&](Eigen::Index e) {
          return e < h.sweep.hex_layer.size() && zone.holds(h.sweep.hex_layer[e]);
        });
      };
      auto same_ends = [](const HexStageResult& a, const HexStageResult& b) {
        if (a.sweep.end_zones.size() != b.sweep.end_zones.size()) return false;
        for (size_t z = 0; z < a.sweep.end_zones.size(); ++z)
          if (a.sweep.end_zones[z].branch != b.sweep.end_zones[z].branch ||
              a.sweep.end_zones[z].side != b.sweep.end_zones[z].side)
            return false;
        return true;
      };
      // Fewer inverted, then fewer folded inside, then the higher minimum
      // (the automatic search's order, automatic_candidates.h).
      auto order = [](const HexStageResult& h) {
        return std::make_tuple(-h.quality.inverted, -int(h.folded_inside.size()), h.quality.min);
      };
      const std::vector<SweepEndZone> zones = r.hex.sweep.end_zones;  // of the first build
      auto with_switched = [&](const std::vector<size_t>& ends) {
        HexStageConfig c = hc;
        for (size_t z : ends) {
          const SweepEndZone& zone = zones[z];
          if (c.assemble.switch_ends.size() <= size_t(zone.branch))
            c.assemble.switch_ends.resize(size_t(zone.branch) + 1, {false, false});
          c.assemble.switch_ends[size_t(zone.branch)][size_t(zone.side)] = true;
        }
        return c;
      };
      std::vector<int> bad_first(zones.size());
      std::vector<size_t> tried;
      // A capped end is always worth padding; a padded one is capped only
      // when its rim angle was close to the threshold: a cap on an end that
      // continues the wall smoothly folds its rim hexes by construction
      // (the bunny's padded ear tips, rims 144 and 156 degrees: 10 and 3 such
      // hexes, capped 44 and 31, 29 s for the try).
      for (size_t z = 0; z < zones.size(); ++z)
        if ((bad_first[z] = bad_at(r.hex, z)) > 0 && (!zones[z].padded || zones[z].borderline))
          tried.push_back(z);
      // A try takes about as long as the first build: none the time left cannot hold.
      const double seconds_first = hex_stage_seconds(r.hex);
      if (!tried.empty() && deadline.remaining() >= seconds_first) {
        auto end_name = [&](size_t z) {
          const SweepEndZone& e = zones[z];
          std::ostringstream s;
          s.precision(3);
          if (branching) s << "branch " << e.branch << " ";
          s << (e.side == 0 ? "min" : "max") << " end (" << (e.padded ? "padded" : "capped") << ", rim "
            << e.rim_angle << " deg)";
          return s.str();
        };
        std::ostringstream note;
        note << "sweep ends with hexes no patch can take (inverted or folded inside) near them, tried in the "
                "other style: ";
        try {
          const HexStageConfig switched_config = with_switched(tried);
          HexStageResult alt = rebuild(switched_config);
          if (!same_ends(alt, r.hex)) throw TopologyError("the other style changed the sweep's ends");
          std::vector<size_t> better;  // ends the other style improved
          for (size_t k = 0; k < tried.size(); ++k) {
            const size_t z = tried[k];
            const int bad = bad_at(alt, z);
            note << (k ? "; " : "") << end_name(z) << " " << bad_first[z] << ", "
                 << (zones[z].padded ? "capped " : "padded ") << bad;
            if (bad < bad_first[z]) better.push_back(z);
          }
          double seconds_tries = hex_stage_seconds(alt);
          HexStageResult best = std::move(alt);
          HexStageConfig best_config = switched_config;
          if (!better.empty() && better.size() < tried.size() && deadline.remaining() >= seconds_first) {
            // Mixed: only the ends the other style helped switch.
            const HexStageConfig mixed_config = with_switched(better);
            HexStageResult mixed = rebuild(mixed_config);
            seconds_tries += hex_stage_seconds(mixed);
            note << "; with only the " << better.size()
                 << " improved end(s) switched: " << mixed.quality.inverted << " inverted, "
                 << mixed.folded_inside.size() << " folded inside";
            if (same_ends(mixed, r.hex) && order(mixed) > order(best)) {
              best = std::move(mixed);
              best_config = mixed_config;
            }
          }
          note << " (whole mesh: " << r.hex.quality.inverted << " inverted and " << r.hex.folded_inside.size()
               << " folded inside as decided, " << best.quality.inverted << " and "
               << best.folded_inside.size() << " with ends switched): ";
          if (order(best) > order(r.hex)) {
            note << "kept the ends switched";
            best.seconds_assemble += seconds_first + seconds_tries - hex_stage_seconds(best);
            r.hex = std::move(best);
            kept_config = best_config;
          } else {
            note << "kept the ends as decided";
            r.hex.seconds_assemble += seconds_tries;
          }
        } catch (const TopologyError& e) {
          note << "cannot be built here (" << e.what() << "): kept the ends as decided";
        }
        for (size_t z : tried) {
          std::string& why = r.hex.sweep.end_reason[size_t(zones[z].side)];
          if (why.find(note.str()) == std::string::npos) why += "; " + note.str();
        }
        r.warnings.push_back(note.str());
      }
    }
    // Junctions left with hexes no patch can interpolate (inverted or folded
    // inside, hex_patch 7-9): the valence-5 style (paper Fig. 8) is tried
    // and the mesh that ranks higher (candidate_rank) kept, unless the style
    // was chosen (config "bifurcation" or --bifurcation). The basic style's
    // valence-6 boundary nodes are where folds gather: CGAL's knot1 with its
    // 5 % end regions, 4 folded hexes (3 at the junctions), valence5 3; the
    // theta without optimisation, 22 inverted at the junctions, valence5 0.
    // Not while screening (the winner's full run does it).
    if (branching && sweep.bifurcation.empty() && hc.optimize.untangle) {
      auto in_junctions = [](const HexStageResult& h) {
        return unprovable_hexes(
            h, [&](Eigen::Index e) { return e < h.sweep.hex_patch.size() && h.sweep.hex_patch[e] >= 7; });
      };
      const double seconds_first = hex_stage_seconds(r.hex);
      const int bad = in_junctions(r.hex);
      if (bad > 0 && deadline.remaining() >= seconds_first) {
        // The ends as kept (a borderline retry may have switched one).
        HexStageConfig other = kept_config;
        other.assemble.bifurcation = BifurcationStyle::valence5;
        std::ostringstream note;
        note << "junctions: basic left " << bad << " hexes inverted or folded inside at the junctions ("
             << candidate_figures(r.hex) << "); valence5 ";
        try {
          BranchingSweep bs = branching_sweep(r.levels, r.tets, r.field.u, projector, lc, other.assemble,
                                              sweep_cuts(r.tets, r.cuts));
          HexStageResult alt =
              finish_hex_stage(std::move(bs.hexes), bs.seconds_assemble, r.surface.mesh, projector, other);
          const RankLimits limits{config.fidelity_limit, config.automatic_gross_miss};
          note << in_junctions(alt) << " (" << candidate_figures(alt) << "): kept ";
          if (candidate_rank(alt, limits) > candidate_rank(r.hex, limits)) {
            note << "valence5, " << why_better(alt, r.hex, limits) << "; layouts" << layout_sizes(bs.summary);
            alt.seconds_assemble += seconds_first;  // the stage's time includes both tries
            r.hex = std::move(alt);
            r.layouts.clear();
            for (auto& b : bs.layouts)
              for (auto& L : b) r.layouts.push_back(std::move(L));
            r.layout_stats = std::move(bs.stats.front());
            r.branching = bs.summary;
          } else {
            note << "basic";
            r.hex.seconds_assemble += hex_stage_seconds(alt);
          }
        } catch (const TopologyError& e) {
          note << "cannot be built here (" << e.what() << "): kept basic";
        }
        r.warnings.push_back(note.str());
      }
    }
    // The junction style used, so that sweep.json reproduces the run (a
    // sweep without junctions keeps what was given).
    if (r.branching) r.sweep_used.bifurcation = r.branching->bifurcation;
    if (!r.hex.optimization.stopped_at_deadline.empty())
      r.time_limit_notes.push_back("the optimiser stopped in its " + r.hex.optimization.stopped_at_deadline +
                                   " at the time limit, with " + std::to_string(r.hex.quality.inverted) +
                                   " inverted hexes, min scaled Jacobian " +
                                   std::to_string(r.hex.quality.min));
    r.times.push_back({"assemble", r.hex.seconds_assemble});
    r.times.push_back({"optimize", r.hex.seconds_optimize});
    r.times.push_back({"quality", r.hex.seconds_quality});
  };

  auto note_time_limit = [](HexmeshPipelineResult& x) {
    for (const std::string& n : x.time_limit_notes) x.warnings.push_back("time limit: " + n);
  };
  if (!config.sweep.automatic()) {
    run_sweep(r, config.sweep, "", stage);
    note_time_limit(r);
    return r;
  }
  // Automatic constraints: the end regions' size decides how the sweep starts
  // and ends (tiny regions give tiny bowl-shaped end slices, large ones cut
  // into the shape), and no single size suits every shape. Try the candidates
  // (automatic_candidates.h) in order until one has no inverted or folded
  // hex, a minimum scaled Jacobian of at least automatic_good_enough and a
  // mesh that fills the shape (or automatic_after_valid candidates after the
  // first that is all that but the minimum), and keep the best of those
  // tried (candidate_rank: that one, unless an earlier one has fewer
  // blocks); a candidate that fails (a
  // slice with holes, a layout) is skipped; if all fail, the first one's
  // error stands.
  // Screening: the candidates run without the global untangler, which on
  // shapes that keep inverted hexes costs more than the rest of the search
  // (CGAL fandisk: over 300 s at defaults when every candidate ran it). A
  // candidate with no inverted hex after the local optimiser is final as it
  // is (the untangler would not run); a winner that keeps some runs once more
  // with the untangler, so the result is that of its constraints run directly.
  Extremities extremities;
  if (config.extremity_options.min_region <= 0) {
    // The extremity regions are selected on the tet mesh's boundary (finer
    // than a coarse input): at least two of its edges across.
    double sum = 0;
    const auto& F = r.tets.boundary_faces;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) sum += (r.tets.V.row(F(f, k)) - r.tets.V.row(F(f, (k + 1) % 3))).norm();
    if (F.rows() > 0) config.extremity_options.min_region = 2 * sum / double(3 * F.rows());
  }
  const std::vector<AutomaticCandidate> candidates = automatic_candidates(r.surface.mesh, config, &extremities);
  if (candidates.size() < 2) {
    // One candidate (or none: the default end regions): no search.
    run_sweep(r, candidates.empty() ? config.sweep : candidates.front().sweep, "", stage);
    note_time_limit(r);
    return r;
  }
  AutomaticSearch search;
  const bool screening = given.automatic_screening && given.hex.optimize_mesh && given.hex.optimize.untangle;
  search.screened = screening;
  if (config.automatic_extremities) search.extremities = describe_extremities(extremities);
  if (screening) {
    // Nor a second optimiser round: both are for the mesh kept.
    config.hex.optimize.untangle = false;
    config.hex.optimize.max_rounds = 1;
  }
  const HexmeshPipelineResult base = r;
  const int base_stage = stage;
  std::optional<HexmeshPipelineResult> best, runner_up;
  size_t best_index = 0;
  const RankLimits rank_limits{config.fidelity_limit, config.automatic_gross_miss};
  const auto rank = [&](const HexmeshPipelineResult& c) { return candidate_rank(c.hex, rank_limits); };
  // The best screened candidate that fills the shape (it may have lost on
  // inverted hexes the untangler would remove).
  std::optional<size_t> filling_index;
  CandidateRank filling_rank;
  std::exception_ptr first_error;
  std::ostringstream tried;
  bool good_enough = false;
  size_t good_index = 0;  // with good_enough: the candidate that stopped the search
  std::optional<size_t> valid_index;  // the first valid candidate (automatic_after_valid)
  int ranked_after_valid = 0;         // candidates ranked after it (failed ones do not count)
  bool stopped_after_valid = false;
  size_t skipped = 0;
  bool skipped_at_limit = false;  // the last `skipped` candidates were not tried: time limit (else: budget)
  const auto search_started = Clock::now();
  auto seconds_since = [](Clock::time_point from) {
    return std::chrono::duration<double>(Clock::now() - from).count();
  };
  // Candidates run in waves of `width` side by side (each one's own stages
  // are parallel too; a wave overlaps their serial parts), then are ranked
  // one after the other in the order given, exactly as if they had run one
  // at a time: the kept mesh does not depend on the width. The candidates of
  // a wave after the first good enough one are discarded unranked.
  struct Outcome {
    std::optional<HexmeshPipelineResult> result;
    std::exception_ptr error;
    double seconds = 0;
  };
  // A full re-run the time limit comes before (or catches) keeps the
  // screened result.
  auto rerun = [&](HexmeshPipelineResult& full, const SweepConfig& sweep, const std::string& tag,
                   const std::string& what) {
    const std::string note =
        "automatic search: " + what + " not run again with the global untangler (the time limit was reached)";
    if (deadline.expired()) {
      r.time_limit_notes.push_back(note);
      return false;
    }
    try {
      run_sweep(full, sweep, tag, base_stage);
    } catch (const TimeLimitError&) {
      r.time_limit_notes.push_back(note);
      return false;
    }
    return true;
  };
  // The candidate finished at once (automatic_finish) and its full run.
  // (The index stays after the run has moved on to `best`.)
  std::optional<HexmeshPipelineResult> finished_full;
  std::optional<size_t> finished_index;
  const size_t width = search_width(config, candidates.size());
  search.width = int(width);
  size_t next = 0;  // the first candidate not yet run
  bool stop = false;
  while (next < candidates.size() && !stop) {
    if (best && config.automatic_budget_seconds > 0 &&
        seconds_since(search_started) >= config.automatic_budget_seconds) {
      skipped = candidates.size() - next;
      break;
    }
    if (best && deadline.expired()) {
      skipped = candidates.size() - next;
      skipped_at_limit = true;
      break;
    }
    // The budget and the limit are checked between waves.
    const size_t wave = std::min(width, candidates.size() - next);
    std::vector<Outcome> outcomes(wave);
    auto run_one = [&](size_t k) {
      const size_t i = next + k;
      std::ostringstream tag;
      tag << "(automatic, " << candidates[i].label << ", " << i + 1 << " of " << candidates.size() << ")";
      const auto started = Clock::now();
      // Isolated: a thread waiting inside this candidate's parallel loops
      // works only on them, not on another candidate of the wave.
      tbb::this_task_arena::isolate([&] {
        try {
          HexmeshPipelineResult candidate = base;
          run_sweep(candidate, candidates[i].sweep, tag.str(), base_stage);
          outcomes[k].result = std::move(candidate);
        } catch (...) {
          outcomes[k].error = std::current_exception();
        }
      });
      outcomes[k].seconds = seconds_since(started);
    };
    if (wave == 1)
      run_one(0);
    else
      tbb::parallel_for(size_t(0), wave, run_one, tbb::simple_partitioner());
    for (size_t k = 0; k < wave && !stop; ++k) {
      const size_t i = next + k;
      Outcome& o = outcomes[k];
      tried << (i ? "; " : "") << candidates[i].label << ": ";
      CandidateRecord record;
      record.label = candidates[i].label;
      record.seconds = o.seconds;
      if (o.error) {
        try {
          std::rethrow_exception(o.error);
        } catch (const Error& e) {
          if (e.code() == ExitCode::time_limit && best) {
            // Caught by the limit mid-way: dropped; the ones ranked so far compete.
            record.status = "failed";
            record.error = "stopped by the time limit";
            search.candidates.push_back(record);
            tried << "stopped by the time limit";
            skipped = candidates.size() - i - 1;
            skipped_at_limit = true;
            r.time_limit_notes.push_back("automatic search: candidate " + candidates[i].label +
                                         " stopped by the time limit and dropped");
            stop = true;
            continue;
          }
          if (e.code() != ExitCode::unsupported_topology && e.code() != ExitCode::bad_config) throw;
          if (!first_error) first_error = o.error;
          tried << e.what();
          record.status = "failed";
          record.error = e.what();
          search.candidates.push_back(record);
          continue;
        }
      }
      HexmeshPipelineResult& candidate = *o.result;
      tried << candidate_figures(candidate.hex) << " (" << std::setprecision(3) << o.seconds << " s)"
            << std::setprecision(6);
      // What the stop rules judge: the screening run, or the full run of a
      // candidate finished at once (automatic_finish).
      const HexmeshPipelineResult* judged = &candidate;
      const size_t defects = size_t(candidate.hex.quality.inverted) + candidate.hex.folded_inside.size();
      if (screening && config.automatic_finish && !finished_index && !valid_index && defects > 0 &&
          int(defects) <= config.automatic_finish_defects &&
          fills_shape(candidate.hex.fidelity, config.fidelity_limit)) {
        HexmeshPipelineResult full = base;
        const auto started = Clock::now();
        const HexStageConfig screening_hex = config.hex;
        config.hex = given.hex;
        const bool ran =
            rerun(full, candidates[i].sweep, "(automatic, " + candidates[i].label + ", with the untangler)",
                  candidates[i].label);
        config.hex = screening_hex;
        if (ran) {
          tried << ", with the untangler " << candidate_figures(full.hex) << " (" << std::setprecision(3)
                << seconds_since(started) << " s)" << std::setprecision(6);
          finished_full = std::move(full);
          finished_index = i;
          judged = &*finished_full;
          record.untangled = true;
        }
      }
      {
        const HexStageResult& h = candidate.hex;
        record.status = "ranked";
        record.inverted = h.quality.inverted;
        record.folded_inside = int(h.folded_inside.size());
        record.blocks = int(h.base_complex.blocks.size());
        record.min_sj = h.quality.min;
        record.mean_sj = h.quality.mean;
        record.volume_error = h.fidelity.volume_error;
        record.input_to_hex = h.fidelity.input_to_hex;
        search.candidates.push_back(record);
      }
      if (fills_shape(candidate.hex.fidelity, config.fidelity_limit) &&
          (!filling_index || rank(candidate) > filling_rank)) {
        filling_index = i;
        filling_rank = rank(candidate);
      }
      const QualitySummary& q = judged->hex.quality;
      const bool valid = q.inverted == 0 && judged->hex.folded_inside.empty() &&
                         fills_shape(judged->hex.fidelity, config.fidelity_limit);
      good_enough = valid && q.min >= config.automatic_good_enough;
      if (valid_index) ++ranked_after_valid;
      if (valid && !valid_index) valid_index = i;
      if (!best || rank(candidate) > rank(*best)) {
        runner_up = std::move(best);
        best = std::move(candidate);
        best_index = i;
      } else if (!runner_up || rank(candidate) > rank(*runner_up)) {
        runner_up = std::move(candidate);
      }
      const bool enough_after_valid = !good_enough && valid_index && config.automatic_after_valid >= 0 &&
                                      ranked_after_valid >= config.automatic_after_valid;
      if (good_enough || enough_after_valid) {
        good_index = i;
        stopped_after_valid = !good_enough;
        const int n = config.automatic_after_valid;
        const std::string why = good_enough ? "an earlier candidate was good enough"
                                            : "an earlier candidate was valid, and " + std::to_string(n) +
                                                  (n == 1 ? " more was" : " more were") + " ranked after it";
        for (size_t j = i + 1; j < candidates.size(); ++j)
          search.candidates.push_back(
              {candidates[j].label, j < next + wave ? "not ranked" : "not tried",
               j < next + wave ? "run beside the candidate that stopped the search: " + why : why});
        stop = true;
      }
    }
    next += wave;
  }
  for (size_t k = candidates.size() - skipped; k < candidates.size(); ++k)
    search.candidates.push_back({candidates[k].label, "not tried",
                                 skipped_at_limit ? "the time limit was reached" : "the search budget was used up"});
  if (skipped > 0 && skipped_at_limit)
    r.time_limit_notes.push_back("automatic search: " + std::to_string(skipped) + " of " +
                                 std::to_string(candidates.size()) +
                                 " candidates not tried, the best of those ranked is kept");
  config.hex = given.hex;
  if (!best) std::rethrow_exception(first_error);
  const std::string& best_label = candidates[best_index].label;
  std::ostringstream kept;
  kept << "kept " << best_label << ": ";
  std::ostringstream rule;  // the rule that stopped the search, if one did
  rule.precision(6);
  if (good_enough)
    rule << "the first with no inverted or folded hex, min SJ >= " << config.automatic_good_enough
         << " and filling the shape";
  else if (stopped_after_valid)
    rule << config.automatic_after_valid << " candidate" << (config.automatic_after_valid == 1 ? "" : "s")
         << " ranked after " << candidates[*valid_index].label
         << ", the first valid one (no inverted or folded hex, filling the shape)";
  if (good_enough && good_index == best_index) {
    kept << rule.str();
  } else {
    kept << (runner_up ? why_better(best->hex, runner_up->hex, rank_limits) + " than the next best"
                       : std::string("the only one that gave a hex mesh"));
    // The search stops at the first good enough candidate (or a few after
    // the first valid one), but an earlier one can still rank above it.
    if (good_enough || stopped_after_valid)
      kept << " (the search stopped after " << candidates[good_index].label << ": " << rule.str() << ")";
  }
  if (skipped > 0) {
    kept << "; " << skipped << " candidate" << (skipped > 1 ? "s" : "") << " not tried: ";
    if (skipped_at_limit)
      kept << "the time limit of " << deadline.limit() << " s was reached";
    else
      kept << "the search budget of " << config.automatic_budget_seconds << " s was used up";
  }
  if (finished_index == best_index) {
    // Its full run came at once (automatic_finish): not run a third time.
    kept << "; its run with the global untangler: " << candidate_figures(finished_full->hex);
    best = std::move(finished_full);
    finished_full.reset();
  } else if (screening && best->hex.quality.inverted + best->hex.folded_inside.size() > 0) {
    // The winner keeps inverted or folded hexes: its full run, with the
    // untangler (and the other style at a borderline end).
    HexmeshPipelineResult full = base;
    if (rerun(full, candidates[best_index].sweep, "(automatic, " + best_label + ", with the untangler)",
              "the winner " + best_label)) {
      kept << "; run again with the global untangler: " << candidate_figures(full.hex);
      best = std::move(full);
    } else {
      kept << "; not run again with the global untangler: the time limit was reached";
    }
  }
  std::string reason = kept.str().substr(std::string("kept ").size() + best_label.size() + 2);
  size_t kept_index = best_index;
  if (finished_full) {
    // A candidate finished at once lost on its screened figures: its full
    // run against the winner's mesh, both as delivered.
    const std::string& label = candidates[*finished_index].label;
    if (rank(*finished_full) > rank(*best)) {
      kept << "; " << label << ", run with the global untangler at once, kept instead: "
           << why_better(finished_full->hex, best->hex, rank_limits);
      reason = "run with the global untangler, " + why_better(finished_full->hex, best->hex, rank_limits) +
               " than " + best_label + ", the best screened candidate";
      best = std::move(finished_full);
      kept_index = *finished_index;
    } else {
      kept << "; " << label << ", run with the global untangler at once, not kept: " << best_label << " has "
           << why_better(best->hex, finished_full->hex, rank_limits);
    }
  }
  // (A finished candidate's full run has been compared already.)
  if (screening && filling_index && *filling_index != kept_index && filling_index != finished_index &&
      !fills_shape(best->hex.fidelity, config.fidelity_limit)) {
    // The winner misses part of the shape, and a candidate that fills it
    // lost on inverted hexes counted before the untangler (branching
    // junctions): its full run, with the untangler, may have none left.
    const std::string& label = candidates[*filling_index].label;
    HexmeshPipelineResult full = base;
    if (!rerun(full, candidates[*filling_index].sweep, "(automatic, " + label + ", with the untangler)",
               label + ", the best candidate filling the shape,")) {
      kept << "; " << label
           << ", the best candidate filling the shape, not run with the global untangler: the time "
              "limit was reached";
    } else {
      kept << "; " << label << ", the best candidate filling the shape, run with the global untangler: "
           << candidate_figures(full.hex);
      if (rank(full) > rank(*best)) {
        kept << ", kept instead: " << why_better(full.hex, best->hex, rank_limits);
        reason = "run with the global untangler, " + why_better(full.hex, best->hex, rank_limits) + " than " +
                 best_label + ", the best screened candidate, which misses part of the shape";
        best = std::move(full);
        kept_index = *filling_index;
      } else {
        kept << ", not kept: " << best_label << " has " << why_better(best->hex, full.hex, rank_limits);
      }
    }
  }
  const std::string& winner_label = candidates[kept_index].label;
  // The search's wall time beyond the stages of the mesh kept (which ran
  // within it): the other candidates, the screened run of a re-run winner.
  const double other_seconds = seconds_since(search_started) - (best->total_seconds() - base.total_seconds());
  // The search's own notes, then those of the mesh kept (its optimiser's).
  std::vector<std::string> notes = std::move(r.time_limit_notes);
  r = std::move(*best);
  notes.insert(notes.end(), r.time_limit_notes.begin(), r.time_limit_notes.end());
  r.time_limit_notes = std::move(notes);
  r.constraints.description = "automatic: " + winner_label;
  search.winner = winner_label;
  search.reason = reason;
  r.search = search;
  if (!search.extremities.empty()) r.warnings.push_back("automatic search: " + search.extremities);
  r.warnings.push_back("automatic constraints tried" + std::string(screening ? " (ranked without the global untangler)" : "") +
                       ": " + tried.str() + "; " + kept.str());
  if (other_seconds > 0) r.times.push_back({"other candidates", other_seconds});
  note_time_limit(r);
  return r;
}

}  // namespace hexsweep
