#include "spline/block_topology.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <string>

#include "mesh/error.h"

namespace hexsweep {
namespace {

// Union-find with parity: parity[x] = orientation of x relative to its parent.
struct ParityUnionFind {
  std::vector<int> parent;
  std::vector<int> parity;
  explicit ParityUnionFind(int n) : parent(size_t(n)), parity(size_t(n), 0) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int x, int& par) {
    par = 0;
    int r = x;
    while (parent[size_t(r)] != r) {
      par ^= parity[size_t(r)];
      r = parent[size_t(r)];
    }
    return r;
  }
  // Records x = y XOR rel; returns false on a contradiction.
  bool unite(int x, int y, int rel) {
    int px, py;
    const int rx = find(x, px), ry = find(y, py);
    if (rx == ry) return (px ^ py) == rel;
    parent[size_t(rx)] = ry;
    parity[size_t(rx)] = px ^ py ^ rel;
    return true;
  }
};

std::array<int, 2> others(int d) {
  return d == 0 ? std::array<int, 2>{1, 2} : (d == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1});
}

int dims(const BaseComplexBlock& b, int d) { return d == 0 ? b.a : (d == 1 ? b.b : b.c); }

int grid_vertex(const BaseComplexBlock& b, const std::array<int, 3>& ijk) { return b.vertex(ijk[0], ijk[1], ijk[2]); }

std::vector<int> edge_vertices(const BaseComplexBlock& b, int e) {
  const int d = e / 4;
  const auto o = others(d);
  std::array<int, 3> ijk{0, 0, 0};
  ijk[size_t(o[0])] = (e & 1) ? dims(b, o[0]) : 0;
  ijk[size_t(o[1])] = (e & 2) ? dims(b, o[1]) : 0;
  std::vector<int> seq;
  for (int t = 0; t <= dims(b, d); ++t) {
    ijk[size_t(d)] = t;
    seq.push_back(grid_vertex(b, ijk));
  }
  return seq;
}

std::array<int, 3> face_index(const BaseComplexBlock& b, int side, int x, int y) {
  const int d = side / 2;
  const auto t = others(d);
  std::array<int, 3> ijk{0, 0, 0};
  ijk[size_t(d)] = side % 2 ? dims(b, d) : 0;
  ijk[size_t(t[0])] = x;
  ijk[size_t(t[1])] = y;
  return ijk;
}

}  // namespace

