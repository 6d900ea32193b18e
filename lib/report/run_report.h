#pragma once
// RunReport: everything report.json holds about one `hexsweep run`, as a plain
// struct tree (schema: docs/report-schema.md). Sections a run did not compute
// are empty std::optionals and appear as null in the JSON, so a report never
// shows a number nobody measured. Doubles that are not finite (e.g. a minimum
// over zero elements) are written as null and read back as NaN.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexsweep {

// Version of the report.json layout; bump on incompatible changes.
inline constexpr int report_schema_version = 1;

// Histogram with counts[i] values in [edges[i], edges[i+1]); edges.size() == counts.size() + 1.
struct ReportHistogram {
  std::vector<double> edges;
  std::vector<long long> counts;
};

struct InputReport {
  std::string file;           // as given on the command line ("" for the built-in example)
  long long vertices = 0;
  long long faces = 0;
  int genus = 0;
  double bbox_diagonal = 0;   // model units
  // What --repair changed (repair/repair_surface.h, RepairCounts): a count per
  // kind (JSON keys are sorted, so read back in name order); empty when no
  // repair was asked.
  struct Repairs {
    std::vector<std::pair<std::string, long long>> counts;  // e.g. {"merged_vertices", 12}
    bool self_intersections_removed = false;
    long long total = 0;  // changes made (RepairCounts::total)
  };
  std::optional<Repairs> repairs;
};

struct TetReport {
  long long vertices = 0;
  long long tets = 0;
  // The mesher that made the tets (tetra/tetrahedralize.h): "TetGen", the
  // TetGen retry with safer switches, or CGAL Mesh_3; empty in reports that
  // predate it. `notes`: the tet stage's work-arounds (retries, simplified copy).
  std::string mesher;
  std::vector<std::string> notes;
};

// A critical point of the sweep field (a split or merge of the slices).
struct SaddleReport {
  double u = 0;                    // field value, in [0, 1]
  std::array<double, 3> position{};  // model units
  std::string kind;                  // "split", "merge" or "split+merge" (empty: not in older reports)
  bool on_surface = false;           // on the boundary (else inside the volume)
};

struct SlicesReport {
  int count = 0;
  std::vector<SaddleReport> saddles;
};

struct ScaledJacobianReport {
  double min = 0;
  double mean = 0;
  ReportHistogram histogram;
};

struct HexReport {
  long long elements = 0;
  ScaledJacobianReport scaled_jacobian;
  long long inverted = 0;                // elements with scaled Jacobian <= 0
  std::vector<long long> inverted_ids;   // the first few of them (ids into hex.vtu)
  // Valid at every corner, but the trilinear det J is not proven positive
  // inside (quality/trilinear_jacobian.h); absent when not computed.
  std::optional<long long> folded_inside;
  std::vector<long long> folded_inside_ids;  // the first few of them
  // Fidelity to the input surface (sweep/hex_fidelity.h): |V_hex - V_input| /
  // V_input, and the one-sided distances input -> hex boundary and hex boundary
  // vertices -> input, relative to the input's bounding-box diagonal.
  std::optional<double> volume_error, input_to_hex, hex_to_input;
  struct End {
    std::string end;    // "min" or "max"
    std::string style;  // "cap" or "padded" (sweep/padded_end.h)
    double rim_angle_deg = 0;
    std::string reason;  // why this style (empty in reports that predate it)
  };
  std::vector<End> ends;  // how the sweep ends were closed (empty: not a sweep)
  struct Features {
    int chains = 0, chains_snapped = 0, chains_short = 0;  // input feature curves (optimize/snap_features.h)
    int corners = 0, corners_snapped = 0;
  };
  std::optional<Features> features;
  // Element shape beyond the scaled Jacobian: Verdict's hex aspect ratio
  // (quality/hex_aspect.h) and the lean of the sweep edges from the slice
  // normal (sweep/sweep_shear.h).
  struct Shape {
    double aspect_ratio_mean = 0, aspect_ratio_max = 0;
    double edge_ratio_max = 0;  // longest / shortest edge of one hex, max over all (quality/hex_aspect.h)
    double sweep_shear_mean_deg = 0, sweep_shear_max_deg = 0;
  };
  std::optional<Shape> shape;
  // The global untangler (optimize/untangle_hex_mesh.h), when the local
  // optimiser left inverted hexes: inverted before and after it.
  struct Untangle {
    int inverted_before = 0, inverted_after = 0;
    int steps = 0, vertices = 0;       // vertices: of the largest region
    std::vector<int> region_vertices;  // per round (the region grows while it helps)
    double seconds = 0;
  };
  std::optional<Untangle> untangle;
  // Rounds the optimiser ran (optimize_hex_mesh.h, step 4: a second one when
  // inverted or folded hexes remained); 0: not recorded (no optimiser, or a
  // report from before 2026-12-25).
  int optimizer_rounds = 0;
  // A sweep whose level sets split and merge (sweep/branching_sweep.h): its
  // branches (runs of one disk per level) and events (splits and merges).
  struct Branching {
    struct Branch {
      int first_level = 0, last_level = 0;  // the level sets the branch runs through
      int slices = 0, layers = 0;
      std::array<int, 3> resolution{};       // n_u, n_v, n_ring
      std::string start, end;                // "min", "max", "split N" / "merge N", or "cut cuts[i]"
      std::array<double, 2> u{-1, -1};       // u of the first and last level (-1: not in older reports)
    };
    struct Event {
      std::string kind;          // "split" or "merge"
      double value = 0;          // u between the two slices it lies between
      std::vector<int> below, above;  // branch ids
      int hexes = 0, crotch_hexes = 0, bridge_hexes = 0;  // of its junction
    };
    // Where the sweep closes across a cut (docs/config.md, "Several cuts").
    struct Closure {
      std::string cut;         // "cuts[i]"
      int from = -1, to = -1;  // the branch ending at the cut meets the one starting there
      int rotation = 0;        // quarter turns of the numbering where they meet
    };
    std::string bifurcation = "basic";  // junction style: "basic" or "valence5" (paper Fig. 8)
    std::vector<Branch> branches;
    std::vector<Event> events;
    std::vector<Closure> closures;
  };
  std::optional<Branching> branching;
};

