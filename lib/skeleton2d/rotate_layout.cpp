#include "skeleton2d/rotate_layout.h"

#include <utility>

namespace hexsweep {
namespace {

// One quarter turn: p'_c = p_(c+1). Old inner (i, j) lies at new (j, n_u - i):
// the new side 0 runs along the old side 1 (increasing j) and the new side 1
// along the old side 2 (decreasing i). Ring vertices follow their perimeter
// index, shifted by k_1 = n_u.
std::vector<int> quarter_turn(const LayoutResolution& res) {
  const LayoutTopology old_t = layout_topology(res);
  LayoutResolution nr = res;
  std::swap(nr.n_u, nr.n_v);
  const LayoutTopology new_t = layout_topology(nr);
  std::vector<int> new_to_old(size_t(new_t.vertex_count), -1);
  for (int j = 0; j <= res.n_v; ++j)
    for (int i = 0; i <= res.n_u; ++i) new_to_old[size_t(new_t.inner_id(j, res.n_u - i))] = old_t.inner_id(i, j);
  const int L = old_t.loop_length();
  for (int r = 1; r <= res.n_ring; ++r)
    for (int k = 0; k < L; ++k) new_to_old[size_t(new_t.ring_id(r, ((k - res.n_u) % L + L) % L))] = old_t.ring_id(r, k);
  return new_to_old;
}

}  // namespace

std::vector<int> rotated_vertex_ids(const LayoutResolution& res, int q) {
  q = ((q % 4) + 4) % 4;
  const LayoutTopology t = layout_topology(res);
  std::vector<int> ids(size_t(t.vertex_count));
  for (int v = 0; v < t.vertex_count; ++v) ids[size_t(v)] = v;
  LayoutResolution cur = res;
  for (int step = 0; step < q; ++step) {
    const std::vector<int> turn = quarter_turn(cur);  // new -> current
    std::vector<int> next(turn.size());
    for (size_t v = 0; v < turn.size(); ++v) next[v] = ids[size_t(turn[v])];
    ids = std::move(next);
    std::swap(cur.n_u, cur.n_v);
  }
  return ids;
}

SliceLayout rotate_layout(const SliceLayout& L, int q) {
  q = ((q % 4) + 4) % 4;
  SliceLayout out = L;
  if (q == 0) return out;
  const std::vector<int> ids = rotated_vertex_ids(L.resolution, q);
  if (q % 2) std::swap(out.resolution.n_u, out.resolution.n_v);
  for (size_t v = 0; v < ids.size(); ++v) {
    out.V.row(Eigen::Index(v)) = L.V.row(ids[v]);
    out.uv.row(Eigen::Index(v)) = L.uv.row(ids[v]);
  }
  for (int c = 0; c < 4; ++c) {
    out.boundary_corners[size_t(c)] = L.boundary_corners[size_t((c + q) % 4)];
    out.inner_corners[size_t(c)] = L.inner_corners[size_t((c + q) % 4)];
  }
  return out;
}

}  // namespace hexsweep
