#pragma once
// In-slice smoothing of a slice layout before hex assembly. Upstream layouts
// take the inner quad Q from a smooth distance contour (paper §4.3), so Q's
// corners q_c are nearly flat (about 170 degrees) and the Q cells there are
// slivers; every hex layer inherits them. Laplacian sweeps over the layout's
// own quad mesh, with the boundary loop fixed and every interior vertex (q_c
// included), pull each q_c out towards its ring neighbours until the quads
// around it share the 360 degrees more evenly.
//
// 1. Plain Laplacian: Jacobi sweeps (order independent), half steps. Kept
//    unless it leaves a corner with sine below 0.5 (30 degrees) and below
//    half the layout's worst corner sine before (a sliver made out of a sound
//    layout): it drags strongly anisotropic layouts towards equal
//    edge lengths, and on a thin flat slice (a 15:1 fin) it pulled Q's ends
//    back from the tips and left the tip cells as slivers (worst corner sine
//    0.81 -> 0.16 on the finned tube's last slices).
// 2. Otherwise, from the unsmoothed layout: quality-monotone Gauss-Seidel
//    sweeps in a fixed order (deterministic), each vertex moving to its
//    neighbours' mean, or half or a quarter of the way, only if the smallest
//    corner sine of its quads (signed against each quad's normal before
//    smoothing) does not decrease.
// Moves are kept tangent to the slice (the local quad normal is projected
// out), so vertices stay on (curved) slices to second order. Same numbering,
// same boundary.
#include "skeleton2d/slice_layout.h"

namespace hexsweep {

// Precondition: layout.V matches layout_topology(layout.resolution).
// `iterations` sweeps of either kind; in step 2 each vertex tries the steps
// relaxation x {1, 1/2, 1/4} of the way to its neighbours' mean.
// Returns the largest vertex displacement.
double smooth_layout(SliceLayout& layout, int iterations = 30, double relaxation = 1.0);

}  // namespace hexsweep
