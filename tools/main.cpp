// hexsweep: closed triangle mesh -> structured hex mesh -> multipatch B-spline
// volumes -> IGA files. Exit codes: docs/exit-codes.md.
#include <tbb/global_control.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "mesh/error.h"
#include "number_validators.h"

int main(int argc, char** argv) {
  using namespace hexsweep;
  CLI::App app{"hexsweep: structured all-hex meshes and multipatch spline volumes from closed triangle meshes "
               "by generalized sweeping"};
  app.set_version_flag("--version", std::string("hexsweep ") + HEXSWEEP_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  cli::GlobalOptions global;
  global.argv.assign(argv, argv + argc);
  app.add_flag("--quiet", global.quiet, "No progress output on stderr");
  app.add_option("--threads", global.threads, "Worker threads (0: all cores)")
      ->check(cli::non_negative_number);

  cli::Runner run;
  cli::add_tetmesh_command(app, run, global);
  cli::add_export_command(app, run, global);
  cli::add_check_command(app, run, global);
  cli::add_fit_command(app, run, global);
  cli::add_field_command(app, run, global);
  cli::add_slices_command(app, run, global);
  cli::add_hexmesh_command(app, run, global);
  cli::add_run_command(app, run, global);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message; its own codes (105 validation, 106 required,
    // ...) all map to our one documented usage code.
    return app.exit(e) == 0 ? 0 : int(ExitCode::usage);  // 0 for --help/--version
  }
  std::unique_ptr<tbb::global_control> threads;
  if (global.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    size_t(global.threads));
  try {
    if (run) run();
    return int(ExitCode::success);
  } catch (const Error& e) {
    std::cerr << "hexsweep: " << e.what() << "\n";
    return int(e.code());
  } catch (const std::bad_alloc&) {
    std::cerr << "hexsweep: out of memory\n";
    return int(ExitCode::internal_error);
  } catch (const std::exception& e) {
    std::cerr << "hexsweep: internal error: " << e.what() << "\n";
    return int(ExitCode::internal_error);
  }
}
