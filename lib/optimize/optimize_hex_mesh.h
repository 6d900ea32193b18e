#pragma once
// Smoothing and quality optimisation of a hex mesh whose boundary should lie on
// a given surface (paper §6: Laplacian smoothing, then a Knupp-style
// optimisation of the worst elements).
//
// 1. Laplacian smoothing, Gauss-Seidel over a vertex colouring (vertices of one
//    colour share no hex, so each colour runs in parallel with TBB): free
//    vertices move to the mean of their edge neighbours, surface vertices to the
//    mean of their boundary neighbours and then onto the surface, curve vertices
//    along their curve (and onto the surface when on the boundary), fixed
//    vertices stay. "Smart" acceptance: a move may not push its hexes' minimum
//    scaled Jacobian below min(previous, smart_floor).
// 2. Untangling and optimisation: every vertex of a hex with scaled Jacobian
//    below `target` does a pattern search (within its mobility) maximising the
//    minimum scaled Jacobian of its hexes; inverted hexes are below any target,
//    so they are untangled first by the same rule.
// Before 1, with input feature curves given, boundary vertices are snapped
// onto them (snap_features.h) and from then on slide along them.
// 3. Inverted hexes that remain: the global untangler (untangle_hex_mesh.h),
//    then step 2 again.
// 3b. Hexes whose corners are valid but whose trilinear map folds inside (a
//    warped face; quality/trilinear_jacobian.h): their vertices search once
//    more, now with those hexes counted right after the inverted ones.
// 4. When inverted or folded hexes remain, 1-3b again from the result (up to
//    max_rounds rounds, kept only while a round improves: fewer inverted, then
//    fewer folded, then a higher minimum), with the vertices classified anew
//    on the untangled mesh (the travel and edge guards still count from the
//    positions the first round started from).
// 5. The result names every hex that is still inverted (scaled Jacobian <= 0);
//    nothing is hidden.
#include <string>
#include <vector>

#include "geometry/feature_curves.h"
#include "geometry/surface_projector.h"
#include "mesh/meshes.h"
#include "optimize/untangle_hex_mesh.h"

namespace hexsweep {

struct OptimizeConfig {
  int smoothing_iterations = 5;
  double relaxation = 0.7;        // fraction of the Laplacian step taken
  bool smart = true;              // reject moves that lower local quality (see above)
  double smart_floor = 1.0;       // 1: a move may never lower its hexes' minimum quality
  int optimization_passes = 60;
  double target = 0.5;            // optimise vertices of hexes below this quality (raising the
                                  // minimum costs mean quality, so only bad hexes are touched)
  double feature_angle = 50.0;    // degrees; boundary dihedral angle that makes a feature curve
  bool project_boundary = true;   // project surface/curve vertices onto the surface first
  // Let the optimisation (not the smoothing) move vertices of interior singular
  // curves in any direction; the curves keep their topology, only their shape changes.
  bool free_singular_curves = true;
  // No smoothing or search move takes a vertex farther than this many of its
  // starting mean edge lengths from where it started (0: unbounded). The
  // scaled Jacobian is scale-invariant, so around a cluster of inverted hexes
  // the search could otherwise raise it by stretching hexes far out of the
  // shape (measured: vertices thrown ~1e6 model units on a bunny sweep).
  double max_travel_edges = 3.0;
  // No smoothing or search move makes an edge shorter than this fraction of
  // its starting length (0: no guard). The scaled Jacobian normalises every
  // corner frame, so it cannot see an edge shrink: without the guard the
  // max-min search slid neighbours together (edges at 4e-5 of their hex on
  // CGAL's u.off, over 2,000 below a twentieth on the blade), hexes whose
  // trilinear det J vanishes along the collapsed edge, and the fit could not
  // certify their patches. The global untangler's energy sees size itself.
  double min_edge_fraction = 0.05;
  // After the local search: the global barrier untangler (untangle_hex_mesh.h)
  // when inverted hexes remain, then the local search again.
  bool untangle = true;
  // Last: rounds of the search over the vertices of hexes that are valid at
  // every corner but whose trilinear map is not proven positive inside
  // (quality/trilinear_jacobian.h), counting those hexes right after the
  // inverted ones (0: skip).
  int inside_rounds = 5;
  // With input features given: hex-boundary creases (dihedral above
  // feature_angle) away from every matched input feature chain (chains too
  // short to snap do not count) slide on the surface instead of along
  // themselves (the input is smooth there).
  bool release_smooth_creases = true;
  UntangleConfig untangle_config;
  // Rounds of 1-3b at most (4. above); 1: one round.
  int max_rounds = 2;
  // No smoothing iteration, optimisation pass or untangler step starts after
  // it, nor a vertex's search within a pass (mesh/deadline.h; none: no
  // limit); the mesh is then what they had.
  Deadline deadline;
};

struct OptimizeResult {
  int inverted = 0;               // hexes with scaled Jacobian <= 0 after optimisation
  std::vector<int> inverted_hexes;
  double min_quality = 0, mean_quality = 0;          // after
  double initial_min_quality = 0, initial_mean_quality = 0;
  int initial_inverted = 0;
  int fixed_vertices = 0, curve_vertices = 0, surface_vertices = 0, free_vertices = 0;
  int singular_edges = 0, feature_edges = 0;
  int released_crease_vertices = 0;  // see release_smooth_creases
  // Input feature curves (snap_features.h): what was matched and what was not.
  int feature_corners_snapped = 0, feature_corners_missed = 0;
  int feature_chains_snapped = 0, feature_chains_missed = 0;
  int feature_chains_short = 0;  // shorter than 5 boundary edges: below the mesh's resolution, ignored
  int feature_curve_vertices = 0;
  double max_boundary_distance = 0;  // max distance of a boundary vertex to the surface, after
  // Hexes valid at their corners but not proven valid inside (trilinear det J;
  // corner scaled Jacobian below 0.8), after the last phase.
  int folded_inside = 0;
  // The global untangler, when inverted hexes were left after the local search.
  bool untangle_ran = false;
  int untangle_inverted_before = 0, untangle_inverted_after = 0;
  int untangle_steps = 0, untangle_vertices = 0;
  std::vector<UntangleRegion> untangle_regions;  // one per round
  double seconds_smoothing = 0, seconds_optimization = 0, seconds_untangle = 0;
  int rounds = 0;  // rounds of 1-3b run (the last one kept or undone); 0: the optimiser did not run
  // The phase config.deadline stopped ("smoothing", "optimisation",
  // "untangler"); empty: every phase ran to its end.
  std::string stopped_at_deadline;
};

// Moves mesh.V in place. `locked` (optional, per vertex) keeps vertices fixed.
// `features` (optional): sharp curves of the projector's surface; boundary
// vertices are snapped onto them first (snap_features.h) and then slide along
// them, corners stay. Preconditions: conforming hex mesh; projector on the
// surface the boundary should follow (nullptr: boundary vertices stay where
// they are; features are then ignored).
OptimizeResult optimize_hex_mesh(HexMesh& mesh, const SurfaceProjector* projector, const OptimizeConfig& config = {},
                                 const std::vector<char>* locked = nullptr, const FeatureCurves* features = nullptr);

}  // namespace hexsweep