BlockTopology block_topology(const HexMesh& mesh, const BaseComplex& cx) {
  const int nb = int(cx.blocks.size());
  for (int b = 0; b < nb; ++b) {
    const auto& bl = cx.blocks[size_t(b)];
    if (bl.a < 1 || bl.b < 1 || bl.c < 1 ||
        bl.grid.size() != size_t((bl.a + 1) * (bl.b + 1) * (bl.c + 1)))
      throw TopologyError("base complex block " + std::to_string(b) + " has an incomplete vertex grid");
    for (int v : bl.grid)
      if (v < 0 || v >= mesh.V.rows())
        throw TopologyError("base complex block " + std::to_string(b) + " refers to a missing vertex");
  }
  BlockTopology topo;
  ParityUnionFind uf(3 * nb);
  std::vector<char> reversed(size_t(3 * nb), 0);

  // Shared block edges, keyed by their vertex sequence (canonical orientation).
  std::map<std::array<int, 3>, std::vector<std::array<int, 3>>> edges;
  for (int b = 0; b < nb; ++b)
    for (int e = 0; e < 12; ++e) {
      std::vector<int> seq = edge_vertices(cx.blocks[size_t(b)], e);
      std::vector<int> rev(seq.rbegin(), seq.rend());
      const bool forward = seq <= rev;
      const std::vector<int>& c = forward ? seq : rev;
      edges[{c.front(), c[1], c.back()}].push_back({b, e, forward ? 1 : 0});
    }
  for (auto& kv : edges) {
    auto& list = kv.second;
    const auto& f = list.front();
    const int nf = dims(cx.blocks[size_t(f[0])], f[1] / 4);
    for (size_t i = 1; i < list.size(); ++i) {
      const auto& g = list[i];
      if (dims(cx.blocks[size_t(g[0])], g[1] / 4) != nf)
        throw TopologyError("blocks " + std::to_string(f[0]) + " and " + std::to_string(g[0]) +
                            " share an edge with different cell counts (non-conforming base complex)");
      // A contradiction: the class comes back reversed around a loop (a
      // closed sweep whose layout returns turned, sweep/closed_sweep.h).
      if (!uf.unite(3 * f[0] + f[1] / 4, 3 * g[0] + g[1] / 4, f[2] ^ g[2])) reversed[size_t(3 * f[0] + f[1] / 4)] = 1;
    }
    if (list.size() > 1) {
      std::vector<std::array<int, 3>> shared;
      for (const auto& g : list) shared.push_back({g[0], g[1], (g[2] == f[2]) ? 1 : 0});
      topo.shared_edges.push_back(shared);
    }
  }

  // Classes: roots of the union-find, numbered in order of first appearance.
  std::map<int, int> class_of_root;
  topo.edge_class.resize(size_t(nb));
  topo.class_forward.resize(size_t(nb));
  for (int b = 0; b < nb; ++b)
    for (int d = 0; d < 3; ++d) {
      int par;
      const int r = uf.find(3 * b + d, par);
      auto it = class_of_root.find(r);
      if (it == class_of_root.end()) {
        it = class_of_root.emplace(r, int(class_of_root.size())).first;
        topo.class_cells.push_back(dims(cx.blocks[size_t(b)], d));
      }
      topo.edge_class[size_t(b)][size_t(d)] = it->second;
      topo.class_forward[size_t(b)][size_t(d)] = par == 0;
    }

  const int nc = int(topo.class_cells.size());
  topo.class_symmetric.assign(size_t(nc), 0);
  for (int b = 0; b < nb; ++b)
    for (int d = 0; d < 3; ++d)
      if (reversed[size_t(3 * b + d)]) topo.class_symmetric[size_t(topo.edge_class[size_t(b)][size_t(d)])] = 1;

  // Class parameters: cumulative chord length averaged over all grid lines.
  topo.class_params.assign(size_t(nc), {});
  std::vector<int> class_lines(size_t(nc), 0);
  for (int c = 0; c < nc; ++c) topo.class_params[size_t(c)].assign(size_t(topo.class_cells[size_t(c)] + 1), 0.0);
  for (int b = 0; b < nb; ++b) {
    const auto& bl = cx.blocks[size_t(b)];
    for (int d = 0; d < 3; ++d) {
      const int c = topo.edge_class[size_t(b)][size_t(d)];
      const bool fwd = topo.class_forward[size_t(b)][size_t(d)];
      const auto o = others(d);
      const int n = dims(bl, d);
      std::vector<double> acc(static_cast<size_t>(n + 1), 0.0), line(size_t(n + 1));
      int lines = 0;
      for (int y = 0; y <= dims(bl, o[1]); ++y)
        for (int x = 0; x <= dims(bl, o[0]); ++x) {
          std::array<int, 3> ijk{0, 0, 0};
          ijk[size_t(o[0])] = x;
          ijk[size_t(o[1])] = y;
          line[0] = 0;
          for (int t = 1; t <= n; ++t) {
            std::array<int, 3> prev = ijk;
            prev[size_t(d)] = t - 1;
            ijk[size_t(d)] = t;
            line[size_t(t)] = line[size_t(t - 1)] +
                              (mesh.V.row(grid_vertex(bl, ijk)) - mesh.V.row(grid_vertex(bl, prev))).norm();
          }
          if (!(line[size_t(n)] > 0)) continue;
          for (int t = 0; t <= n; ++t) acc[size_t(t)] += line[size_t(t)] / line[size_t(n)];
          ++lines;
        }
      if (lines == 0) throw TopologyError("block " + std::to_string(b) + " is degenerate (zero-length grid lines)");
      auto& cp = topo.class_params[size_t(c)];
      for (int t = 0; t <= n; ++t) {
        const double v = acc[size_t(t)] / lines;
        if (fwd)
          cp[size_t(t)] += v;
        else
          cp[size_t(n - t)] += 1.0 - v;
      }
      ++class_lines[size_t(c)];
    }
  }
  for (int c = 0; c < nc; ++c) {
    auto& cp = topo.class_params[size_t(c)];
    for (double& v : cp) v /= class_lines[size_t(c)];
    cp.front() = 0.0;
    cp.back() = 1.0;
    if (topo.class_symmetric[size_t(c)]) {
      // Used both ways round: parameters (and so knots) symmetric under t -> 1 - t.
      const std::vector<double> p = cp;
      const size_t n = p.size();
      for (size_t i = 0; i < n; ++i) cp[i] = 0.5 * (p[i] + 1.0 - p[n - 1 - i]);
      for (size_t i = 0; i < n / 2; ++i) cp[n - 1 - i] = 1.0 - cp[i];
    }
  }

  // Interfaces: block faces with the same corner vertices, verified on the full grid.
  std::map<std::array<int, 4>, std::vector<std::array<int, 2>>> faces;
  for (int b = 0; b < nb; ++b)
    for (int s = 0; s < 6; ++s) {
      const auto& bl = cx.blocks[size_t(b)];
      const auto t = others(s / 2);
      std::array<int, 4> key;
      int q = 0;
      for (int y : {0, dims(bl, t[1])})
        for (int x : {0, dims(bl, t[0])}) key[size_t(q++)] = grid_vertex(bl, face_index(bl, s, x, y));
      std::sort(key.begin(), key.end());
      faces[key].push_back({b, s});
    }
  for (auto& kv : faces) {
    const auto& list = kv.second;
    if (list.size() == 1) {
      topo.boundary.push_back({list[0][0], list[0][1]});
      continue;
    }
    if (list.size() > 2) throw TopologyError("more than two blocks share one block face (non-manifold base complex)");
    const int A = list[0][0], sa = list[0][1], B = list[1][0], sb = list[1][1];
    const auto& ba = cx.blocks[size_t(A)];
    const auto& bb = cx.blocks[size_t(B)];
    const auto ta = others(sa / 2), tb = others(sb / 2);
    // Where A's face corners sit in B's face (x, y in {0, max}).
    auto locate = [&](int vid, int& x, int& y) {
      for (int yy : {0, dims(bb, tb[1])})
        for (int xx : {0, dims(bb, tb[0])})
          if (grid_vertex(bb, face_index(bb, sb, xx, yy)) == vid) {
            x = xx;
            y = yy;
            return;
          }
      throw InternalError("block face corner lookup");
    };
    int x0, y0, x1, y1, x2, y2;
    locate(grid_vertex(ba, face_index(ba, sa, 0, 0)), x0, y0);
    locate(grid_vertex(ba, face_index(ba, sa, dims(ba, ta[0]), 0)), x1, y1);
    locate(grid_vertex(ba, face_index(ba, sa, 0, dims(ba, ta[1]))), x2, y2);
    PatchInterface pi;
    pi.patch_a = A;
    pi.side_a = sa;
    pi.patch_b = B;
    pi.side_b = sb;
    pi.direction_map[size_t(sa / 2)] = sb / 2;
    pi.direction_same[size_t(sa / 2)] = side_is_max(sa) != side_is_max(sb);
    if (x1 != x0) {
      pi.direction_map[size_t(ta[0])] = tb[0];
      pi.direction_same[size_t(ta[0])] = x1 > x0;
      pi.direction_map[size_t(ta[1])] = tb[1];
      pi.direction_same[size_t(ta[1])] = y2 > y0;
    } else {
      pi.direction_map[size_t(ta[0])] = tb[1];
      pi.direction_same[size_t(ta[0])] = y1 > y0;
      pi.direction_map[size_t(ta[1])] = tb[0];
      pi.direction_same[size_t(ta[1])] = x2 > x0;
    }
    // Verify every face vertex.
    bool ok = true;
    for (int y = 0; y <= dims(ba, ta[1]) && ok; ++y)
      for (int x = 0; x <= dims(ba, ta[0]) && ok; ++x) {
        const auto ia = face_index(ba, sa, x, y);
        std::array<int, 3> ib{0, 0, 0};
        ib[size_t(sb / 2)] = side_is_max(sb) ? dims(bb, sb / 2) : 0;
        for (int d : {ta[0], ta[1]}) {
          const int db = pi.direction_map[size_t(d)];
          const int nbd = dims(bb, db);
          const int v = ia[size_t(d)];
          if (dims(ba, d) != nbd) {
            ok = false;
            break;
          }
          ib[size_t(db)] = pi.direction_same[size_t(d)] ? v : nbd - v;
        }
        if (ok && grid_vertex(ba, ia) != grid_vertex(bb, ib)) ok = false;
      }
    if (!ok)
      throw TopologyError("blocks " + std::to_string(A) + " and " + std::to_string(B) +
                          " share face corners but not the face grid (non-conforming base complex)");
    topo.interfaces.push_back(pi);
  }

  // Shared block corners.
  std::map<int, std::vector<std::array<int, 2>>> corners;
  for (int b = 0; b < nb; ++b)
    for (int c = 0; c < 8; ++c) {
      const auto& bl = cx.blocks[size_t(b)];
      corners[bl.vertex((c & 1) ? bl.a : 0, (c & 2) ? bl.b : 0, (c & 4) ? bl.c : 0)].push_back({b, c});
    }
  for (auto& kv : corners)
    if (kv.second.size() > 1) topo.shared_corners.push_back(kv.second);
  return topo;
}

std::vector<double> block_params(const BlockTopology& topo, int block, int d) {
  const int c = topo.edge_class[size_t(block)][size_t(d)];
  std::vector<double> p = topo.class_params[size_t(c)];
  if (!topo.class_forward[size_t(block)][size_t(d)]) {
    std::reverse(p.begin(), p.end());
    for (double& v : p) v = 1.0 - v;
  }
  return p;
}

}  // namespace hexsweep
