#pragma once
// The sweep design a run used, written back as a config (docs/config.md) that
// reproduces it with `-c`: `hexsweep field` and `run` write it as sweep.json
// beside their outputs, so a user can start from the automatic choice and edit.
//
//   explicit_sweep_config(used, constraints, surface) -> SweepConfig
//     `used`: the config the constraints were resolved from. For the automatic
//     default (used.automatic()), the diameter ends in constraints.diameter_ends
//     become geodesic selectors (the same boundary graph and Dijkstra as the
//     default, so the same vertices) of radius used.automatic_radius x the
//     bounding-box diagonal of `surface`; otherwise `used` as it is.
//     `tet`: the tet mesh the constraints index.
//   sweep_config_json(config, description) -> the JSON object parse_sweep_config
//     reads back to the same selectors (numbers with round-trip precision):
//     min, max, slices, tet_size (when set), allow_holes, repair, trim_regions,
//     description.
//   write_sweep_config(path, config, description): that object, atomically;
//     throws OutputError naming `path`.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "field/constraints.h"
#include "field/sweep_config.h"

namespace hexsweep {

SweepConfig explicit_sweep_config(const SweepConfig& used, const SweepConstraints& constraints,
                                  const SurfaceMesh& surface, const TetMesh& tet);

nlohmann::json sweep_config_json(const SweepConfig& config, const std::string& description);

void write_sweep_config(const std::string& path, const SweepConfig& config, const std::string& description);

}  // namespace hexsweep
