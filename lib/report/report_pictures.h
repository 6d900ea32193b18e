#pragma once
// The geometry report.html draws: the hex mesh boundary coloured by block and
// the base complex edges. Kept as plain arrays so the report module does not
// depend on the stages that produce them.
#include <array>
#include <string>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

struct ReportPictures {
  // Boundary quads of the hex mesh, outward oriented (right-hand rule), and
  // the block id of the hex each quad belongs to (any ints; -1 = unknown).
  Eigen::MatrixX3d V;
  Eigen::MatrixX4i quads;
  Eigen::VectorXi quad_block;
  // Optional value per quad (empty: none), e.g. the scaled Jacobian of the hex
  // a quad belongs to; the 3D view colours by it. `value_name` says what it is.
  Eigen::VectorXd quad_value;
  std::string value_name;
  // What a block id is called on the page: "block" (hex meshes) or "patch" (spline files).
  std::string block_label = "block";
  // Base complex edges (block boundaries) and singular edges as polylines,
  // each a k x 3 matrix of points (k >= 2).
  std::vector<Eigen::MatrixX3d> block_edges;
  std::vector<Eigen::MatrixX3d> singular_edges;

  bool empty() const { return quads.rows() == 0 && block_edges.empty() && singular_edges.empty(); }
};

// Builds the pictures of a hex mesh from its block labelling.
// Inputs:
//   mesh            hex mesh (VTK node order, valid hexes)
//   hex_block       block id per hex (size mesh.H.rows()), e.g. BaseComplex::hex_block;
//                   empty: every hex in block 0
//   singular_edges  vertex pairs of the singular mesh edges (BaseComplex::singular_edges)
//   hex_value       optional value per hex (size mesh.H.rows() or empty), e.g. the
//                   scaled Jacobian; copied to quad_value of the boundary quads
// Output: boundary quads (faces used by exactly one hex, oriented out of that
// hex) with their block; block_edges = mesh edges where >= 3 blocks meet, or
// boundary edges between quads of different blocks, chained into polylines;
// singular edges chained into polylines. V is mesh.V (unused vertices included).
ReportPictures report_pictures_from_hex(const HexMesh& mesh, const Eigen::VectorXi& hex_block,
                                        const std::vector<std::array<int, 2>>& singular_edges,
                                        const Eigen::VectorXd& hex_value = Eigen::VectorXd(),
                                        const std::string& value_name = "hex scaled Jacobian");

// Chains edges (vertex pairs into V) into maximal polylines: a chain ends at
// vertices whose degree is not 2; closed loops are returned closed (first
// point repeated at the end). Duplicate edges are ignored.
std::vector<Eigen::MatrixX3d> chain_edges(const Eigen::MatrixX3d& V,
                                          const std::vector<std::array<int, 2>>& edges);

}  // namespace hexsweep
