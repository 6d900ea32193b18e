#pragma once
// The built-in example every command falls back to without INPUT: the twisted
// elliptic U-tube of shapes::twisted_u_tube(), swept from one leg's end cap to
// the other's.
#include <string>

#include "field/sweep_config.h"
#include "mesh/meshes.h"

namespace hexsweep {

inline const char* builtin_example_name() { return "built-in twisted U-tube"; }
SurfaceMesh builtin_example_surface();
// Sets min/max to the two end caps (both lie in the plane y = 0, one at x < 0,
// one at x > 0) when `sweep` has no constraints yet.
void builtin_example_constraints(SweepConfig& sweep);

}  // namespace hexsweep
