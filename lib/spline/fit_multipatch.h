#pragma once
// Fitting one trivariate B-spline patch per base-complex block (paper §7.3) with
// exact C0 interfaces and conforming knot vectors, then certifying every patch.
//
// Inputs: a conforming hex mesh, its base complex (blocks = structured vertex
// grids), and optionally the input surface (for the surface-deviation measure).
// Method:
//  * block_topology(): edge classes -> one degree, span count and knot vector per
//    class (reversed where a block runs against the class); data parameters are
//    the class-averaged cumulative chord lengths, so samples on a shared face get
//    identical parameters from both sides.
//  * One global sparse least-squares system: control points on shared faces,
//    edges and corners are single unknowns (identified through the mesh vertex
//    ids), so interfaces match exactly. Energy per patch:
//      sum_samples w_s |x(u_s) - X_s|^2 + fairness * (samples/controls) * sum |h^2 d2P/dg^2|^2
//    with w_s = 1 + (boundary_weight - 1) * (outer faces containing the sample) and
//    second divided differences of the control net over the Greville abscissae
//    (zero for linear maps, so the fit keeps linear precision). Every term is a
//    Kronecker product of 1D matrices (the samples are a tensor grid), which
//    makes assembly cheap: the matrix is gathered row by row from the
//    patches' stencils straight into compressed rows (fit_system.h, no
//    triplet lists); SimplicialLDLT up to direct_solver_limit unknowns,
//    Jacobi-preconditioned CG above, and SimplicialLDLT after all when CG has
//    not converged in cg_iterations_before_direct iterations (up to
//    direct_fallback_limit unknowns).
//  * certify_jacobian() per patch; patches that are not certified get remedies in
//    order: fairness x10, x100, fewer spans, lower degree, and last the
//    trilinear patch that interpolates the block's hex vertices (degree 1, knots
//    at the grid parameters). `quality[p].remedy` records what was done; an
//    uncertified patch keeps its "negative"/"undecided" status.
#include <array>
#include <string>
#include <vector>

#include "mesh/deadline.h"
#include "quality/base_complex.h"
#include "spline/certify_jacobian.h"
#include "spline/multipatch.h"

namespace hexsweep {

struct FitConfig {
  int degree = 3;                // per direction (lowered where a class has fewer cells)
  int spans = 0;                 // spans per edge class; 0: cells / cells_per_span
  double cells_per_span = 2.0;   // target ratio of hex cells per knot span
  double fairness = 1e-3;        // weight of the control-net second differences
  double boundary_weight = 10.0; // weight of samples on outer block faces
  bool remedies = true;          // try remedies for uncertified patches
  // Remedy rounds (one global refit each). A remedy changes shared edge
  // classes, so it can undo a neighbour's certificate; that neighbour then
  // resumes its own remedies in the next round. Five levels per patch, so
  // three times that bounds the chains seen so far; rounds stop as soon as
  // every patch is certified or trilinear.
  int max_remedy_rounds = 15;
  // The fit's time limit (mesh/deadline.h): no remedy round starts after it,
  // nor one the time left is shorter than the round before took; the round
  // running then is the last (its certificates are complete). The solve
  // stops at it too: CG checks it every iteration, and the factorisation
  // starts only when its predicted time (multiply-adds / factorization_rate)
  // fits. A first round stopped so makes every patch trilinear (no solve;
  // FitReport::solve_stopped_at_deadline); a remedy round stopped so keeps
  // the round before.
  Deadline deadline;
  // Multiply-adds per second assumed for that prediction; SimplicialLDLT is
  // serial and ran at 2.5-2.9e9 here (CGAL's camel: 1.7e10 in 5.9-6.8 s), so
  // this errs on the side of not starting it.
  double factorization_rate = 1.5e9;
  int deviation_samples = 4;     // samples per element edge on outer faces (deviation)
  // CG converges in 20-160 iterations on well-shaped blocks (femur: 82,620
  // unknowns, 23). Degenerate blocks make the system ill-conditioned: CGAL's
  // camel (60k unknowns, 96 patches) ran into the 4000-iteration cap in 26 s
  // unconverged, where SimplicialLDLT solves it in 5.6 s.
  int cg_iterations_before_direct = 500;
  int direct_fallback_limit = 120000;  // the factorisation's fill-in grows fast with size
  int direct_solver_limit = 4000;  // up to this many unknowns SimplicialLDLT, above: CG + Jacobi
  CertifyConfig certify;
};

struct FitPatchReport {
  std::array<int, 3> degree{{0, 0, 0}}, spans{{0, 0, 0}}, controls{{0, 0, 0}};
  std::array<int, 3> edge_class{{0, 0, 0}};
  std::string status, remedy;
};

struct FitReport {
  int blocks = 0, edge_classes = 0, interfaces = 0, boundary_faces = 0;
  int unknowns = 0;  // shared control points (each a 3D position)
  int fixed = 0;     // control points fixed by the trilinear remedy
  int samples = 0;
  int remedy_rounds = 0;
  bool stopped_at_deadline = false;  // uncertified patches were left because config.deadline came
  bool solve_stopped_at_deadline = false;  // no least-squares fit ended by it: every patch is trilinear
  double diagonal = 0;             // bounding-box diagonal of the hex mesh
  double interface_gap = 0;        // max distance between the two sides of interfaces (absolute)
  double deviation_max_rel = -1;   // two-sided surface deviation / surface bbox diagonal (-1: no surface)
  double deviation_rms_rel = -1;
  double min_det_bound = 0, scaled_jacobian_min = 0, scaled_jacobian_mean = 0;
  int certified = 0, negative = 0, undecided = 0;
  double seconds_fit = 0, seconds_certify = 0, seconds_measure = 0;
  double seconds_solve = 0;    // part of seconds_fit spent in the sparse solver
  int solver_iterations = 0;   // CG iterations (0: direct solver)
  bool solver_fallback = false;  // CG did not converge and SimplicialLDLT solved the system
  std::vector<FitPatchReport> patches;
};

// Preconditions: mesh and complex consistent (block grids index mesh.V);
// config.degree >= 1, config.fairness >= 0, config.boundary_weight >= 1.
// Throws ConfigError for bad settings, TopologyError for non-conforming blocks.
// Result: one patch per block (patch p = block p), interfaces, boundary, and
// quality filled by certify_multipatch() (surface deviation only when `surface`).
Multipatch fit_multipatch(const HexMesh& mesh, const BaseComplex& complex, const FitConfig& config,
                          const SurfaceMesh* surface = nullptr, FitReport* report = nullptr);

}  // namespace hexsweep
