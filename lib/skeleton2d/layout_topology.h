#pragma once
// The five-patch quad layout of a disk slice (paper §4.3, §6) as pure
// connectivity: the inner quad Q (n_u x n_v cells) and a ring of depth n_ring
// around it, split by the four corners into four ring patches. Every slice of a
// sweep with the same resolution shares this numbering, so hexes are formed by
// joining quad k of one slice to quad k of the next.
//
// Numbering. Inner grid vertex (i, j), 0 <= i <= n_u, 0 <= j <= n_v, has id
// i + (n_u + 1) * j. The perimeter of the inner grid is the loop of length
// L = 2 (n_u + n_v) starting at (0,0), running along j = 0 to (n_u, 0), up to
// (n_u, n_v), back to (0, n_v) and down to (0, 0): counter-clockwise when i is x
// and j is y. Ring r = 1..n_ring has L vertices, vertex k of ring r has id
// (n_u + 1)(n_v + 1) + (r - 1) L + k and lies "outside" perimeter vertex k; ring
// n_ring is the slice boundary. Boundary corner p_c is ring-n_ring vertex k_c and
// inner corner q_c is perimeter vertex k_c, with k_0 = 0, k_1 = n_u,
// k_2 = n_u + n_v, k_3 = 2 n_u + n_v.
//
// Patches: 0 is Q; ring patch c + 1 (c = 0..3) lies between corners c and c + 1.
// All quads are counter-clockwise in the (i, j) plane.
#include <array>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

struct LayoutResolution {
  int n_u = 4;     // cells of Q along i (and of ring patches 1 and 3 along the boundary)
  int n_v = 4;     // cells of Q along j (and of ring patches 2 and 4)
  int n_ring = 2;  // cells across the ring
  bool operator==(const LayoutResolution& o) const {
    return n_u == o.n_u && n_v == o.n_v && n_ring == o.n_ring;
  }
};

struct LayoutTopology {
  LayoutResolution resolution;
  int vertex_count = 0;
  Eigen::MatrixX4i quads;            // counter-clockwise
  Eigen::VectorXi quad_patch;        // 0..4 per quad
  Eigen::MatrixX3i vertex_label;     // (patch, i, j) per vertex: patch 0 uses grid (i, j);
                                     // ring vertices use patch c+1, i along the boundary
                                     // from corner c, j = ring index r
  std::vector<int> perimeter;        // inner-grid perimeter loop (L ids)
  std::vector<int> boundary_loop;    // outer boundary loop (L ids), counter-clockwise
  std::array<int, 4> corner_offset;  // k_c
  std::array<int, 4> boundary_corner;  // vertex ids of p_c
  std::array<int, 4> inner_corner;     // vertex ids of q_c
  int inner_id(int i, int j) const { return i + (resolution.n_u + 1) * j; }
  int ring_id(int r, int k) const;   // r = 0 gives the perimeter vertex k
  int loop_length() const { return 2 * (resolution.n_u + resolution.n_v); }
};

// Precondition: n_u, n_v, n_ring >= 1.
LayoutTopology layout_topology(const LayoutResolution& resolution);

}  // namespace hexsweep
