#pragma once
// Disjoint sets over 0..n-1 with path halving: connected components of
// meshes (validate), of the volume between two slices (sweep_branches) and
// classes of equal sizes (conforming_sizes).
#include <cstddef>
#include <numeric>
#include <vector>

namespace hexsweep {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    return x;
  }
  // Joins the sets of a and b (b's root becomes the root).
  void unite(int a, int b) { parent[std::size_t(find(a))] = find(b); }
  // Makes x a singleton again; only valid when nothing else points to x
  // (the caller resets every member of a set together).
  void reset(int x) { parent[std::size_t(x)] = x; }
};

}  // namespace hexsweep
