#include "optimize/hex_structure.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "mesh/error.h"

namespace hexsweep {

HexStructure hex_structure(const HexMesh& mesh, double feature_angle_degrees, const std::vector<char>* locked) {
  HexStructure s;
  const int nv = int(mesh.V.rows()), nh = int(mesh.H.rows());
  // Faces: sort by their sorted vertex ids; unmatched faces are the boundary.
  struct FaceKey {
    std::array<int, 4> key;
    int hex, face;
  };
  // The keys are filled and sorted in parallel: the result does not depend on
  // the thread count (edge keys are unique after sorting; of two equal face
  // keys, an interior face, neither is kept).
  std::vector<FaceKey> faces(size_t(nh) * 6);
  tbb::parallel_for(0, nh, [&](int h) {
    for (int f = 0; f < 6; ++f) {
      FaceKey& k = faces[size_t(h) * 6 + size_t(f)];
      for (int c = 0; c < 4; ++c) k.key[size_t(c)] = mesh.H(h, hex_topology::faces[f][c]);
      std::sort(k.key.begin(), k.key.end());
      k.hex = h;
      k.face = f;
    }
  });
  tbb::parallel_sort(faces.begin(), faces.end(),
                     [](const FaceKey& a, const FaceKey& b) { return a.key < b.key; });
  std::vector<std::array<int, 4>> bq;
  std::vector<int> bqh;
  for (size_t i = 0; i < faces.size();) {
    size_t j = i;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2) throw InputError("mesh", "a quad face is shared by more than two hexes (non-conforming mesh)");
    if (j - i == 1) {
      std::array<int, 4> q;
      for (int c = 0; c < 4; ++c) q[size_t(c)] = mesh.H(faces[i].hex, hex_topology::faces[faces[i].face][c]);
      bq.push_back(q);
      bqh.push_back(faces[i].hex);
    }
    i = j;
  }
  s.boundary_quads.resize(Eigen::Index(bq.size()), 4);
  s.boundary_quad_hex.resize(Eigen::Index(bq.size()));
  for (size_t i = 0; i < bq.size(); ++i) {
    for (int c = 0; c < 4; ++c) s.boundary_quads(Eigen::Index(i), c) = bq[i][size_t(c)];
    s.boundary_quad_hex[Eigen::Index(i)] = bqh[i];
  }

  // Edges with valence.
  auto key = [](int a, int b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  };
  std::vector<std::uint64_t> keys(size_t(nh) * 12);
  tbb::parallel_for(0, nh, [&](int h) {
    for (size_t e = 0; e < 12; ++e)
      keys[size_t(h) * 12 + e] =
          key(mesh.H(h, hex_topology::edges[e][0]), mesh.H(h, hex_topology::edges[e][1]));
  });
  tbb::parallel_sort(keys.begin(), keys.end());
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    s.edges.push_back({int(keys[i] >> 32), int(keys[i] & 0xffffffffu)});
    s.edge_valence.push_back(int(j - i));
    i = j;
  }
  const size_t ne = s.edges.size();
  auto edge_index = [&](int a, int b) {
    const std::uint64_t k = key(a, b);
    // keys are sorted and unique after the loop above: binary search in `edges`.
    size_t lo = 0, hi = ne;
    while (lo < hi) {
      const size_t mid = (lo + hi) / 2;
      if (key(s.edges[mid][0], s.edges[mid][1]) < k) lo = mid + 1; else hi = mid;
    }
    return lo;
  };
  s.edge_on_boundary.assign(ne, 0);
  s.edge_is_curve.assign(ne, 0);
  // Boundary edges: their two boundary quads give the dihedral angle.
  std::vector<std::array<int, 2>> edge_quads(ne, {-1, -1});
  for (int q = 0; q < s.boundary_quads.rows(); ++q)
    for (int c = 0; c < 4; ++c) {
      const size_t e = edge_index(s.boundary_quads(q, c), s.boundary_quads(q, (c + 1) % 4));
      s.edge_on_boundary[e] = 1;
      if (edge_quads[e][0] < 0) edge_quads[e][0] = q; else edge_quads[e][1] = q;
    }
  auto quad_normal = [&](int q) {
    const Vec3 p0 = mesh.V.row(s.boundary_quads(q, 0)), p1 = mesh.V.row(s.boundary_quads(q, 1));
    const Vec3 p2 = mesh.V.row(s.boundary_quads(q, 2)), p3 = mesh.V.row(s.boundary_quads(q, 3));
    return Vec3((p2 - p0).cross(p3 - p1).normalized());
  };
  const double cos_feature = std::cos(feature_angle_degrees * 3.14159265358979323846 / 180.0);
  for (size_t e = 0; e < ne; ++e) {
    if (s.edge_on_boundary[e]) {
      // Geometric: a valence-1 edge on a smooth part of the surface (the rim of
      // a dome cap) is no feature and its vertices may slide on the surface.
      bool feature = true;
      if (edge_quads[e][1] >= 0)
        feature = quad_normal(edge_quads[e][0]).dot(quad_normal(edge_quads[e][1])) < cos_feature;
      s.edge_is_curve[e] = feature;
      s.feature_edge_count += feature;
    } else if (s.edge_valence[e] != 4) {
      s.edge_is_curve[e] = 1;
      ++s.singular_edge_count;
    }
  }

  s.neighbours.assign(size_t(nv), {});
  s.boundary_neighbours.assign(size_t(nv), {});
  std::vector<std::vector<int>> curve_nb(static_cast<size_t>(nv));
  for (size_t e = 0; e < ne; ++e) {
    const int a = s.edges[e][0], b = s.edges[e][1];
    s.neighbours[size_t(a)].push_back(b);
    s.neighbours[size_t(b)].push_back(a);
    if (s.edge_on_boundary[e]) {
      s.boundary_neighbours[size_t(a)].push_back(b);
      s.boundary_neighbours[size_t(b)].push_back(a);
    }
    if (s.edge_is_curve[e]) {
      curve_nb[size_t(a)].push_back(b);
      curve_nb[size_t(b)].push_back(a);
    }
  }
  s.vertex_hexes.assign(size_t(nv), {});
  for (int h = 0; h < nh; ++h)
    for (int c = 0; c < 8; ++c) s.vertex_hexes[size_t(mesh.H(h, c))].push_back(h);

  s.mobility.assign(size_t(nv), VertexMobility::free);
  s.curve_neighbours.assign(size_t(nv), {-1, -1});
  for (int v = 0; v < nv; ++v) {
    const bool boundary = !s.boundary_neighbours[size_t(v)].empty();
    const size_t nc = curve_nb[size_t(v)].size();
    if (s.vertex_hexes[size_t(v)].empty() || (locked && (*locked)[size_t(v)])) {
      s.mobility[size_t(v)] = VertexMobility::fixed;
    } else if (nc == 0) {
      s.mobility[size_t(v)] = boundary ? VertexMobility::surface : VertexMobility::free;
    } else if (nc == 2) {
      s.mobility[size_t(v)] = VertexMobility::curve;
      s.curve_neighbours[size_t(v)] = {curve_nb[size_t(v)][0], curve_nb[size_t(v)][1]};
    } else {
      s.mobility[size_t(v)] = VertexMobility::fixed;
    }
  }
  return s;
}

}  // namespace hexsweep
