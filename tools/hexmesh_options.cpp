#include "hexmesh_options.h"

#include <cctype>

#include "number_validators.h"

namespace hexsweep::cli {

void add_hexmesh_options(CLI::App* cmd, HexmeshSettings& s) {
  cmd->add_option("input", s.input,
                  "Closed surface (.off .obj .stl .ply); without it the built-in twisted U-tube is used");
  cmd->add_option("-c,--config", s.config_file,
                  "Sweep config JSON (min/max constraints, slices; docs/config.md); without it the end regions "
                  "are chosen automatically, trying several candidates");
  cmd->add_option("--resolution", s.resolution,
                  "U,V,W: inner-quad cells U x V per slice and W layers along the sweep (0: automatic)");
  cmd->add_option("--element-size", s.element_size,
                  "Target hex edge length in model units, in the slices and along the sweep (default: "
                  "sqrt(median slice area) / 12); --resolution overrides the directions it gives")
      ->check(positive_number);
  cmd->add_option("--slices", s.slices, "Number of level sets (overrides the config)")->check(CLI::Range(2, 100000));
  cmd->add_option("--tet-size", s.tet_size, "Tet edge length relative to the bounding-box diagonal")
      ->check(CLI::Range(0.002, 1.0));
  cmd->add_option("--ends", s.ends,
                  "Sweep ends: cap (last hex layer on the end surface), padded (an end block, so rim hexes "
                  "do not fold on smooth ends), auto (pad where the end surface continues the wall smoothly; "
                  "default)")
      ->check(CLI::IsMember({"auto", "cap", "padded"}));
  cmd->add_option("--bifurcation", s.bifurcation,
                  "Junctions where the sweep splits or merges: basic (one saddle patch between two parts, a "
                  "valence-6 boundary node on each side) or valence5 (two saddle patches with a bridge block "
                  "between them, two valence-5 nodes; paper Fig. 8). Default: the config's \"bifurcation\", "
                  "else basic")
      ->check(CLI::IsMember({"basic", "valence5"}));
  cmd->add_option("--feature-angle", s.feature_angle,
                  "Input edges whose faces' normals differ by more than this (degrees) are creases the hex "
                  "boundary is snapped onto (default 45; 0: no snapping)")
      ->check(CLI::Range(0.0, 179.0));
  cmd->add_option("--search-budget", s.search_budget,
                  "Without a config: stop starting new automatic candidates once their screening has taken "
                  "this many seconds (default 0: try them all; docs/config.md)")
      ->check(non_negative_number);
  cmd->add_option("--search-width", s.search_width,
                  "Without a config: how many automatic candidates run side by side (default 0: the worker "
                  "threads, at most 4; 1: one at a time). The mesh kept does not depend on it; memory grows "
                  "with it (docs/config.md)")
      ->check(non_negative_number);
  cmd->add_option(
         "--search-after-valid", s.search_after_valid,
         "Without a config: once a candidate is valid (no inverted or folded hex, filling the shape) "
         "but its min scaled Jacobian is below 0.3, rank this many more and stop (default 1; -1: "
         "rank every candidate, slower, sometimes a higher minimum; docs/config.md)")
      ->check(CLI::Range(-1, 1000000));
  cmd->add_option("--time-limit", s.time_limit,
                  "Whole-run limit in seconds: the automatic search keeps the best candidate so far, the "
                  "optimiser stops with what it has, the tet mesher is stopped at half the time left; before "
                  "any hex mesh exists the run ends with exit 8 (default 0: none; docs/exit-codes.md)")
      ->check(non_negative_number);
  cmd->add_flag("--ascii", s.ascii,
                "Write .vtu/.vtp data arrays as ASCII text instead of zlib-compressed binary (larger, slower, "
                "readable by eye)");
  cmd->add_flag("--largest-component", s.largest_component,
                "Keep only the component enclosing the largest volume instead of failing");
  cmd->add_flag("--repair", s.repair,
                "Repair the input first (duplicate vertices/faces, orientation, borders, degenerate and needle "
                "faces, small holes, self-intersections; docs/exit-codes.md); the run then uses the repaired surface");
  cmd->add_option("--repaired-surface", s.repaired_surface,
                  "With --repair: write the repaired surface (.off or .obj) once it is valid")
      ->check([](const std::string& f) {
        const auto dot = f.find_last_of('.');
        std::string ext = dot == std::string::npos ? "" : f.substr(dot);
        for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        return ext == ".off" || ext == ".obj" ? std::string() : "the repaired surface must be a .off or .obj file";
      });
}

}  // namespace hexsweep::cli
