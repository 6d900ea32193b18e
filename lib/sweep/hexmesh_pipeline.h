#pragma once
// The chained stages of `hexsweep hexmesh` (DESIGN.md stages 1-11) as one
// library call, so `hexsweep run` and the benches reuse it: validate ->
// tetrahedralize -> harmonic sweep field -> level sets (flattened) -> slice
// layouts -> capped hex mesh -> smoothing/optimisation -> quality, base complex,
// fidelity. Every intermediate result and per-stage wall time is kept.
// Reading files is the caller's job (stages never read files).
//
// Level sets may split and merge (branching_sweep.h); every component must be
// a disk. With
// automatic constraints, stages 3-6 run once per candidate (end-region sizes,
// principal-axis slabs; sweep/automatic_candidates.h), ranked on a run without
// the global untangler, and the best is kept; `warnings` says what was tried.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "field/constraints.h"
#include "field/critical_points.h"
#include "field/extremities.h"
#include "field/harmonic_field.h"
#include "field/sweep_config.h"
#include "mesh/deadline.h"
#include "mesh/error.h"
#include "skeleton2d/build_layouts.h"
#include "slice/slice.h"
#include "sweep/branching_sweep.h"
#include "sweep/hexmesh_from_layouts.h"
#include "tetra/tetrahedralize.h"
#include "validate/validate_surface.h"

