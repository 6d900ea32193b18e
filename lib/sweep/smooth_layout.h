#pragma once
// In-slice smoothing of a slice layout before hex assembly. Upstream layouts
// take the inner quad Q from a smooth distance contour (paper §4.3), so Q's
// corners q_c are nearly flat (about 170 degrees) and the Q cells there are
// slivers; every hex layer inherits them. A few Laplacian sweeps over the
// layout's own quad mesh, with the boundary loop fixed and every interior
// vertex (q_c included) free, pull each q_c out towards its ring neighbour
// until the three quads around it share the 360 degrees evenly. Moves are kept
// tangent to the slice (the local quad normal is projected out), so vertices
// stay on (curved) slices to second order. Same numbering, same boundary.
#include "skeleton2d/slice_layout.h"

namespace hexsweep {

// Precondition: layout.V matches layout_topology(layout.resolution).
// Returns the largest vertex displacement.
double smooth_layout(SliceLayout& layout, int iterations = 30, double relaxation = 0.5);

}  // namespace hexsweep
