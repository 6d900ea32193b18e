#pragma once
// Critical points of the piecewise-linear sweep field on the tet mesh.
//
// Order: vertex a is below b iff (u_a, a) < (u_b, b) lexicographically
// (simulation of simplicity: ties in u are broken by vertex index), so every
// vertex has a well-defined type.
//
// Interior vertex: its link (the triangles opposite it in its tets) is a
// sphere; L = number of connected components of the lower link, U = of the
// upper link. Boundary vertex: its link is a disk. We count components as in
// the DOUBLE of the volume (the volume glued to its mirror image along the
// boundary, the standard trick that turns boundary points into interior ones):
// a component touching the link's boundary circle counts once, one that does
// not counts twice (it and its mirror image).
//   L = 0: minimum, U = 0: maximum, L = U = 1: regular,
//   U > 1: split saddle of multiplicity U - 1 (as u increases, one level-set
//          component becomes U), L > 1: merge saddle of multiplicity L - 1.
// A vertex may be both a split and a merge (a degenerate saddle).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mesh/meshes.h"

namespace hexsweep {

enum class CriticalType { regular, minimum, maximum, saddle, constrained };

struct CriticalPoint {
  int vertex = -1;
  CriticalType type = CriticalType::regular;
  double value = 0;
  Vec3 position = Vec3::Zero();
  bool on_boundary = false;
  int lower_components = 0, upper_components = 0;  // L and U above (doubled counts on the boundary)
  int split_multiplicity = 0;  // U - 1 when U > 1
  int merge_multiplicity = 0;  // L - 1 when L > 1
};

struct CriticalPoints {
  std::vector<CriticalType> type;  // per tet vertex; constrained = Dirichlet vertex
  std::vector<CriticalPoint> saddles;               // sorted by (value, vertex)
  std::vector<CriticalPoint> unintended_extrema;    // extrema outside the constraints
  int splits() const;  // sum of split multiplicities
  int merges() const;  // sum of merge multiplicities
};

// Classifies every tet vertex. `constrained[v]` marks Dirichlet vertices (their
// type is `constrained`; they are not reported). Vertices in no tet are regular.
CriticalPoints classify_critical_points(const TetMesh& tet, const Eigen::VectorXd& u,
                                        const std::vector<char>& constrained);

const char* critical_type_name(CriticalType t);

// What a saddle does to the level sets going up: "split", "merge" or
// "split+merge" (both multiplicities positive).
const char* saddle_kind(const CriticalPoint& saddle);

// Discrete fields often show a split saddle and a merge saddle a few vertices
// apart with nearly equal u (a cancelling pair: no topology change of the
// slices between levels). Groups saddles that are within `radius` in space
// and `du` in value (transitively) and sums their multiplicities:
// net = splits - merges; net 0 groups are cancelled noise.
struct SaddleGroup {
  std::vector<int> members;  // indices into CriticalPoints::saddles, by value
  int net_splits = 0;        // max(0, net)
  int net_merges = 0;        // max(0, -net)
  double value = 0;          // of the representative member
  Vec3 position = Vec3::Zero();
};
std::vector<SaddleGroup> group_saddles(const CriticalPoints& critical, double radius, double du);

}  // namespace hexsweep
