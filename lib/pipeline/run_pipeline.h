#pragma once
// `hexsweep run`: the whole pipeline from a closed triangle mesh to IGA files
// (DESIGN.md stages 1-15) as one library call.
//
//   validate -> tetrahedralize -> field -> slices -> corners -> layouts ->
//   hexes -> optimise -> base complex -> fit -> certify -> export -> report
//
// Every output goes into a staging folder first and is moved into `output_dir`
// only when the run got through all stages (lib/pipeline/staged_directory.h);
// a run that fails with an error leaves earlier results untouched. A run that
// completes but leaves inverted hexes or uncertified patches still delivers its
// files (so the user can inspect them) and reports `quality_ok == false`; the
// CLI then exits with ExitCode::quality_failure.
#include <functional>
#include <string>
#include <vector>

#include "report/run_report.h"
#include "sweep/hexmesh_pipeline.h"

namespace hexsweep {

// The hex-mesh settings `hexsweep hexmesh` and `hexsweep run` share, as given
// on the command line (0 / empty / false: the config's or the default value).
struct HexmeshSettings {
  std::string input;        // closed surface file; empty: the built-in example
  std::string config_file;  // sweep config JSON (docs/config.md); empty: automatic
  std::string resolution;   // "U,V,W" (0 = automatic per direction); empty: automatic
  double element_size = 0;  // target hex edge in model units (in-slice cells and layers); 0: automatic;
                            // a direction given in `resolution` overrides it
  int slices = 0;           // level sets; 0: config or default
  double tet_size = 0;      // relative to the bbox diagonal; 0: config or default
  bool largest_component = false;
  bool repair = false;           // --repair (or "repair": true in the config): repair the input first
  std::string repaired_surface;  // --repaired-surface: write the repaired, validated surface here
  std::string ends = "auto";  // sweep ends: "auto", "cap" or "padded" (sweep/padded_end.h)
  std::string bifurcation;    // "basic" or "valence5" (sweep/assemble_hexes.h); empty: the config's, else basic
  double feature_angle = 45;  // degrees: input creases the hex boundary snaps onto; 0: none
  double search_budget = 0;   // seconds of automatic-candidate screening (automatic_budget_seconds); 0: none
  int search_width = 0;  // automatic candidates side by side (automatic_width); 0: the threads, at most 4
  int search_after_valid = 1;  // candidates ranked after the first valid one (automatic_after_valid); -1: all
  double time_limit = 0;      // --time-limit: whole-run limit in seconds (HexmeshPipelineConfig::deadline);
                              // 0: the config's "time_limit", else none
  bool ascii = false;         // .vtu/.vtp with ASCII data arrays instead of zlib-compressed binary
};

struct RunConfig : HexmeshSettings {
  std::string output_dir = "hexsweep-out";
  int degree = 3;           // spline degree per direction
  int spans = 0;            // knot spans per edge class; 0: from the block resolution
  std::vector<std::string> command_line;  // recorded in report.json
};

struct RunResult {
  RunReport report;
  std::vector<std::string> files;  // final paths of the written files
  bool quality_ok = false;         // no inverted hex, every patch certified, the mesh fills the shape (fills_shape)
  std::string quality_problem;     // one line when !quality_ok
};

// Parses "U,V,W" into config (non-negative integers; 0 = automatic). Throws ConfigError.
void parse_resolution(const std::string& text, HexmeshPipelineConfig& config);

// Parses "auto", "cap" or "padded". Throws ConfigError naming the choices.
SweepEnd parse_sweep_end(const std::string& text);

// The pipeline configuration for `settings`: the sweep config file read (empty:
// automatic constraints), "U,V,W" parsed, the overrides applied. Throws
// ConfigError (and InputError for an unreadable config file).
HexmeshPipelineConfig hexmesh_config(const HexmeshSettings& settings);

// The surface a command works on: `input` read from file (reader notes go to
// `say`), or the built-in example with its constraints set in `sweep` when
// `input` is empty. `name` receives the name used in messages.
SurfaceMesh load_input_surface(const std::string& input, SweepConfig& sweep, std::string& name,
                               const std::function<void(const std::string&)>& say);

// `say(line)` receives progress lines (stage k/N, percent) and warnings.
// Throws the lib/mesh/error.h classes for bad input, config, topology or output.
RunResult run_pipeline(const RunConfig& config, const std::function<void(const std::string&)>& say);

}  // namespace hexsweep
