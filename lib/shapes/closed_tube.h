#pragma once
// Closed tubes: a section swept once around a closed centreline, for sweeps
// around a cut handle (docs/config.md, "cuts").
//
//   SurfaceMesh closed_tube(curve, section, up, turns, around, along)
//     curve(t), t in [0, 1): the closed centreline (curve(1) = curve(0));
//     section(t): semi-axes and twist (TubeSection; offset_n ignored) in the
//     frame N = up minus its tangent part (normalised), B = T x N, so `up`
//     must never be parallel to the tangent; the section at t -> 1 must be the
//     one at t = 0 turned by `turns` full turns (an ellipse closes after a
//     half turn, a circle after any), and turns * around must be an integer:
//     the last ring of vertices is joined to the first shifted by it.
//     `around` vertices per section, `along` sections.
//   Returns a closed, outward-oriented, manifold triangle surface of genus 1.
//   SurfaceMesh twisted_elliptic_ring(R, a, b, around)
//     In the xy plane around z, major radius R, an ellipse (a along the radius,
//     b along z) turned by half a turn around the ring.
//   SurfaceMesh trefoil_knot(r, around)
//     A circular tube of radius r around the trefoil (sin t + 2 sin 2t,
//     cos t - 2 cos 2t, -sin 3t), t in [0, 2 pi) (strands about 1.5 apart).
#include <functional>

#include "mesh/meshes.h"
#include "shapes/procedural.h"

namespace hexsweep::shapes {

SurfaceMesh closed_tube(const std::function<Vec3(double)>& curve, const std::function<TubeSection(double)>& section,
                        const Vec3& up, double turns, int around, int along);

SurfaceMesh twisted_elliptic_ring(double R = 3.0, double a = 1.0, double b = 0.6, int around = 32);

SurfaceMesh trefoil_knot(double r = 0.45, int around = 20);

}  // namespace hexsweep::shapes