// One block of the base complex: its structured size and the quality of its hexes.
struct BlockEntry {
  int id = 0;
  std::array<int, 3> size{{0, 0, 0}};  // hexes along the block's three directions
  long long hexes = 0;
  double scaled_min = 0, scaled_mean = 0;  // Verdict scaled Jacobian over its hexes
  long long inverted = 0;
};

struct BaseComplexReport {
  int components = 0;        // blocks (the paper's #Comp)
  int singular_edges = 0;    // mesh edges
  int singular_curves = 0;   // chains of singular edges between singular nodes
  int singular_nodes = 0;
  std::vector<BlockEntry> blocks;  // optional (empty: not listed)
};

struct PatchJacobianReport {
  bool certified_positive = false;  // true only if EVERY patch was certified (Bernstein bound > 0)
  double min_det_bound = 0;         // min over patches of the proved lower bound of det J
  double scaled_min = 0;            // min over Gauss points of all patches
  double scaled_mean = 0;           // mean over Gauss points of all patches
};

struct SurfaceDeviationReport {
  double max_rel = 0;  // max distance / input bbox diagonal
  double rms_rel = 0;
};

// Where a patch is worst: the parameter point, the physical point and the value there.
struct WorstPoint {
  std::string what;                  // "det J <= 0 (witness)" or "min scaled Jacobian (Gauss points)"
  std::array<double, 3> parameter{};  // (u, v, w) in the patch's knot domain
  std::array<double, 3> position{};   // model units
  double value = 0;                   // det J (witness) or scaled Jacobian there
};

struct PatchEntry {
  int id = 0;
  std::string status = "unchecked";  // "certified", "negative", "undecided", "unchecked"
  double min_det_bound = 0;
  double scaled_min = 0;
  double scaled_mean = 0;
  std::optional<double> deviation_max_rel;  // empty: the patch has no face on the outer surface
  std::optional<double> deviation_rms_rel;
  std::string remedy = "none";
  // Degree per direction (u, v, w) of the delivered patch: the fitter lowers it
  // where an edge class has too few cells or as a remedy.
  std::array<int, 3> degree{{0, 0, 0}};
  std::optional<WorstPoint> worst_point;  // filled for patches that are not certified
};

// One interface of a multipatch and the measured gap between its two sides.
struct InterfaceEntry {
  int patch_a = 0, side_a = 0, patch_b = 0, side_b = 0;  // sides 0..5 (lib/spline/multipatch.h)
  double gap = 0;                                         // model units
};

struct PatchesReport {
  int count = 0;
  int degree = 0;
  PatchJacobianReport jacobian;
  std::optional<double> interface_gap_max;  // model units; max distance between glued faces
  std::optional<SurfaceDeviationReport> surface_deviation;
  // Optional histogram of the scaled Jacobian at all Gauss points of all patches.
  std::optional<ReportHistogram> scaled_jacobian_histogram;
  std::vector<PatchEntry> per_patch;
  std::vector<InterfaceEntry> interfaces;  // optional per-interface gaps (empty: not listed)
};

