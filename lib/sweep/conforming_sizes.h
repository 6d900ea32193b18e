#pragma once
// Conforming integer layout sizes across the bifurcations of one sweep
// (paper §6: "we use the same number of samples along the six red segments";
// issue 13: one small integer problem over the whole sweep graph).
//
// Every branch b has a layout of n_u(b) x n_v(b) inner cells and one ring
// depth n_ring shared by the whole sweep. A bifurcation splits one layout W
// (possibly renumbered by a quarter turn: then its n_u, n_v swap roles) along
// columns into parts P_1..P_n, so
//     U(W) = U(P_1) + ... + U(P_n) + e   and   V(W) = V(P_1) = ... = V(P_n),
// U, V being n_u, n_v in the numbering the junction uses and e the columns of
// W that no part continues (the bridges of the valence-5 variant). Given real-valued
// targets (the cells a branch would get on its own), solve_conforming_sizes
// returns positive integers meeting every such constraint that minimise
//     sum_b weight_b ((n_u - t_u)^2 + (n_v - t_v)^2):
// equalities merge variables, the sums are eliminated (a pivot of +-1 keeps
// the dependent sizes integer), the free sizes start from the rounded
// least-squares solution and a +-1 descent finishes.
#include <array>
#include <vector>

namespace hexsweep {

struct SizeTarget {
  double u = 1, v = 1;  // cells along sides 0/2 and 1/3
  double weight = 1;
};

struct SizeJunction {
  int whole = -1;               // branch whose layout is split (or merged into)
  bool whole_turned = false;    // its numbering is turned a quarter at the junction
  std::vector<int> parts;       // in order along the whole's u direction
  std::vector<char> part_turned;  // per part
  int extra_u = 0;                // W columns between the parts (bridges), >= 0
};

// Result: per branch {n_u, n_v} in the branch's own numbering. Throws
// TopologyError when the constraints admit no positive solution (a branch
// asked to be both the sum and a part of itself) or need a non-unit pivot.
std::vector<std::array<int, 2>> solve_conforming_sizes(const std::vector<SizeTarget>& targets,
                                                       const std::vector<SizeJunction>& junctions);

}  // namespace hexsweep
