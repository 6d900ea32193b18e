#include "quality/base_complex_edges.h"

#include <algorithm>
#include <set>

namespace hexsweep {

std::vector<std::vector<int>> base_complex_edges(const BaseComplex& bc) {
  std::vector<std::vector<int>> out;
  std::set<std::vector<int>> seen;
  auto add = [&](std::vector<int> p) {
    // Canonical direction so an edge seen from two blocks compares equal.
    if (p.back() < p.front() || (p.back() == p.front() && p.size() > 2 && p[p.size() - 2] < p[1]))
      std::reverse(p.begin(), p.end());
    if (seen.insert(p).second) out.push_back(std::move(p));
  };
  for (const BaseComplexBlock& b : bc.blocks) {
    const int n[3] = {b.a, b.b, b.c};
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int cu = 0; cu < 2; ++cu)
        for (int cv = 0; cv < 2; ++cv) {
          std::vector<int> p;
          for (int t = 0; t <= n[axis]; ++t) {
            int ijk[3];
            ijk[axis] = t;
            ijk[u] = cu * n[u];
            ijk[v] = cv * n[v];
            p.push_back(b.vertex(ijk[0], ijk[1], ijk[2]));
          }
          add(std::move(p));
        }
    }
  }
  return out;
}

}  // namespace hexsweep
