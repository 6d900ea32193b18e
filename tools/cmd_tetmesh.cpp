// `hexsweep tetmesh`: placeholder registration until lib/io lands (issue 2).
#include "commands.h"

namespace hexsweep::cli {
void add_tetmesh_command(CLI::App& app, Runner& run, const GlobalOptions&) {
  auto* cmd = app.add_subcommand("tetmesh", "Tetrahedralize a closed surface (TetGen)");
  cmd->callback([&run] { run = [] {}; });
}
}  // namespace hexsweep::cli
