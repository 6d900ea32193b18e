#pragma once
// Quality tetrahedral mesh of the volume enclosed by a validated surface,
// by the TetGen library (TetGen headers stay in tetrahedralize.cpp), with
// fallbacks when TetGen fails and a coarser copy for very fine inputs.
#include <functional>
#include <string>
#include <vector>

#include "mesh/deadline.h"
#include "mesh/meshes.h"

namespace hexsweep {

// How the tets were made: the mesher ("TetGen", "TetGen (-Y q2.0 retry)",
// "CGAL Mesh_3") and what the stage worked around, one line each.
struct TetStageInfo {
  std::string mesher;
  std::vector<std::string> notes;
  long long vertices = 0, tets = 0;  // of the mesh made (reported even when a later stage fails)
};

struct TetrahedralizeConfig {
  // Target tet edge length relative to the bounding-box diagonal. 0.03 gives
  // about 60k-120k tets on bunny-sized models: enough resolution for 200-600
  // level sets while keeping the harmonic solve near one second (DESIGN.md).
  double tet_size = 0.03;
  // TetGen's radius-edge ratio bound (-q).
  double radius_edge = 1.5;
  // Keep input triangles unsplit (-Y). Off by default: TetGen may add Steiner
  // points on the surface, which gives uniform element sizes even when the input
  // triangles are long and thin; every boundary face still lies in one input
  // triangle (TetMesh::boundary_face_triangle).
  bool preserve_surface = false;
  // Give TetGen each flat face of the input as one facet (coplanar_groups.h),
  // so that only creases and curved-surface edges are segments. Off (the
  // first try): one facet per input triangle, every input edge a segment.
  bool merge_flat_faces = false;
  // TetGen's Steiner points are capped (-S) at steiner_cap x (the points a
  // mesh of the requested size needs, i.e. the volume in tets of edge h plus
  // half the surface in triangles of edge h, + the input vertices, each of
  // which draws points around it). With one facet per triangle, inputs TetGen
  // handles well stay below 4.5 x that (the CAD-like ones of the 158 models
  // of bench/sweep_models.sh: anchor 4.4, triceratops 3.8, pinion 3.0, u.off
  // 0.9; the procedural capsule and U-tube of the tests 3.4 and 3.6); a CAD
  // tessellation with thin fans in its flat faces refines for minutes or
  // without end (CGAL's rotor_small: capped at 5.9 x it stops after 5 s, at
  // 6.9 x it never did; turbine: 12 x, 18 s). With one facet per triangle,
  // reaching the cap is a failure (the flat faces are merged next); with them
  // merged the capped mesh is kept (quality refinement stopped early, every
  // tet still valid). 0: no cap.
  double steiner_cap = 5;
  // With one facet per triangle the cap applies only to CAD-like inputs: at
  // least this share of the triangles in flat faces of two or more. Fine scans
  // of smooth shapes (few flat faces, nothing to merge) keep TetGen uncapped:
  // (the local hand, CGAL's armadillo: up to 15 x, every input vertex
  // drawing points around it at the default size).
  double cap_flat_share = 0.25;
  // On CAD-like inputs (cap_flat_share) one facet per triangle gets at most
  // this long (seconds; 0: no bound) before the flat faces are merged
  // instead: the cap bounds the points, not TetGen's time between them.
  double per_triangle_seconds = 60;
  // When TetGen fails (or reaches the Steiner cap) with one facet per
  // triangle: retry with the flat faces merged, then with safer switches (-Y,
  // radius-edge 2.0), then CGAL Mesh_3 (tetra/mesh3_tetrahedralize.h). Off: TetGen's error stands.
  bool fallback = true;
  // Inputs far finer than the tet size: when the mean input edge is shorter
  // than simplify_below x the tet edge h and the input has at least
  // simplify_min_faces triangles, tetrahedralise a copy simplified to edges of
  // about h / 3 with a distance bound of simplify_distance x h
  // (repair/simplify_surface.h), so the tet count follows the requested size.
  bool simplify_large = true;
  double simplify_below = 0.2;
  int simplify_min_faces = 20000;
  double simplify_distance = 0.1;
  // The meshers' child processes are killed at this point in time (none: no
  // limit) and the stage throws a TimeLimitError without trying the
  // fallbacks (a mesher that ran out of time leaves none for the next).
  Deadline deadline;
  // Called with the TetStageInfo once the tets are made (e.g. to put the
  // mesher into the run report); empty: nothing.
  std::function<void(const TetStageInfo&)> on_done;
};

// Precondition: `surface` is closed, manifold, outward-oriented and free of
// self-intersections (validate it first).
// Postconditions (checked in tests/tetra): every tet has positive volume; every
// boundary face lies in the flat face (coplanar_groups) of the input triangle
// named by boundary_face_triangle, which holds its centroid (on curved parts a
// flat face is one triangle);
// every input vertex is a tet vertex (input_vertex); the tet volume equals the
// enclosed volume.
// Throws InputError-like hexsweep::Error when every mesher rejects the input
// (the message gives TetGen's error and what the fallbacks said).
//
// TetGen runs in a child process (tetra/isolated.h): on some inputs it fails
// an assert() or calls exit(), which would end the whole program. A child that
// dies that way counts as a failure; the fallbacks run (also isolated) unless
// config.fallback is off. `info` (and config.on_done) receive the mesher that
// made the tets and what was worked around (fallback used, input simplified).
//
// When the tets come from a simplified copy or from Mesh_3, their boundary does
// not lie in the input triangles; the links to the input are re-derived by
// closest points (link_to_input_surface): boundary_face_triangle is the input
// triangle closest to the face's centroid, vertex_surface_triangle the one
// closest to the vertex, input_vertex the corner nearest to the input vertex of
// the tet-boundary triangle closest to it. The hex stage projects onto, and
// measures against, the input surface in every case.
TetMesh tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeConfig& config = {},
                       TetStageInfo* info = nullptr);

// Re-derives boundary_face_triangle, vertex_surface_triangle and input_vertex
// of `tets` against `input` by closest points (see above).
void link_to_input_surface(TetMesh& tets, const SurfaceMesh& input);

// tetrahedralize() for a surface read from file `name`: errors about the input
// (ExitCode::bad_input) are prefixed with the name, so the message names the file.
TetMesh tetrahedralize_input(const SurfaceMesh& surface, const TetrahedralizeConfig& config, const std::string& name,
                             TetStageInfo* info = nullptr);

// TetGen alone, in this process (no protection against its assert/exit, no fallback).
// `flat_faces`: coplanar_groups(surface) when the caller has it (computed here otherwise).
TetMesh tetrahedralize_in_process(const SurfaceMesh& surface, const TetrahedralizeConfig& config = {},
                                  const Eigen::VectorXi* flat_faces = nullptr);

}  // namespace hexsweep
