#pragma once
// The sweep field: u harmonic in the volume (linear FEM on tets), u = 0 on the
// minimum set and u = 1 on the maximum set, natural (zero-flux) boundary
// elsewhere (paper §3.1).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "mesh/meshes.h"

namespace hexsweep {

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

// Solves the Dirichlet problem. Preconditions: min_vertices and max_vertices
// disjoint, non-empty, every connected component of the tet mesh touches both
// (resolve_constraints checks this). Vertices in no tet get u = 0.
// Throws InternalError if the factorisation fails.
SweepField solve_harmonic(const TetMesh& tet, const std::vector<int>& min_vertices,
                          const std::vector<int>& max_vertices,
                          SparseSolver solver = SparseSolver::cholmod_supernodal);

}  // namespace hexsweep
