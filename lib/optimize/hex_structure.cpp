#include "optimize/hex_structure.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_scan.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "mesh/error.h"

namespace hexsweep {
namespace {

// Exclusive prefix sum of count[0..n) into off[0..n] (off[n] = total), in
// parallel; integer sums, so the result does not depend on the split.
void prefix_offsets(const std::vector<int>& count, std::vector<int>& off) {
  const int n = int(count.size());
  off.assign(size_t(n) + 1, 0);
  tbb::parallel_scan(
      tbb::blocked_range<int>(0, n), 0,
      [&](const tbb::blocked_range<int>& r, int sum, bool final) {
        for (int i = r.begin(); i < r.end(); ++i) {
          sum += count[size_t(i)];
          if (final) off[size_t(i) + 1] = sum;
        }
        return sum;
      },
      [](int a, int b) { return a + b; });
}

// The hexes of vertex v without repeats (vertex_hexes lists a hex once per
// corner at v, so a degenerate hex may come twice, next to itself).
template <class F>
void for_each_hex_once(const std::vector<int>& hexes, F&& f) {
  for (size_t i = 0; i < hexes.size(); ++i)
    if (i == 0 || hexes[i] != hexes[i - 1]) f(hexes[i]);
}

// corner_faces[c]: bit f set if local face f (hex_topology::faces) has corner c.
struct CornerFaces {
  unsigned mask[8];
};
constexpr CornerFaces make_corner_faces() {
  CornerFaces t{};
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) t.mask[hex_topology::faces[f][k]] |= 1u << f;
  return t;
}
constexpr CornerFaces corner_face_table = make_corner_faces();
constexpr const unsigned* corner_faces = corner_face_table.mask;

struct FaceEntry {
  std::array<int, 4> key;  // sorted vertex ids
  int hex, face;
};

}  // namespace

