#include "quality/hex_faces.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "mesh/error.h"

namespace hexsweep {

namespace {
constexpr int face_edge_table[6][4] = {{3, 2, 1, 0}, {4, 5, 6, 7},  {0, 9, 4, 8},
                                       {1, 10, 5, 9}, {2, 11, 6, 10}, {3, 8, 7, 11}};


// True if quads a and b are the same 4-cycle, in either direction.
bool same_cycle(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  for (int s = 0; s < 4; ++s) {
    bool fwd = true, bwd = true;
    for (int k = 0; k < 4; ++k) {
      fwd = fwd && a[size_t(k)] == b[size_t((s + k) % 4)];
      bwd = bwd && a[size_t(k)] == b[size_t((s - k + 4) % 4)];
    }
    if (fwd || bwd) return true;
  }
  return false;
}
}  // namespace

const int (&hex_face_edges())[6][4] { return face_edge_table; }

HexFaces hex_faces(const HexMesh& mesh) {
  const RowMatrixX8i H = mesh.H;  // a hex's 8 ids in one cache line
  const int nh = int(mesh.H.rows()), nv = int(mesh.V.rows());
  for (int h = 0; h < nh; ++h) {
    std::array<int, 8> ids;
    for (int k = 0; k < 8; ++k) {
      ids[size_t(k)] = H(h, k);
      if (ids[size_t(k)] < 0 || ids[size_t(k)] >= nv)
        throw InputError("mesh", "hex " + std::to_string(h) + " refers to vertex " +
                                     std::to_string(ids[size_t(k)]) + " of " + std::to_string(nv));
    }
    std::sort(ids.begin(), ids.end());
    if (std::adjacent_find(ids.begin(), ids.end()) != ids.end())
      throw InputError("mesh", "hex " + std::to_string(h) + " has a repeated vertex " +
                                   std::to_string(*std::adjacent_find(ids.begin(), ids.end())));
  }
  HexFaces out;

  // Hexes around each vertex (CSR). Everything below looks only at the few
  // hexes around a vertex, so memory stays a small multiple of the mesh.
  std::vector<int> vh_off(size_t(nv) + 1, 0), vh(size_t(nh) * 8);
  for (int h = 0; h < nh; ++h)
    for (int k = 0; k < 8; ++k) ++vh_off[size_t(H(h, k)) + 1];
  for (int v = 0; v < nv; ++v) vh_off[size_t(v) + 1] += vh_off[size_t(v)];
  {
    std::vector<int> fill(vh_off.begin(), vh_off.end() - 1);
    for (int h = 0; h < nh; ++h)
      for (int k = 0; k < 8; ++k) vh[size_t(fill[size_t(H(h, k))]++)] = h;
  }
  auto local_node = [&](int h, int v) {
    for (int k = 0; k < 8; ++k)
      if (H(h, k) == v) return k;
    return -1;
  };
  auto local_quad = [&](int h, int lf) {
    std::array<int, 4> q;
    for (int k = 0; k < 4; ++k) q[size_t(k)] = H(h, hex_topology::faces[lf][k]);
    return q;
  };

  // Faces: the hex across each local face, found among the hexes around the
  // face's least shared vertex. A face belongs to the lower-numbered hex.
  std::vector<std::array<int, 6>> across(static_cast<size_t>(nh));    // hex * 8 + local face, or -1
  std::vector<std::string> problem(static_cast<size_t>(nh));
  tbb::parallel_for(0, nh, [&](int h) {
    for (int lf = 0; lf < 6; ++lf) {
      const auto q = local_quad(h, lf);
      int pivot = q[0];
      for (int v : q)
        if (vh_off[size_t(v) + 1] - vh_off[size_t(v)] < vh_off[size_t(pivot) + 1] - vh_off[size_t(pivot)]) pivot = v;
      int found = -1, count = 0;
      for (int s = vh_off[size_t(pivot)]; s < vh_off[size_t(pivot) + 1]; ++s) {
        const int h2 = vh[size_t(s)];
        if (h2 == h) continue;
        bool all = true;
        for (int v : q) all = all && local_node(h2, v) >= 0;
        if (!all) continue;
        ++count;
        for (int lf2 = 0; lf2 < 6; ++lf2) {
          const auto q2 = local_quad(h2, lf2);
          bool same = true;
          for (int v : q2) same = same && std::find(q.begin(), q.end(), v) != q.end();
          if (!same) continue;
          if (!same_cycle(q, q2))
            problem[size_t(h)] = "non-conforming: hexes " + std::to_string(h) + " and " + std::to_string(h2) +
                                 " share four vertices that are not the same quad";
          found = h2 * 8 + lf2;
        }
        if (found < 0)
          problem[size_t(h)] = "non-conforming: hexes " + std::to_string(h) + " and " + std::to_string(h2) +
                               " share four vertices that are not a face of both";
      }
      if (count > 1)
        problem[size_t(h)] = "non-conforming: face (" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " +
                             std::to_string(q[2]) + ", " + std::to_string(q[3]) + ") is shared by " +
                             std::to_string(count + 1) + " hexes";
      across[size_t(h)][size_t(lf)] = found;
    }
  });
  for (int h = 0; h < nh; ++h)
    if (!problem[size_t(h)].empty()) throw InputError("mesh", problem[size_t(h)]);
  problem.clear();
  problem.shrink_to_fit();
  std::vector<int> face_start(size_t(nh) + 1, 0);
  for (int h = 0; h < nh; ++h)
    for (int lf = 0; lf < 6; ++lf) {
      const int a = across[size_t(h)][size_t(lf)];
      face_start[size_t(h) + 1] += (a < 0 || h < a / 8);
    }
  for (int h = 0; h < nh; ++h) face_start[size_t(h) + 1] += face_start[size_t(h)];
  const int nf = face_start[size_t(nh)];
  out.faces.resize(nf, 4);
  out.face_hex.setConstant(nf, 2, -1);
  out.face_local.setConstant(nf, 2, -1);
  out.hex_face.resize(nh, 6);
  tbb::parallel_for(0, nh, [&](int h) {
    int f = face_start[size_t(h)];
    for (int lf = 0; lf < 6; ++lf) {
      const int a = across[size_t(h)][size_t(lf)];
      if (!(a < 0 || h < a / 8)) continue;
      const auto q = local_quad(h, lf);
      for (int k = 0; k < 4; ++k) out.faces(f, k) = q[size_t(k)];
      out.face_hex(f, 0) = h;
      out.face_local(f, 0) = lf;
      out.hex_face(h, lf) = f;
      if (a >= 0) {
        out.face_hex(f, 1) = a / 8;
        out.face_local(f, 1) = a % 8;
        out.hex_face(a / 8, a % 8) = f;
      }
      ++f;
    }
  });
  across.clear();
  across.shrink_to_fit();

  // Edges: per vertex a, the hex edges (a, b) with b > a; each hex contributes
  // an edge once, so the multiplicity of b is the edge's valence.
  std::vector<int> edge_start(size_t(nv) + 1, 0);
  auto gather = [&](int a, std::vector<int>& bs) {
    bs.clear();
    for (int s = vh_off[size_t(a)]; s < vh_off[size_t(a) + 1]; ++s) {
      const int h = vh[size_t(s)];
      for (int le = 0; le < 12; ++le) {
        const int x = H(h, hex_topology::edges[le][0]), y = H(h, hex_topology::edges[le][1]);
        if (x == a && y > a) bs.push_back(y);
        if (y == a && x > a) bs.push_back(x);
      }
    }
    std::sort(bs.begin(), bs.end());
  };
  tbb::parallel_for(0, nv, [&](int a) {
    thread_local std::vector<int> bs;
    gather(a, bs);
    edge_start[size_t(a) + 1] = int(std::unique(bs.begin(), bs.end()) - bs.begin());
  });
  for (int v = 0; v < nv; ++v) edge_start[size_t(v) + 1] += edge_start[size_t(v)];
  const int ne = edge_start[size_t(nv)];
  out.edges.resize(ne, 2);
  out.edge_valence.setZero(ne);
  tbb::parallel_for(0, nv, [&](int a) {
    thread_local std::vector<int> bs;
    gather(a, bs);
    int e = edge_start[size_t(a)] - 1;
    for (size_t i = 0; i < bs.size(); ++i) {
      if (i == 0 || bs[i] != bs[i - 1]) {
        ++e;
        out.edges(e, 0) = a;
        out.edges(e, 1) = bs[i];
      }
      ++out.edge_valence[e];
    }
  });
  out.hex_edge.resize(nh, 12);
  tbb::parallel_for(0, nh, [&](int h) {
    for (int le = 0; le < 12; ++le) {
      int a = H(h, hex_topology::edges[le][0]), b = H(h, hex_topology::edges[le][1]);
      if (a > b) std::swap(a, b);
      int e = edge_start[size_t(a)];
      while (out.edges(e, 1) != b) ++e;
      out.hex_edge(h, le) = e;
    }
  });

  // Faces around edges (CSR) and boundary flags.
  out.edge_face_offset.assign(size_t(ne) + 1, 0);
  out.edge_boundary.setZero(ne);
  out.vertex_boundary.setZero(nv);
  std::vector<std::array<int, 4>> face_edge(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const int h = out.face_hex(f, 0), lf = out.face_local(f, 0);
    for (int k = 0; k < 4; ++k) {
      const int e = out.hex_edge(h, face_edge_table[lf][k]);
      face_edge[size_t(f)][size_t(k)] = e;
      ++out.edge_face_offset[size_t(e) + 1];
      if (out.is_boundary_face(f)) {
        out.edge_boundary[e] = 1;
        out.vertex_boundary[out.faces(f, k)] = 1;
      }
    }
  }
  for (int e = 0; e < ne; ++e) out.edge_face_offset[size_t(e) + 1] += out.edge_face_offset[size_t(e)];
  out.edge_face.resize(size_t(out.edge_face_offset[size_t(ne)]));
  std::vector<int> fill(out.edge_face_offset.begin(), out.edge_face_offset.end() - 1);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 4; ++k) out.edge_face[size_t(fill[size_t(face_edge[size_t(f)][size_t(k)])]++)] = f;
  return out;
}

HexBoundary hex_boundary(const HexFaces& faces) {
  HexBoundary b;
  int n = 0;
  for (Eigen::Index f = 0; f < faces.faces.rows(); ++f) n += faces.is_boundary_face(int(f));
  b.quads.resize(n, 4);
  b.hex.resize(n);
  b.local_face.resize(n);
  b.face.resize(n);
  int r = 0;
  for (Eigen::Index f = 0; f < faces.faces.rows(); ++f) {
    if (!faces.is_boundary_face(int(f))) continue;
    b.quads.row(r) = faces.faces.row(f);  // already ordered outward from its only hex
    b.hex[r] = faces.face_hex(f, 0);
    b.local_face[r] = faces.face_local(f, 0);
    b.face[r] = int(f);
    ++r;
  }
  return b;
}

QuadMesh hex_boundary_mesh(const HexMesh& mesh, const HexFaces& faces) {
  QuadMesh q;
  q.V = mesh.V;
  q.Q = hex_boundary(faces).quads;
  return q;
}

}  // namespace hexsweep
