#pragma once
// The command-line options `hexsweep hexmesh` and `hexsweep run` share, bound
// to one HexmeshSettings (lib/pipeline/run_pipeline.h), so both commands take
// the same inputs with the same checks and help texts.
#include <CLI/CLI.hpp>

#include "pipeline/run_pipeline.h"

namespace hexsweep::cli {

void add_hexmesh_options(CLI::App* cmd, HexmeshSettings& settings);

}  // namespace hexsweep::cli