// Resources of one stage as the run announced it (its progress line): wall
// and CPU seconds (all threads; TetGen's child process included) and the peak
// resident set size while the stage ran. A stage announced as "hexes" covers
// the timings assemble, optimize and quality.
struct StageResources {
  std::string stage;
  double wall_s = 0;
  std::optional<double> cpu_s;
  std::optional<double> peak_memory_mb;  // empty where the kernel cannot reset the peak (no /proc/self/clear_refs)
};

// Why a run stopped before its outputs were written (exit 2, 3 or 4): the
// report then holds only what was computed before (docs/report-schema.md).
struct ReportError {
  int code = 0;          // exit code (docs/exit-codes.md)
  std::string name;      // "bad_input", "bad_config", "unsupported_topology", ...
  std::string message;   // the one line printed on stderr, without the "hexsweep: " prefix
  std::string stage;     // the stage that was running ("config", "read", "validate", "field", ...)
};

// The automatic constraint search (no config; sweep/hexmesh_pipeline.h): every
// candidate in the order tried, the winner and why it won.
struct SearchReport {
  struct Candidate {
    std::string label;
    std::string status;  // "ranked", "failed", "not tried", "not ranked"
    std::string error;   // failed / not tried / not ranked: why (empty for ranked)
    // ranked only (the screening run's figures; folded_inside absent in
    // reports written before 2026-12-25):
    std::optional<long long> inverted, folded_inside, blocks;
    std::optional<double> min_sj, mean_sj, volume_error, input_to_hex;
    std::optional<double> seconds;  // ranked and failed
    // also run with the untangler at once (automatic_finish; the figures
    // above stay the screening run's); absent in reports written before
    // 2026-12-25
    std::optional<bool> untangled;
  };
  std::vector<Candidate> candidates;
  std::string winner, reason;
  bool screened = false;    // ranked without the global untangler
  std::optional<long long> width;  // candidates run side by side (absent before 2026-12-25)
  std::string extremities;  // what the extremity detection found (empty: not run)
};

// The whole-run time limit (--time-limit), when one was set: what it cut
// short (the automatic search, the optimiser, the untangler re-run), one line each.
struct TimeLimitReport {
  double seconds = 0;
  bool reached = false;  // something was cut short (stopped non-empty)
  std::vector<std::string> stopped;
};

struct RunReport {
  // "run" (the pipeline) or "check" (hexsweep check of a file made by any tool).
  std::string command = "run";
  std::string checked_file;                 // check: the file checked
  std::string checked_format;               // check: e.g. "MFEM NURBS mesh", "hex mesh (.vtu)"
  std::string tool_version;                 // e.g. "0.1.0"
  std::vector<std::string> command_line;    // argv as given
  std::optional<std::array<int, 3>> resolution;  // U, V, W
  std::optional<int> degree;
  std::optional<InputReport> input;
  std::optional<TetReport> tet;
  std::optional<SlicesReport> slices;
  std::optional<HexReport> hex;
  std::optional<BaseComplexReport> base_complex;
  std::optional<PatchesReport> patches;
  std::optional<SearchReport> automatic_search;  // empty: constraints from a config, or one candidate
  std::optional<TimeLimitReport> time_limit;     // empty: no time limit set
  // Seconds per stage in execution order (names are unique) and the wall time of the run.
  std::vector<std::pair<std::string, double>> timings_s;
  std::optional<double> total_s;
  std::optional<double> peak_memory_mb;
  std::vector<StageResources> stage_resources;  // in execution order (empty in older reports)
  std::vector<std::string> warnings;
  std::vector<std::string> output_files;  // file names relative to the output folder
  std::optional<ReportError> error;       // empty: the run got through every stage
};

// Number of per-patch entries whose status is "certified".
int certified_patch_count(const PatchesReport& patches);

// The report as JSON (layout: docs/report-schema.md).
nlohmann::json to_json(const RunReport& report);

// Inverse of to_json. Missing or null sections become empty optionals.
// Throws InputError(source, "...") naming the offending key when the JSON does
// not follow the schema (wrong type, missing required key, bad histogram).
RunReport report_from_json(const nlohmann::json& json, const std::string& source = "report.json");

// Reads and parses a report.json file; throws InputError(path, ...) if it is
// missing, not JSON, or does not follow the schema.
RunReport read_report_file(const std::string& path);

// Peak resident set size so far, in MiB: the larger of this process's (VmHWM
// from /proc/self/status, falling back to getrusage's ru_maxrss) and that of
// its largest finished child process (TetGen runs in one); NaN if unavailable.
double peak_memory_mb();

}  // namespace hexsweep
