#include "report/report_pictures.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <utility>

#include "mesh/error.h"

namespace hexsweep {
namespace {

using Edge = std::array<int, 2>;

Edge edge_key(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

// Leaves elements uninitialised (they are all written before they are read):
// no zero-fill pass over the ~150 MB item lists below.
template <class T>
struct DefaultInit : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInit<U>;
  };
  DefaultInit() = default;
  template <class U>
  DefaultInit(const DefaultInit<U>&) {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};

// The items that each(emit) emits, sorted by `less`, which must order by
// key(item) (a vertex id in [0, nv)) first: a counting sort by that vertex,
// then a sort of each vertex's few items. The same order as one full sort,
// in linear instead of n log n time and without a second copy of the items
// (the report's face and edge lists at 1M hexes hold 6.4M and 12.9M items).
// each_key(emit) emits key(item) of the same items in the same order (the
// counting pass, which needs no whole item).
template <class T, class EachKey, class Each, class Key, class Less>
std::vector<T, DefaultInit<T>> grouped_sort(Eigen::Index nv, EachKey&& each_key, Each&& each, Key&& key,
                                            Less&& less) {
  std::vector<std::int64_t> start(size_t(nv) + 1, 0);
  each_key([&](int k) { ++start[size_t(k) + 1]; });
  for (size_t v = 0; v < size_t(nv); ++v) start[v + 1] += start[v];
  std::vector<T, DefaultInit<T>> out(size_t(start.back()));
  std::vector<std::int64_t> at(start.begin(), start.end() - 1);
  each([&](const T& t) { out[size_t(at[size_t(key(t))]++)] = t; });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, size_t(nv), 1024),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t v = r.begin(); v < r.end(); ++v)
                        std::sort(out.begin() + start[v], out.begin() + start[v + 1], less);
                    });
  return out;
}

// Four ids in increasing order (a sorting network: the result of std::sort).
inline void sort4(std::array<int, 4>& k) {
  auto cs = [&](int a, int b) {
    if (k[size_t(b)] < k[size_t(a)]) std::swap(k[size_t(a)], k[size_t(b)]);
  };
  cs(0, 1), cs(2, 3), cs(0, 2), cs(1, 3), cs(1, 2);
}

}  // namespace

