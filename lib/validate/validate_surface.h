#pragma once
// Input validation (DESIGN.md stage 1): turns the triangles read from a file
// into a closed, oriented, manifold SurfaceMesh, or throws InputError naming
// the file and the first problem found. Runs before any heavy work.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mesh/meshes.h"
#include "repair/repair_surface.h"

namespace hexsweep {

struct ValidatedSurface;

struct ValidationOptions {
  // Keep only the component enclosing the largest volume instead of failing
  // when the surface has several (CLI: --largest-component).
  bool largest_component = false;
  // Repair the input first (lib/repair/repair_surface.h; CLI --repair, config
  // "repair": true). Off by default: a defective input is an error naming the
  // defect, and only an explicit request changes the user's geometry.
  bool repair = false;
  RepairOptions repair_options;
  // Called with the result once validation succeeded (e.g. to write the
  // repaired surface before the long stages run); empty: nothing.
  std::function<void(const ValidatedSurface&)> on_valid;
};

struct ValidatedSurface {
  SurfaceMesh mesh;                   // closed, manifold, outward, one component
  std::vector<std::string> warnings;  // one line each, already naming the file
  int genus = 0;                      // of the kept component (Euler characteristic)
  int components = 1;                 // components found in the input
  // For every vertex of `mesh`: its row in the input (unreferenced vertices
  // and dropped components are removed, so rows may shift; -1 for a vertex
  // the repair created).
  Eigen::VectorXi input_vertex;
  std::optional<RepairCounts> repairs;  // what --repair changed (empty: no repair asked)
  double area = 0, volume = 0;        // of `mesh` (volume > 0)
};

// Checks, in this order, and throws InputError(file_name, problem) on:
//   face indices out of range; non-finite coordinates; faces repeating a vertex
//   or of zero area; vertices at identical positions; edges shared by more than
//   two faces (non-manifold edges); open boundary (the message gives the number
//   of boundary loops); inconsistent orientation between neighbouring faces;
//   non-manifold vertices (several fans of faces meet at one vertex); several
//   components (unless options.largest_component); zero enclosed volume;
//   self-intersections (CGAL::Polygon_mesh_processing::does_self_intersect).
// Fixes with a warning instead: unreferenced vertices (removed), inward
// orientation (all faces flipped), extra components with largest_component.
// With options.repair the input goes through repair_surface() first and these
// checks then run on the repaired surface; a problem the repair left is thrown
// as "<file>: after --repair (<what was repaired>): <problem>"; warnings
// start with the repair line.
ValidatedSurface validate_surface(const SurfaceMesh& input, const std::string& file_name,
                                  const ValidationOptions& options = {});

}  // namespace hexsweep
