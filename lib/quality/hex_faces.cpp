#include "quality/hex_faces.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cstdint>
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
  const int nh = int(mesh.H.rows()), nv = int(mesh.V.rows());
  for (int h = 0; h < nh; ++h) {
    std::array<int, 8> ids;
    for (int k = 0; k < 8; ++k) {
      ids[size_t(k)] = mesh.H(h, k);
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

  // Faces: sort (sorted vertex quadruple, incidence) and group equal keys.
  struct FaceInc {
    std::array<int, 4> key;
    int inc;  // hex * 6 + local face
    bool operator<(const FaceInc& o) const { return key < o.key || (key == o.key && inc < o.inc); }
  };
  std::vector<FaceInc> finc(size_t(nh) * 6);
  tbb::parallel_for(0, nh, [&](int h) {
    for (int f = 0; f < 6; ++f) {
      FaceInc& fi = finc[size_t(h) * 6 + size_t(f)];
      for (int k = 0; k < 4; ++k) fi.key[size_t(k)] = mesh.H(h, hex_topology::faces[f][k]);
      std::sort(fi.key.begin(), fi.key.end());
      fi.inc = h * 6 + f;
    }
  });
  tbb::parallel_sort(finc.begin(), finc.end());
  std::vector<std::array<int, 2>> groups;  // [begin, end) in finc
  for (size_t i = 0; i < finc.size();) {
    size_t j = i + 1;
    while (j < finc.size() && finc[j].key == finc[i].key) ++j;
    if (j - i > 2) {
      const auto& k = finc[i].key;
      throw InputError("mesh", "non-conforming: face (" + std::to_string(k[0]) + ", " + std::to_string(k[1]) +
                                   ", " + std::to_string(k[2]) + ", " + std::to_string(k[3]) + ") is shared by " +
                                   std::to_string(j - i) + " hexes");
    }
    groups.push_back({int(i), int(j)});
    i = j;
  }
  const int nf = int(groups.size());
  out.faces.resize(nf, 4);
  out.face_hex.setConstant(nf, 2, -1);
  out.face_local.setConstant(nf, 2, -1);
  out.hex_face.resize(nh, 6);
  auto local_quad = [&](int h, int lf) {
    std::array<int, 4> q;
    for (int k = 0; k < 4; ++k) q[size_t(k)] = mesh.H(h, hex_topology::faces[lf][k]);
    return q;
  };
  for (int f = 0; f < nf; ++f) {
    for (int s = groups[size_t(f)][0], c = 0; s < groups[size_t(f)][1]; ++s, ++c) {
      const int h = finc[size_t(s)].inc / 6, lf = finc[size_t(s)].inc % 6;
      out.face_hex(f, c) = h;
      out.face_local(f, c) = lf;
      out.hex_face(h, lf) = f;
    }
    const auto q0 = local_quad(out.face_hex(f, 0), out.face_local(f, 0));
    for (int k = 0; k < 4; ++k) out.faces(f, k) = q0[size_t(k)];
    if (out.face_hex(f, 1) >= 0 && !same_cycle(q0, local_quad(out.face_hex(f, 1), out.face_local(f, 1))))
      throw InputError("mesh", "non-conforming: hexes " + std::to_string(out.face_hex(f, 0)) + " and " +
                                   std::to_string(out.face_hex(f, 1)) +
                                   " share four vertices that are not the same quad");
  }
  finc.clear();
  finc.shrink_to_fit();

  // Edges: sort (packed vertex pair, incidence).
  std::vector<std::pair<std::uint64_t, int>> einc(size_t(nh) * 12);
  tbb::parallel_for(0, nh, [&](int h) {
    for (int e = 0; e < 12; ++e) {
      int a = mesh.H(h, hex_topology::edges[e][0]), b = mesh.H(h, hex_topology::edges[e][1]);
      if (a > b) std::swap(a, b);
      einc[size_t(h) * 12 + size_t(e)] = {(std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b), h * 12 + e};
    }
  });
  tbb::parallel_sort(einc.begin(), einc.end());
  std::vector<int> edge_start;
  for (size_t i = 0; i < einc.size(); ++i)
    if (i == 0 || einc[i].first != einc[i - 1].first) edge_start.push_back(int(i));
  const int ne = int(edge_start.size());
  edge_start.push_back(int(einc.size()));
  out.edges.resize(ne, 2);
  out.edge_valence.resize(ne);
  out.hex_edge.resize(nh, 12);
  tbb::parallel_for(0, ne, [&](int e) {
    const std::uint64_t key = einc[size_t(edge_start[size_t(e)])].first;
    out.edges(e, 0) = int(key >> 32);
    out.edges(e, 1) = int(key & 0xffffffffu);
    out.edge_valence[e] = edge_start[size_t(e) + 1] - edge_start[size_t(e)];
    for (int s = edge_start[size_t(e)]; s < edge_start[size_t(e) + 1]; ++s) {
      const int inc = einc[size_t(s)].second;
      out.hex_edge(inc / 12, inc % 12) = e;
    }
  });
  einc.clear();
  einc.shrink_to_fit();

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