// Every multiset below is gathered per vertex from the hexes around it (a
// face or an edge is filed under its smallest vertex id), so the work is
// parallel over vertices and needs no global sort; filed by smallest id and
// sorted within a vertex, the lists come out in the order of one global sort
// of all keys (the order this function always had: boundary quads by sorted
// corner ids, edges by (smaller id, larger id)), whatever the thread count.
HexStructure hex_structure(const HexMesh& mesh, double feature_angle_degrees, const std::vector<char>* locked) {
  HexStructure s;
  const int nv = int(mesh.V.rows()), nh = int(mesh.H.rows());

  // Incident hexes per vertex, in hex order (once per corner, as always).
  {
    std::vector<int> count(size_t(nv), 0);
    for (int h = 0; h < nh; ++h)
      for (int c = 0; c < 8; ++c) ++count[size_t(mesh.H(h, c))];
    std::vector<int> off;
    prefix_offsets(count, off);
    std::vector<int> vh(size_t(nh) * 8);
    std::vector<int> fill(off.begin(), off.end() - 1);
    for (int h = 0; h < nh; ++h)
      for (int c = 0; c < 8; ++c) vh[size_t(fill[size_t(mesh.H(h, c))]++)] = h;
    s.vertex_hexes.resize(size_t(nv));
    tbb::parallel_for(0, nv, [&](int v) {
      s.vertex_hexes[size_t(v)].assign(vh.begin() + off[size_t(v)], vh.begin() + off[size_t(v) + 1]);
    });
  }

  // Faces filed under their smallest vertex; a key seen once is a boundary quad.
  auto faces_at = [&](int a, std::vector<FaceEntry>& out) {
    out.clear();
    for_each_hex_once(s.vertex_hexes[size_t(a)], [&](int h) {
      unsigned mask = 0;  // the faces of h at a
      for (int c = 0; c < 8; ++c)
        if (mesh.H(h, c) == a) mask |= corner_faces[c];
      for (int f = 0; f < 6; ++f) {
        if (!(mask >> f & 1u)) continue;
        FaceEntry e;
        bool lowest = true;
        for (int c = 0; c < 4; ++c) {
          e.key[size_t(c)] = mesh.H(h, hex_topology::faces[f][c]);
          lowest = lowest && e.key[size_t(c)] >= a;
        }
        if (!lowest) continue;
        std::sort(e.key.begin(), e.key.end());
        e.hex = h;
        e.face = f;
        out.push_back(e);
      }
    });
    std::sort(out.begin(), out.end(), [](const FaceEntry& x, const FaceEntry& y) {
      return x.key < y.key || (x.key == y.key && (x.hex < y.hex || (x.hex == y.hex && x.face < y.face)));
    });
  };
  // Calls f(entry) for each key of `sorted` seen once; throws for a key seen
  // more than twice.
  auto for_each_single = [](const std::vector<FaceEntry>& sorted, auto&& f) {
    for (size_t i = 0; i < sorted.size();) {
      size_t j = i;
      while (j < sorted.size() && sorted[j].key == sorted[i].key) ++j;
      if (j - i > 2)
        throw InputError("mesh", "a quad face is shared by more than two hexes (non-conforming mesh)");
      if (j - i == 1) f(sorted[i]);
      i = j;
    }
  };
  {
    std::vector<int> count(size_t(nv), 0);
    tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& r) {
      std::vector<FaceEntry> scratch;
      for (int a = r.begin(); a < r.end(); ++a) {
        faces_at(a, scratch);
        for_each_single(scratch, [&](const FaceEntry&) { ++count[size_t(a)]; });
      }
    });
    std::vector<int> off;
    prefix_offsets(count, off);
    s.boundary_quads.resize(off.back(), 4);
    s.boundary_quad_hex.resize(off.back());
    tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& r) {
      std::vector<FaceEntry> scratch;
      for (int a = r.begin(); a < r.end(); ++a) {
        if (count[size_t(a)] == 0) continue;
        faces_at(a, scratch);
        int q = off[size_t(a)];
        for_each_single(scratch, [&](const FaceEntry& e) {
          for (int c = 0; c < 4; ++c) s.boundary_quads(q, c) = mesh.H(e.hex, hex_topology::faces[e.face][c]);
          s.boundary_quad_hex[q] = e.hex;
          ++q;
        });
      }
    });
  }

  // Edges (a, b), a <= b, filed under a with their valence (hexes per edge).
  auto edges_at = [&](int a, std::vector<int>& other) {
    other.clear();
    for_each_hex_once(s.vertex_hexes[size_t(a)], [&](int h) {
      for (int c = 0; c < 8; ++c) {
        if (mesh.H(h, c) != a) continue;
        for (int n : hex_topology::corner_frames[c]) {
          // A degenerate edge (both ends a) once, from its lower corner.
          const int b = mesh.H(h, n);
          if (b > a || (b == a && c < n)) other.push_back(b);
        }
      }
    });
    std::sort(other.begin(), other.end());
  };
  std::vector<int> edge_off;  // edges filed under vertex a: [edge_off[a], edge_off[a + 1])
  {
    std::vector<int> count(size_t(nv), 0);
    tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& r) {
      std::vector<int> scratch;
      for (int a = r.begin(); a < r.end(); ++a) {
        edges_at(a, scratch);
        count[size_t(a)] = int(std::unique(scratch.begin(), scratch.end()) - scratch.begin());
      }
    });
    prefix_offsets(count, edge_off);
    const size_t ne = size_t(edge_off.back());
    s.edges.resize(ne);
    s.edge_valence.resize(ne);
    tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& r) {
      std::vector<int> scratch;
      for (int a = r.begin(); a < r.end(); ++a) {
        if (count[size_t(a)] == 0) continue;
        edges_at(a, scratch);
        size_t e = size_t(edge_off[size_t(a)]);
        for (size_t i = 0; i < scratch.size();) {
          size_t j = i;
          while (j < scratch.size() && scratch[j] == scratch[i]) ++j;
          s.edges[e] = {a, scratch[i]};
          s.edge_valence[e] = int(j - i);
          ++e;
          i = j;
        }
      }
    });
  }
  const size_t ne = s.edges.size();
  auto edge_index = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    const auto first = s.edges.begin() + edge_off[size_t(a)],
               last = s.edges.begin() + edge_off[size_t(a) + 1];
    return size_t(
        std::lower_bound(first, last, b, [](const std::array<int, 2>& e, int x) { return e[1] < x; }) -
        s.edges.begin());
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
  tbb::parallel_for(size_t(0), ne, [&](size_t e) {
    if (s.edge_on_boundary[e]) {
      // Geometric: a valence-1 edge on a smooth part of the surface (the rim of
      // a dome cap) is no feature and its vertices may slide on the surface.
      bool feature = true;
      if (edge_quads[e][1] >= 0)
        feature = quad_normal(edge_quads[e][0]).dot(quad_normal(edge_quads[e][1])) < cos_feature;
      s.edge_is_curve[e] = feature;
    } else if (s.edge_valence[e] != 4) {
      s.edge_is_curve[e] = 1;
    }
  });
  for (size_t e = 0; e < ne; ++e) {
    s.feature_edge_count += s.edge_on_boundary[e] && s.edge_is_curve[e];
    s.singular_edge_count += !s.edge_on_boundary[e] && s.edge_is_curve[e];
  }

  // Neighbours of v in ascending id order (the order of the edge list: first
  // the edges (w, v), w < v, then v's own edges (v, b)); a degenerate edge
  // (v, v) puts v in twice, once per end.
  s.neighbours.assign(size_t(nv), {});
  s.boundary_neighbours.assign(size_t(nv), {});
  s.mobility.assign(size_t(nv), VertexMobility::free);
  s.curve_neighbours.assign(size_t(nv), {-1, -1});
  tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> lower, curve;
    for (int v = r.begin(); v < r.end(); ++v) {
      lower.clear();
      for_each_hex_once(s.vertex_hexes[size_t(v)], [&](int h) {
        for (int c = 0; c < 8; ++c)
          if (mesh.H(h, c) == v)
            for (int n : hex_topology::corner_frames[c])
              if (mesh.H(h, n) < v) lower.push_back(mesh.H(h, n));
      });
      std::sort(lower.begin(), lower.end());
      lower.erase(std::unique(lower.begin(), lower.end()), lower.end());
      std::vector<int>& nb = s.neighbours[size_t(v)];
      std::vector<int>& bnb = s.boundary_neighbours[size_t(v)];
      curve.clear();
      auto add = [&](int w, size_t e, int times) {
        for (int k = 0; k < times; ++k) {
          nb.push_back(w);
          if (s.edge_on_boundary[e]) bnb.push_back(w);
          if (s.edge_is_curve[e]) curve.push_back(w);
        }
      };
      nb.reserve(lower.size() + size_t(edge_off[size_t(v) + 1] - edge_off[size_t(v)]));
      for (int w : lower) add(w, edge_index(w, v), 1);
      for (int e = edge_off[size_t(v)]; e < edge_off[size_t(v) + 1]; ++e)
        add(s.edges[size_t(e)][1], size_t(e), s.edges[size_t(e)][1] == v ? 2 : 1);

      const bool boundary = !bnb.empty();
      const size_t nc = curve.size();
      if (s.vertex_hexes[size_t(v)].empty() || (locked && (*locked)[size_t(v)])) {
        s.mobility[size_t(v)] = VertexMobility::fixed;
      } else if (nc == 0) {
        s.mobility[size_t(v)] = boundary ? VertexMobility::surface : VertexMobility::free;
      } else if (nc == 2) {
        s.mobility[size_t(v)] = VertexMobility::curve;
        s.curve_neighbours[size_t(v)] = {curve[0], curve[1]};
      } else {
        s.mobility[size_t(v)] = VertexMobility::fixed;
      }
    }
  });
  return s;
}

}  // namespace hexsweep