namespace hexsweep {

struct HexmeshPipelineConfig {
  ValidationOptions validation;
  TetrahedralizeConfig tetra;  // sweep.tet_size > 0 overrides tetra.tet_size
  SweepConfig sweep;           // min/max selectors, number of slices
  LayoutConfig layout;         // resolution (n_u = 0: automatic), corner and patch settings
  // Requested resolution "U,V,W" (0 = automatic for that direction): U, V are the
  // inner quad's cells (n_u, n_v; the ring depth follows V), W the hex layers.
  int resolution_u = 0, resolution_v = 0, resolution_w = 0;
  // Automatic in-slice cell size: sqrt(median slice area) / cells_across.
  double cells_across = 12;
  // Automatic constraints only (sweep.automatic()): end-region radii (relative
  // to the bounding-box diagonal) tried in order, until a candidate has no
  // inverted or folded hex, min scaled Jacobian >= automatic_good_enough and
  // fills the shape (or automatic_after_valid more after the first valid
  // one); the best of those tried is kept (candidate_rank). One entry and no
  // other candidate: no search.
  std::vector<double> automatic_radii = {0.02, 0.05, 0.08};
  // Then (automatic_axes) slabs of automatic_slab x the extent at both ends of
  // each principal axis of the surface, largest spread first.
  bool automatic_axes = true;
  double automatic_slab = 0.02;
  // Before them, when the surface has more than two extremities
  // (field/extremities.h): min on one extremity, max on the others, for each
  // of the first automatic_extremity_mins extremities (by decreasing
  // persistence).
  bool automatic_extremities = true;
  int automatic_extremity_mins = 3;
  // Then (automatic_faces) the crease-bounded end faces at the geodesic
  // diameter's ends, when each is at most automatic_face_area x the surface
  // area (sweep/automatic_candidates.h): a CAD part's flat end faces.
  // The most hexes a run may ask for (--element-size against the shape's
  // volume, or --resolution U x V x W): beyond it the run stops with a
  // ConfigError before the layouts instead of running out of memory (about
  // 1 GB per million hexes).
  double max_hexes = 2e7;
  bool automatic_faces = true;
  double automatic_face_area = 0.25;
  ExtremityOptions extremity_options;
  double automatic_good_enough = 0.3;
  // Once a candidate is valid (no inverted hex, none folded inside, fills the
  // shape: what exit 0 asks of the hex mesh) but not good enough, the search
  // ranks at most this many candidates after it, then stops (-1: no such
  // stop). Without it a shape whose candidates are all valid but none reaches
  // automatic_good_enough runs them all: the torus of ../shared 5x, knot1
  // 16x the time of its winner alone (issue 14 asks for 3x).
  int automatic_after_valid = 1;
  // While screening, before any candidate is valid: the first candidate that
  // fills the shape but keeps at most automatic_finish_defects inverted or
  // folded hexes runs again at once with the full hex stage (untangler,
  // second optimiser round). Its full run is what the stop rules judge (so
  // a candidate the untangler makes valid stops the search, one ranked
  // candidate later), it still ranks on its screened figures like the
  // others, and in the end its full run is compared with the winner's mesh
  // as delivered (and it is not run a third time if it wins). Screened, a
  // candidate the untangler would make valid looks invalid and every other
  // candidate runs: the femur of ../shared screened 1 inverted hex on each
  // end-region candidate and ran its slabs too (24 s; its winner alone 3 s).
  // Only a few isolated defects: those the untangler removes as a rule (the
  // femur's, CGAL's retinal's and blobby's 1 went: finished, they stopped
  // the search), where a cluster costs a full run that often leaves some
  // (the kitten's 8 % end regions: 7 screened, 2 folded left, 20 s; the
  // hand's first extremity design: 102 screened, 134 s, 88 left).
  bool automatic_finish = true;
  int automatic_finish_defects = 4;
  // A candidate missing more than this fraction of the shape (the larger of
  // volume error and input->hex distance) ranks below every candidate that
  // does not, whatever their inverted hexes (candidate_rank): at defaults the
  // femur's slabs across its width (0 inverted, 65 % of the volume missing)
  // beat its end regions (1 inverted, 2.5 %) on the inverted count.
  double automatic_gross_miss = 0.2;
  // The search ranks candidates on a screening run of the hex stage without
  // the global untangler (hex.optimize.untangle; the local optimiser still
  // runs, one round: hex.optimize.max_rounds), the untangler being most of
  // the time on shapes that keep inverted hexes. Only the winner, if it
  // keeps inverted or folded hexes, runs again with the
  // full hex stage, so the result is exactly that of running its constraints
  // directly. When that winner misses part of the shape (fills_shape) and a
  // candidate that fills it lost on its screened inverted hexes, that one
  // (the best ranked among those filling the shape) also runs with the full
  // hex stage and is kept if it then ranks higher.
  // false: every candidate runs the full hex stage (slow).
  bool automatic_screening = true;
  // Wall-time budget of the screening in seconds (0: none): once it is used
  // up no further candidate is started and the ones screened so far compete;
  // candidates keep being started until one gave a hex mesh. The winner's
  // final run comes on top.
  // A budget makes the choice depend on the machine's speed (warnings say
  // which candidates were skipped) and can cost quality and even time (a
  // good candidate late in the order is never tried), so it is opt-in
  // (--search-budget).
  double automatic_budget_seconds = 0;
  // How many candidates run side by side (0: as many as TBB has worker
  // threads, --threads, at most 4). They are ranked in the order given as if
  // run one at a time, so the mesh kept does not depend on it; a wider
  // search ends sooner on more cores and holds that many candidates' meshes
  // in memory at once. The budget and the time limit are checked between
  // waves of candidates.
  int automatic_width = 0;
  // The whole run's time limit (mesh/deadline.h; none: no limit). The tet
  // stage's mesher is killed at half of the time left when it starts; no
  // stage of a sweep starts after it while no hex mesh exists (TimeLimitError,
  // naming the stage and what to change); the automatic search starts no new
  // candidate after it once one gave a hex mesh (the best so far is kept), a
  // candidate it catches mid-way is dropped, and the winner's re-run with the
  // untangler is skipped; the optimiser and untangler stop at it with what
  // they have. What it cut short is in HexmeshPipelineResult::time_limit_notes.
  Deadline deadline;
  // A hex mesh "fills the shape" when its volume error and input->hex
  // distance (hex_fidelity.h) are both within this fraction (of the input
  // volume, of the diagonal). Ranks automatic candidates; run_pipeline's
  // quality verdict uses it too.
  double fidelity_limit = 0.05;
  HexStageConfig hex;
  // Called when each stage starts with (stage name, k, hexmesh_pipeline_stages),
  // k = 1, 2, ...; empty: silent.
  std::function<void(const std::string& stage, int k, int n)> progress;
};

// The TimeLimitError for a run whose limit came in `stage` (or, with `next`,
// after `stage` ended and before `next` started) before any hex mesh existed:
// one line naming the stage, `detail` (may be empty) and what to change.
TimeLimitError time_limit_error(const std::string& stage, const Deadline& deadline, const std::string& detail = "",
                                const std::string& next = "");

// Stages run_hexmesh_pipeline announces: validate, tetrahedralize, field,
// slices, layouts, hexes (assembly, optimisation and quality).
inline constexpr int hexmesh_pipeline_stages = 6;

struct StageTime {
  std::string stage;
  double seconds = 0;
};

// One candidate of the automatic search, as report.json lists it.
struct CandidateRecord {
  std::string label;
  // "ranked", "failed" (error), "not tried" or "not ranked" (run beside the
  // candidate that stopped the search, then discarded; reason in error)
  std::string status;
  std::string error;   // failed / not tried: why
  int inverted = 0, folded_inside = 0, blocks = 0;
  double min_sj = 0, mean_sj = 0, volume_error = 0, input_to_hex = 0;
  double seconds = 0;
  bool untangled = false;  // also run with the untangler at once (automatic_finish); figures: screened
};

struct AutomaticSearch {
  std::vector<CandidateRecord> candidates;  // in the order tried
  std::string winner;                       // its label
  std::string reason;                       // why it won
  bool screened = false;                    // ranked without the global untangler
  int width = 1;                            // candidates run side by side (automatic_width)
  std::string extremities;                  // describe_extremities (sweep/automatic_candidates.h)
};

struct HexmeshPipelineResult {
  std::string name;
  ValidatedSurface surface;
  TetMesh tets;                 // with cuts: the cut-open mesh (field/cut_tets.h)
  std::vector<CutSide> cuts;    // per config cut: its disk's two sides in `tets`
  SweepConstraints constraints;
  // The constraints as a config that reproduces them with -c
  // (field/sweep_config_json.h; hexsweep writes it as sweep.json).
  SweepConfig sweep_used;
  // Set when the automatic search ran (more than one candidate).
  std::optional<AutomaticSearch> search;
  SweepField field;
  CriticalPoints critical;
  std::vector<LevelSet> levels;             // flattened
  std::vector<SliceComponent> sweep_slices; // the chain: one disk per level (branching: all branches')
  std::vector<SliceLayout> layouts;
  LayoutStats layout_stats;                 // branching: of the first branch
  // Set when the level sets split or merge (branching_sweep.h).
  std::optional<BranchingSummary> branching;
  HexStageResult hex;                       // mesh, quality, base complex, fidelity
  std::vector<StageTime> times;
  // What the run left out or worked around, one line each (the input's own
  // warnings are in surface.warnings): e.g. slices whose layout was dropped.
  std::vector<std::string> warnings;
  // What the time limit (config.deadline) cut short, one line each (also in
  // warnings); empty: nothing.
  std::vector<std::string> time_limit_notes;
  double total_seconds() const;
};

// True when the hex mesh misses no more of the shape than `limit` allows:
// volume_error <= limit and input_to_hex <= limit.
bool fills_shape(const HexFidelity& fidelity, double limit);

// The layout settings the pipeline uses for a sweep: config.layout, with an
// automatic resolution (roughly square cells of sqrt(median slice area) /
// cells_across, overridden by resolution_u / resolution_v) when none is set.
LayoutConfig sweep_layout_config(const std::vector<SliceComponent>& slices, const HexmeshPipelineConfig& config);

// With cuts (config.sweep.cuts) the tets are split along each cut disk after
// tetrahedralisation (stage "cut"), the cuts' sides join min and max, and a
// sweep whose level sets are one disk each is closed into a ring around its
// cut (sweep/closed_sweep.h; the layouts are rebuilt with n_u = n_v when the
// corners come back turned by a quarter). Level sets that split or merge in a
// sweep with cuts are a TopologyError (not supported yet).
// `name` is used in messages (the input file name). Throws the lib/mesh/error.h
// classes: InputError for invalid surfaces, ConfigError for bad selectors or
// resolutions, TopologyError for non-disk or branching level sets.
HexmeshPipelineResult run_hexmesh_pipeline(const SurfaceMesh& input, const std::string& name,
                                           const HexmeshPipelineConfig& config = {});

}  // namespace hexsweep
