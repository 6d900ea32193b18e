#pragma once
// Each subcommand lives in its own tools/cmd_<name>.cpp and registers itself
// with `add_<name>_command`. The callback it stores in `run` does the work and
// throws hexsweep::Error on failure; main() maps errors to exit codes.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace hexsweep::cli {

using Runner = std::function<void()>;

// Global options shared by every subcommand.
struct GlobalOptions {
  bool quiet = false;
  int threads = 0;  // 0: all cores
  std::vector<std::string> argv;  // the command line as given (recorded in reports)
};

void add_tetmesh_command(CLI::App& app, Runner& run, const GlobalOptions& global);
void add_export_command(CLI::App& app, Runner& run, const GlobalOptions& global);
void add_check_command(CLI::App& app, Runner& run, const GlobalOptions& global);
void add_fit_command(CLI::App& app, Runner& run, const GlobalOptions& global);
void add_field_command(CLI::App& app, Runner& run, const GlobalOptions& global);
void add_slices_command(CLI::App& app, Runner& run, const GlobalOptions& global);
void add_hexmesh_command(CLI::App& app, Runner& run, const GlobalOptions& global);
void add_run_command(CLI::App& app, Runner& run, const GlobalOptions& global);
// What `check` writes besides its printed report.
struct CheckOutputs {
  std::string json;     // --json: the check's own JSON (docs/report-schema.md, "hexsweep check --json")
  std::string html;     // --html: the report page shared with `run` (docs/report-html.md)
  std::string surface;  // -s: surface to measure a spline file's deviation against
  std::vector<std::string> command_line;
};
// `check` on a spline file (.xml .mfem .txt .h5).
void check_spline_file(const std::string& path, const CheckOutputs& outputs);

}  // namespace hexsweep::cli
