#pragma once
// hexsweep's HDF5 layout for multipatch spline volumes (docs/hdf5-layout.md):
// /patches/<k>/{degrees, knots_u, knots_v, knots_w, control_points, weights},
// /interfaces, /boundary, /quality/*, root attributes format / format_version.
// Deterministic bytes (no object timestamps), written atomically.
#include <string>

#include "spline/multipatch.h"

namespace hexsweep {

constexpr int hdf5_layout_version = 1;

void write_hdf5_multipatch(const std::string& path, const Multipatch& multipatch);

// Throws InputError(path, ...) for files that are not HDF5, not in this layout
// or hold inconsistent data.
Multipatch read_hdf5_multipatch(const std::string& path);

// Same from an in-memory file image (fuzzing, tests); `name` labels errors.
Multipatch read_hdf5_multipatch_image(const std::string& bytes, const std::string& name);

}  // namespace hexsweep
