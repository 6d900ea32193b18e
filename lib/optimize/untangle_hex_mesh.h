#pragma once
// Global untangling of a hex mesh: the foldover-free barrier method of
// Garanzha, Kaporin, Kudryavtseva, Protais, Ray and Sokolov ("Foldover-free
// maps in 50 lines of code", ACM TOG 40(4), 2021), applied to the 9 Jacobian
// frames of every hex (the 8 corner frames and the principal-axes frame, the
// frames Verdict's scaled Jacobian is the minimum of).
//
// Energy, over all frames J (frame edges divided by the hex's reference edge):
//   f_eps(J) = (1 - theta) tr(J^T J) / chi(det J, eps)^(2/3)
//            + theta (det^2 J + 1) / chi(det J, eps),
//   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// a smooth, everywhere finite regularisation of the shape (conformal) and
// volume distortion; as eps -> 0 it becomes a barrier against det J <= 0.
// eps follows the paper's continuation rule (shrinks as the energy settles,
// 1e-10 once every det is comfortably positive), and each step is an
// L-BFGS minimisation over all movable vertices (lbfgs.h).
// Boundary vertices slide: their unknowns are displacements in the tangent
// plane (surface) or along the tangent (curves) of their current position
// (vertex_motion.h), and they are put back onto the surface / curve after
// every step, which the next step repairs if it folds anything.
//
//   UntangleResult untangle_hex_mesh(mesh, vertex_hexes, motion, config)
//     mesh:         moved in place;
//     vertex_hexes: incident hexes per vertex (HexStructure::vertex_hexes);
//     motion:       how each vertex may move (fixed vertices never move).
//   Preconditions: conforming hex mesh in VTK node order, hexes meant to be
//   positively oriented. Stops when no hex is inverted (scaled Jacobian <= 0)
//   and the energy has settled. The region starts as 3 hex rings around the
//   inverted hexes; when it makes no progress for config.patience steps, a
//   ball twice as wide around the hexes still inverted (in the best state) is
//   added and the next round starts from the best state, at most
//   max_region_growths times and only while the last growth removed an
//   inversion. The mesh returned is the best state seen (fewest inverted,
//   then the highest minimum scaled Jacobian), never worse than the input.
#include <vector>

#include "mesh/deadline.h"
#include "mesh/meshes.h"
#include "optimize/vertex_motion.h"

namespace hexsweep {

struct UntangleConfig {
  int max_steps = 60;                // eps continuation steps (each an L-BFGS run)
  int iterations_per_step = 60;      // L-BFGS iterations per step
  double theta = 0.2;                // weight of the volume term (rest: shape term)
  bool interior_curves_free = true;  // interior singular-curve vertices move freely
  int settle_steps = 3;              // steps kept going after the last inversion is gone
  int patience = 6;                  // steps without fewer inversions before the region grows
  int max_region_growths = 3;        // balls of 3 hex rings, then 6, 12, 24 (while growing helps)
  Deadline deadline;                 // no step starts after it (the best state so far is returned)
};

struct UntangleRegion {
  int movable_vertices = 0;  // unknown vertices of this round's region
  int steps_after = 0;       // total steps when the round ended
  int best_inverted = 0;     // fewest inverted hexes seen by then
};

struct UntangleResult {
  int initial_inverted = 0, inverted = 0;  // hexes with scaled Jacobian <= 0, before / after
  double initial_min_quality = 0, min_quality = 0;
  int steps = 0, lbfgs_iterations = 0;
  int movable_vertices = 0, unknowns = 0;  // of the last (largest) region
  std::vector<UntangleRegion> regions;     // one per round, in order
  double seconds = 0;
  bool stopped_at_deadline = false;  // config.deadline came before it finished
};

UntangleResult untangle_hex_mesh(HexMesh& mesh, const std::vector<std::vector<int>>& vertex_hexes,
                                 const VertexMotion& motion, const UntangleConfig& config = {});

}  // namespace hexsweep
