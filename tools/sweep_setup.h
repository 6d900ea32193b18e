#pragma once
// Shared front half of `hexsweep field` and `hexsweep slices`: read + validate
// the surface (or the built-in example), tetrahedralize (and split along the
// config's cuts: `tet` is then the cut-open mesh), resolve the sweep
// constraints, solve the harmonic field, classify critical points.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "field/constraints.h"
#include "field/critical_points.h"
#include "field/cut_tets.h"
#include "field/harmonic_field.h"
#include "field/sweep_config.h"
#include "mesh/meshes.h"

namespace hexsweep::cli {

struct SweepSetupOptions {
  std::string input;   // empty: shapes::twisted_u_tube()
  std::string config;  // empty: automatic constraints
  double tet_size = 0;  // 0: config's tet_size, else TetrahedralizeConfig's default
  bool largest_component = false;
  bool repair = false;  // --repair (or "repair": true in the config)
};

struct SweepSetup {
  std::string name;  // input file or "built-in twisted U-tube"
  SurfaceMesh surface;
  TetMesh tet;
  std::vector<CutSide> cuts;  // the config's cuts, split into `tet`
  SweepConfig config;
  SweepConstraints constraints;
  SweepField field;
  CriticalPoints critical;
  double seconds_read = 0, seconds_tet = 0, seconds_field = 0;
};

// `say` prints one progress/warning line (respecting --quiet).
SweepSetup prepare_sweep(const SweepSetupOptions& o, const std::function<void(const std::string&)>& say);

// Registers INPUT, -c/--config, --tet-size, --largest-component, --repair on `cmd`.
void add_sweep_setup_options(CLI::App* cmd, SweepSetupOptions& o);

// One line per saddle / unintended extremum for logs.
std::string describe_point(const CriticalPoint& p);

}  // namespace hexsweep::cli
