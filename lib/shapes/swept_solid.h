#pragma once
// Swept solids with shaped ends: the procedural test shapes of the robust
// sweep core (issue 12). Each is a tube (a varying elliptic section swept along
// a curve with rotation-minimising frames) whose two ends are flat, filleted
// or rounded, sampled so that triangles stay near-equilateral in the body and
// the end zones (fillets, domes) get rings at equal angle steps.
//
//   SurfaceMesh swept_solid(curve, length, section, ends, around)
//     curve(s): centreline by arc length s in [0, length].
//     section(s): semi-axes, twist and centre offset of the section at s
//     (TubeSection, procedural.h).
//     ends: how each end closes (see SweptEnd); the end zones lie inside
//     [0, length] (a fillet of radius f takes the first / last f of it, a
//     dome of depth c the first / last c).
//   Returns a closed, outward-oriented, manifold triangle surface.
#include <functional>

#include "mesh/meshes.h"
#include "shapes/procedural.h"

namespace hexsweep::shapes {

struct SweptEnd {
  enum class Kind { flat, fillet, round } kind = Kind::flat;
  // fillet: radius of the quarter-circle rounding between the end face and the
  // wall (the section shrinks by an offset of up to `size`); round: depth of
  // the ellipsoidal dome (the section is scaled down to a point).
  double size = 0;
};

SurfaceMesh swept_solid(const std::function<Vec3(double)>& curve, double length,
                        const std::function<TubeSection(double)>& section, SweptEnd start, SweptEnd end,
                        int around = 48);

// Straight bar along +z of the given length with an elliptic section (semi-axes
// a, b) twisted uniformly by `twist` radians, flat ends joined to the wall by
// fillets of radius `fillet` (0: sharp edges).
SurfaceMesh twisted_bar(double a = 1.0, double b = 0.5, double length = 6.0,
                        double twist = 1.5707963267948966, double fillet = 0.1, int around = 48);

// Capsule: cylinder of radius r along +z, shaft `length`, hemispherical ends
// (total height length + 2 r).
SurfaceMesh capsule(double r = 0.6, double length = 2.4, int around = 48);

// A circular tube of radius r along +z that flattens into a fin: over the last
// `transition` of its length the section widens to semi-axes
// (fin_width / 2, fin_thickness / 2); flat ends.
SurfaceMesh finned_tube(double r = 0.5, double length = 5.0, double fin_width = 3.0,
                        double fin_thickness = 0.2, double transition = 1.5, int around = 64);

// A circular tube of radius r along +z with two one-sided bulges (depth
// `bulge`, bell-shaped, axial width about 2 `width`) at 1/3 and 2/3 of its
// length, on opposite sides; flat ends.
SurfaceMesh bulged_tube(double r = 0.6, double length = 6.0, double bulge = 0.5, double width = 0.6,
                        int around = 48);

// Twisted elliptic U-tube (as u_tube) whose two ends are ellipsoidal domes of
// depth `dome` instead of flat disks.
SurfaceMesh round_ended_u_tube(double R = 2.0, double r = 0.8, double leg = 3.0,
                               double twist = 1.5707963267948966, double aspect = 0.6, double dome = 0.8,
                               int around = 40);

}  // namespace hexsweep::shapes
