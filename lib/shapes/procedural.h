#pragma once
// Exact procedural test shapes: closed, outward-oriented, manifold triangle
// surfaces generated in code, so unit tests need no data files.
//
// Every generator returns a SurfaceMesh; `resolution` is the number of
// segments around a cross-section (along-curve counts follow from it so that
// triangles stay close to equilateral).
#include <functional>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep::shapes {

// The closed surface of vertices V and triangles F, turned over if it
// encloses negative volume (so every procedural shape is outward oriented).
SurfaceMesh outward_surface(const std::vector<Vec3>& V, const std::vector<Eigen::Vector3i>& F);

// Axis-aligned box [lo, hi], each face split into n x n quads (2 triangles each).
SurfaceMesh box(const Vec3& lo, const Vec3& hi, int n = 4);

// Cross-section of a tube at curve parameter t in [0,1].
struct TubeSection {
  double a = 1.0;      // semi-axis along the frame's normal
  double b = 1.0;      // semi-axis along the frame's binormal
  double twist = 0.0;  // extra rotation of the section (radians) at t
  double offset_n = 0; // centre offset along the frame's normal (a one-sided bulge)
};

// Generalised tube: a (possibly elliptic, twisting) section swept along
// `curve(t)`, t in [0,1], with rotation-minimising frames and flat disk caps at
// both ends. `around` segments per section, `along` sections (0 = choose from
// arc length so triangles are near-equilateral).
SurfaceMesh tube(const std::function<Vec3(double)>& curve,
                 const std::function<TubeSection(double)>& section, int around = 32, int along = 0);

// The same through explicit curve parameters ts (increasing, ts.front() = 0,
// ts.back() = 1): section i is section(ts[i]) at curve(ts[i]). A section whose
// semi-axes are (near) zero at an end still gets a small disk cap there.
SurfaceMesh tube_through(const std::function<Vec3(double)>& curve,
                         const std::function<TubeSection(double)>& section, const std::vector<double>& ts,
                         int around = 32);

// Straight circular cylinder of the given radius along +z from z=0 to z=height.
SurfaceMesh cylinder(double radius = 1.0, double height = 4.0, int around = 32);

// Elliptic cylinder (semi-axes a along x, b along y) along +z.
SurfaceMesh elliptic_cylinder(double a, double b, double height, int around = 48);

// Quarter-circle bent tube: centreline radius R, tube radius r.
SurfaceMesh bent_tube(double R = 3.0, double r = 1.0, int around = 32);

// U-tube: two straight legs of length `leg` joined by a half circle of radius R
// (legs along +y, from x=-R and x=+R), tube radius r, section twisted by `twist`
// radians from one end to the other (an ellipse with a = r, b = aspect * r).
SurfaceMesh u_tube(double R = 2.0, double r = 0.8, double leg = 3.0, double twist = 0.0,
                   double aspect = 1.0, int around = 32);

// The built-in example: a twisted elliptic U-tube.
SurfaceMesh twisted_u_tube(int around = 32);

// Torus around the z axis lying flat in the xy plane: major radius R, minor r.
SurfaceMesh torus(double R = 3.0, double r = 1.0, int around = 24);

}  // namespace hexsweep::shapes
