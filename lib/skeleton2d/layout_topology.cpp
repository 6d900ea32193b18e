#include "skeleton2d/layout_topology.h"

#include "mesh/error.h"

namespace hexsweep {

int LayoutTopology::ring_id(int r, int k) const {
  const int L = loop_length();
  k = ((k % L) + L) % L;
  if (r == 0) return perimeter[size_t(k)];
  return (resolution.n_u + 1) * (resolution.n_v + 1) + (r - 1) * L + k;
}

LayoutTopology layout_topology(const LayoutResolution& res) {
  if (res.n_u < 1 || res.n_v < 1 || res.n_ring < 1)
    throw ConfigError("layout resolution must be at least 1 in every direction");
  // Vertex and quad counts must fit an int (and memory): a degenerate design
  // that asks for more fails as a design, not by a crash.
  if (double(res.n_u + 1) * double(res.n_v + 1) + 2.0 * res.n_ring * (double(res.n_u) + res.n_v) > 1e8)
    throw TopologyError("a slice layout of " + std::to_string(res.n_u) + " x " + std::to_string(res.n_v) +
                        " cells and " + std::to_string(res.n_ring) +
                        " rings is far beyond any mesh (a degenerate sweep design)");
  LayoutTopology t;
  t.resolution = res;
  const int nu = res.n_u, nv = res.n_v, nr = res.n_ring;
  const int L = 2 * (nu + nv);
  const int inner = (nu + 1) * (nv + 1);
  t.vertex_count = inner + nr * L;
  t.corner_offset = {0, nu, nu + nv, 2 * nu + nv};

  // Perimeter of the inner grid, counter-clockwise from (0,0).
  for (int i = 0; i < nu; ++i) t.perimeter.push_back(t.inner_id(i, 0));
  for (int j = 0; j < nv; ++j) t.perimeter.push_back(t.inner_id(nu, j));
  for (int i = nu; i > 0; --i) t.perimeter.push_back(t.inner_id(i, nv));
  for (int j = nv; j > 0; --j) t.perimeter.push_back(t.inner_id(0, j));

  t.vertex_label.resize(t.vertex_count, 3);
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) t.vertex_label.row(t.inner_id(i, j)) << 0, i, j;
  auto side_of = [&](int k, int& along) {
    for (int c = 3; c >= 0; --c)
      if (k >= t.corner_offset[size_t(c)]) {
        along = k - t.corner_offset[size_t(c)];
        return c;
      }
    along = k;
    return 0;
  };
  for (int r = 1; r <= nr; ++r)
    for (int k = 0; k < L; ++k) {
      int along = 0;
      const int c = side_of(k, along);
      t.vertex_label.row(t.ring_id(r, k)) << c + 1, along, r;
    }

  const int nq = nu * nv + nr * L;
  t.quads.resize(nq, 4);
  t.quad_patch.resize(nq);
  int q = 0;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      t.quads.row(q) << t.inner_id(i, j), t.inner_id(i + 1, j), t.inner_id(i + 1, j + 1), t.inner_id(i, j + 1);
      t.quad_patch[q++] = 0;
    }
  for (int r = 1; r <= nr; ++r)
    for (int k = 0; k < L; ++k) {
      // a: inside loop, b: outside loop; (a_k, b_k, b_k+1, a_k+1) is counter-clockwise
      // because the loops run counter-clockwise and b lies outside a.
      t.quads.row(q) << t.ring_id(r - 1, k), t.ring_id(r, k), t.ring_id(r, k + 1), t.ring_id(r - 1, k + 1);
      int along = 0;
      t.quad_patch[q++] = side_of(k, along) + 1;
    }
  for (int k = 0; k < L; ++k) t.boundary_loop.push_back(t.ring_id(nr, k));
  for (int c = 0; c < 4; ++c) {
    t.boundary_corner[size_t(c)] = t.ring_id(nr, t.corner_offset[size_t(c)]);
    t.inner_corner[size_t(c)] = t.ring_id(0, t.corner_offset[size_t(c)]);
  }
  return t;
}

}  // namespace hexsweep