std::vector<Eigen::MatrixX3d> chain_edges(const Eigen::MatrixX3d& V, const std::vector<Edge>& edges_in) {
  std::vector<Edge> edges;
  edges.reserve(edges_in.size());
  for (const Edge& e : edges_in) {
    if (e[0] == e[1]) continue;
    if (e[0] < 0 || e[1] < 0 || e[0] >= V.rows() || e[1] >= V.rows())
      throw InternalError("chain_edges: vertex id out of range");
    edges.push_back(edge_key(e[0], e[1]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  std::unordered_map<int, std::vector<std::pair<int, int>>> adj;  // vertex -> (neighbour, edge id)
  for (int i = 0; i < int(edges.size()); ++i) {
    adj[edges[size_t(i)][0]].push_back({edges[size_t(i)][1], i});
    adj[edges[size_t(i)][1]].push_back({edges[size_t(i)][0], i});
  }
  std::vector<char> used(edges.size(), 0);
  std::vector<Eigen::MatrixX3d> out;

  auto walk = [&](int start, int first_edge) {
    std::vector<int> chain{start};
    int v = start, e = first_edge;
    while (true) {
      used[size_t(e)] = 1;
      const Edge& ed = edges[size_t(e)];
      v = ed[0] == v ? ed[1] : ed[0];
      chain.push_back(v);
      const auto& nb = adj[v];
      if (nb.size() != 2 || v == start) break;
      const int next = used[size_t(nb[0].second)] ? nb[1].second : nb[0].second;
      if (used[size_t(next)]) break;
      e = next;
    }
    Eigen::MatrixX3d P(Eigen::Index(chain.size()), 3);
    for (size_t i = 0; i < chain.size(); ++i) P.row(Eigen::Index(i)) = V.row(chain[i]);
    out.push_back(std::move(P));
  };

  // Open chains start at vertices of degree != 2 (iterate in sorted order: deterministic output).
  std::vector<int> vertices;
  for (const auto& [v, nb] : adj) vertices.push_back(v);
  std::sort(vertices.begin(), vertices.end());
  for (int v : vertices) {
    const auto& nb = adj[v];
    if (nb.size() == 2) continue;
    for (const auto& [w, e] : nb)
      if (!used[size_t(e)]) walk(v, e);
  }
  // What is left are closed loops.
  for (int i = 0; i < int(edges.size()); ++i)
    if (!used[size_t(i)]) walk(edges[size_t(i)][0], i);
  return out;
}

ReportPictures report_pictures_from_hex(const HexMesh& mesh, const Eigen::VectorXi& hex_block,
                                        const std::vector<Edge>& singular_edges,
                                        const Eigen::VectorXd& hex_value, const std::string& value_name) {
  const Eigen::Index nh = mesh.H.rows();
  if (hex_value.size() != 0 && hex_value.size() != nh)
    throw InternalError("report_pictures_from_hex: hex_value has " + std::to_string(hex_value.size()) +
                        " entries for " + std::to_string(nh) + " hexes");
  if (hex_block.size() != 0 && hex_block.size() != nh)
    throw InternalError("report_pictures_from_hex: hex_block has " + std::to_string(hex_block.size()) +
                        " entries for " + std::to_string(nh) + " hexes");
  auto block_of = [&](Eigen::Index h) { return hex_block.size() ? hex_block(h) : 0; };

  // Boundary faces: the faces whose sorted vertex set occurs exactly once.
  struct FaceRef {
    std::array<int, 4> key;
    int hex, face;
  };
  auto each_face = [&](auto&& emit) {
    for (Eigen::Index h = 0; h < nh; ++h)
      for (int f = 0; f < 6; ++f) {
        std::array<int, 4> key;
        for (int k = 0; k < 4; ++k) key[size_t(k)] = mesh.H(h, hex_topology::faces[f][k]);
        sort4(key);
        emit(FaceRef{key, int(h), f});
      }
  };
  auto each_face_key = [&](auto&& emit) {
    for (Eigen::Index h = 0; h < nh; ++h)
      for (int f = 0; f < 6; ++f) {
        int m = mesh.H(h, hex_topology::faces[f][0]);
        for (int k = 1; k < 4; ++k) m = std::min(m, mesh.H(h, hex_topology::faces[f][k]));
        emit(m);
      }
  };
  const auto faces = grouped_sort<FaceRef>(
      mesh.V.rows(), each_face_key, each_face, [](const FaceRef& a) { return a.key[0]; },
      [](const FaceRef& a, const FaceRef& b) {
        return std::tie(a.key, a.hex, a.face) < std::tie(b.key, b.hex, b.face);
      });
  std::vector<const FaceRef*> boundary;
  for (size_t i = 0; i < faces.size();) {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i == 1) boundary.push_back(&faces[i]);
    i = j;
  }

  ReportPictures pic;
  pic.V = mesh.V;
  pic.quads.resize(Eigen::Index(boundary.size()), 4);
  pic.quad_block.resize(Eigen::Index(boundary.size()));
  if (hex_value.size()) {
    pic.quad_value.resize(Eigen::Index(boundary.size()));
    pic.value_name = value_name;
  }
  for (size_t q = 0; q < boundary.size(); ++q) {
    for (int k = 0; k < 4; ++k)
      pic.quads(Eigen::Index(q), k) = mesh.H(boundary[q]->hex, hex_topology::faces[boundary[q]->face][k]);
    pic.quad_block(Eigen::Index(q)) = block_of(boundary[q]->hex);
    if (hex_value.size()) pic.quad_value(Eigen::Index(q)) = hex_value(boundary[q]->hex);
  }

  // A mesh edge lies on a block's boundary curve iff some block has an odd
  // number of hexes around it (1: convex block edge, 3: concave; an even count
  // means the edge is inside a block or inside a flat sheet between two blocks).
  // On the mesh boundary the same rule covers edges where two blocks meet.
  // (edge, block) records; compared as std::pair<Edge, int> would be.
  struct EdgeBlock {
    Edge first;
    int second;
    bool operator<(const EdgeBlock& o) const { return std::tie(first, second) < std::tie(o.first, o.second); }
    bool operator==(const EdgeBlock& o) const { return first == o.first && second == o.second; }
  };
  auto each_edge = [&](auto&& emit) {
    for (Eigen::Index h = 0; h < nh; ++h)
      for (const auto& e : hex_topology::edges)
        emit(EdgeBlock{edge_key(mesh.H(h, e[0]), mesh.H(h, e[1])), block_of(h)});
  };
  auto each_edge_key = [&](auto&& emit) {
    for (Eigen::Index h = 0; h < nh; ++h)
      for (const auto& e : hex_topology::edges) emit(std::min(mesh.H(h, e[0]), mesh.H(h, e[1])));
  };
  const auto edge_blocks = grouped_sort<EdgeBlock>(
      mesh.V.rows(), each_edge_key, each_edge, [](const EdgeBlock& a) { return a.first[0]; },
      [](const EdgeBlock& a, const EdgeBlock& b) { return a < b; });
  std::vector<Edge> block_edges;
  for (size_t i = 0; i < edge_blocks.size();) {
    size_t j = i;
    bool odd = false;
    while (j < edge_blocks.size() && edge_blocks[j].first == edge_blocks[i].first) {
      size_t k = j;
      while (k < edge_blocks.size() && edge_blocks[k] == edge_blocks[j]) ++k;
      odd = odd || (k - j) % 2 == 1;
      j = k;
    }
    if (odd) block_edges.push_back(edge_blocks[i].first);
    i = j;
  }
  pic.block_edges = chain_edges(mesh.V, block_edges);
  pic.singular_edges = chain_edges(mesh.V, singular_edges);
  return pic;
}

}  // namespace hexsweep
