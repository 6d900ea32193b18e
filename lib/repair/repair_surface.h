#pragma once
// Opt-in surface repair (`--repair`, config "repair": true) with CGAL's
// Polygon Mesh Processing (CGAL headers stay in repair_surface.cpp).
//
// Input:  a triangle soup as read from a file (SurfaceMesh; anything goes:
//         duplicate vertices and faces, open borders, flipped faces,
//         degenerate triangles, self-intersections).
// Output: RepairResult: the repaired triangles, what was changed (counted per
//         operation), and for every output vertex its row in the input (-1 for
//         vertices a repair created), so config vertex indices and untouched
//         positions carry over. The result is NOT validated here:
//         validate_surface() runs on it as on any input, so what could not be
//         repaired is still an exit-2 error naming the problem.
//
// Operations, in order (each one counted in RepairCounts):
//   1. merge vertices at identical positions
//      (merge_duplicate_points_in_polygon_soup);
//   2. drop faces repeating a vertex after the merge, and duplicate faces
//      (same three vertices, either orientation; merge_duplicate_polygons_in_polygon_soup);
//   3. orient the soup consistently (orient_polygon_soup; vertices shared by
//      several fans are duplicated) and build a halfedge mesh;
//   4. stitch border edges with the same end positions (stitch_borders);
//   5. remove zero-area faces (remove_degenerate_faces) and needle/cap faces
//      (experimental::remove_almost_degenerate_faces, longest/shortest edge
//      > needle_ratio or an angle > cap_angle_deg);
//   6. fill holes whose border has at most max_hole_edges edges and a length of
//      at most max_hole_perimeter x the bounding-box diagonal
//      (triangulate_refine_and_fair_hole); larger holes stay open (exit 2);
//   7. remove self-intersections (experimental::remove_self_intersections,
//      which re-meshes and fills the intersecting region locally; when that
//      leaves some, experimental::autorefine_and_remove_self_intersections,
//      which splits the faces along the intersection curves and keeps the
//      outer hull).
// Vertices no operation touched keep their exact input position.
#include <string>

#include "mesh/meshes.h"

namespace hexsweep {

struct RepairOptions {
  // Hole filling limits (step 6): the documented "small hole" has at most
  // 200 border edges and a border length of at most half the bounding-box
  // diagonal (CGAL's blade: two holes of 120 edges, 0.18 x the diagonal).
  int max_hole_edges = 200;
  double max_hole_perimeter = 0.5;  // relative to the bounding-box diagonal
  // Needle / cap faces (step 5).
  double needle_ratio = 1000;    // longest / shortest edge
  double cap_angle_deg = 179;    // largest angle
  bool self_intersections = true;  // step 7
};

struct RepairCounts {
  long merged_vertices = 0;       // vertices merged into another at the same position
  long degenerate_faces = 0;      // faces repeating a vertex or of zero area, removed (or flipped away)
  long duplicate_faces = 0;       // faces with the same vertices as another, removed
  long unreferenced_vertices = 0; // vertices no face uses, removed
  long reoriented_faces = 0;      // faces flipped to agree with their neighbours
  long split_vertices = 0;        // non-manifold vertices duplicated by orientation
  long stitched_edges = 0;        // border edge pairs stitched together
  long needle_faces = 0;          // needle / cap faces removed (or flipped away)
  long filled_holes = 0;          // holes closed
  long hole_faces = 0;            // triangles added in them
  long open_holes = 0;            // holes left open (too large)
  long self_intersecting_pairs = 0;   // intersecting face pairs found before step 7
  bool self_intersections_removed = false;  // step 7 removed all of them
  long total() const {
    return merged_vertices + degenerate_faces + duplicate_faces + unreferenced_vertices + reoriented_faces + split_vertices + stitched_edges +
           needle_faces + filled_holes + (self_intersections_removed ? self_intersecting_pairs : 0);
  }
};

struct RepairResult {
  SurfaceMesh mesh;
  RepairCounts counts;
  Eigen::VectorXi input_row;  // per vertex of mesh: row in the input, -1 when created
};

RepairResult repair_surface(const SurfaceMesh& soup, const RepairOptions& options = {});

// One line for stderr: "repaired: merged 3 duplicate vertices, ..." or
// "repair: nothing to repair".
std::string describe_repairs(const RepairCounts& counts);

}  // namespace hexsweep
