#pragma once
// The sweep field: u harmonic in the volume (linear FEM on tets), u = 0 on the
// minimum set and u = 1 on the maximum set, natural (zero-flux) boundary
// elsewhere (paper §3.1).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "mesh/meshes.h"

namespace hexsweep {

// CHOLMOD is the default. Measured by bench/bench_field_slices on the bunny
// (shared 2-core machine under load, so times are noisy): at the default tet
// size (22k vertices) both take about 1.2-1.3 s; at tet size 0.018 (50k
// vertices) CHOLMOD supernodal 14.7 s vs SimplicialLDLT 54 s. The gap grows
// with size, so CHOLMOD.
// Negative cotangent weights: about 27% of the edges of TetGen's meshes
// (bunny, twisted U-tube) have K_ij > 0, yet the maximum principle held to
// 0 and no unintended extremum was found on any test or example mesh, so no
// fix (mesh improvement or a monotone discretisation) was needed so far;
// critical_points.h reports it if it ever happens.
enum class SparseSolver { cholmod_supernodal, eigen_ldlt };

struct SweepField {
  Eigen::VectorXd u;  // per tet vertex, in [0, 1] up to max_principle_violation
  double residual = 0;                 // |K_ff u_f - b| / |b| of the Dirichlet system
  double max_principle_violation = 0;  // max(0, -min u, max u - 1)
  std::string solver;                  // "cholmod-supernodal-llt" or "eigen-simplicial-ldlt"
  // Stiffness diagnostics: off-diagonal entries K_ij > 0 are negative cotangent
  // weights (obtuse dihedral angles). They can break the discrete maximum
  // principle; critical_points.h reports any extremum they cause.
  int negative_weights = 0;  // count of assembled edges with K_ij > 0
  int edges = 0;             // count of assembled edges
  double assembly_seconds = 0, solve_seconds = 0;
};

// Cotangent (P1 FEM) stiffness matrix of the tet mesh: K_ij = sum over tets
// containing i and j of vol * grad(phi_i) . grad(phi_j). Symmetric, rows sum to 0.
Eigen::SparseMatrix<double> tet_stiffness(const TetMesh& tet);

// Solves the Dirichlet problem (with `cache`: reusing what it holds, see
// HarmonicCache). Preconditions: min_vertices and max_vertices
// disjoint, non-empty, every connected component of the tet mesh touches both
// (resolve_constraints checks this). Vertices in no tet get u = 0.
// Throws InternalError if the factorisation fails.
// What solve_harmonic can reuse across solves on one tet mesh (the automatic
// search's candidates): the stiffness matrix, and the factorisation of the
// last Dirichlet system. Only the constrained vertex set (min and max
// together) decides the system matrix; the values (which of them are 0, which
// 1) only change the right-hand side. So the extremity designs (min on one
// extremity, max on the others: the same set each time) need one Cholesky
// factorisation between them. A reused solve gives bit for bit the field a
// fresh one gives (same matrix, same factor, same right-hand side).
// Not thread-safe; one per tet mesh (it keeps a reference to nothing, but the
// caller must not pass another mesh).
struct HarmonicCache {
  HarmonicCache();
  ~HarmonicCache();
  HarmonicCache(const HarmonicCache&) = delete;
  HarmonicCache& operator=(const HarmonicCache&) = delete;
  int factorisations = 0;  // how many solves factorised
  int reused = 0;          // how many solves reused the previous factorisation
  struct Impl;
  std::unique_ptr<Impl> impl;
};

SweepField solve_harmonic(const TetMesh& tet, const std::vector<int>& min_vertices,
                          const std::vector<int>& max_vertices,
                          SparseSolver solver = SparseSolver::cholmod_supernodal, HarmonicCache* cache = nullptr);

}  // namespace hexsweep
