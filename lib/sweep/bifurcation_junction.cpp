#include "sweep/bifurcation_junction.h"

#include <string>

#include "mesh/error.h"
#include "sweep/sweep_caps.h"

namespace hexsweep {
namespace {

// Perimeter index of every inner-grid vertex (-1 inside).
std::vector<int> perimeter_index(const LayoutTopology& t) {
  std::vector<int> k_of(size_t((t.resolution.n_u + 1) * (t.resolution.n_v + 1)), -1);
  for (int k = 0; k < t.loop_length(); ++k) k_of[size_t(t.perimeter[size_t(k)])] = k;
  return k_of;
}

// (i, j) of an inner-grid vertex.
std::array<int, 2> inner_ij(const LayoutTopology& t, int id) {
  return {id % (t.resolution.n_u + 1), id / (t.resolution.n_u + 1)};
}

}  // namespace

JunctionStats add_junction(const JunctionSpec& spec, const SurfaceProjector& projector, std::vector<Vec3>& V,
                           std::vector<std::array<int, 8>>& H, std::vector<int>& hex_patch,
                           std::vector<SaddlePatch>* saddle_patches) {
  const LayoutTopology TW = layout_topology(spec.whole.resolution);
  const int nu = TW.resolution.n_u, nv = TW.resolution.n_v, nr = TW.resolution.n_ring;
  const int n_parts = int(spec.parts.size());
  const int K = std::max(1, spec.layers);
  if (n_parts < 2) throw InternalError("add_junction: a bifurcation needs at least two parts");
  if (int(spec.whole.vertex.size()) != TW.vertex_count || int(spec.whole_inward.size()) != TW.vertex_count)
    throw InternalError("add_junction: whole layout vertex map has the wrong size");
  const int bridge = std::max(0, spec.bridge);
  // offset[m]: W's column where part m starts; the bridge columns of cut c
  // lie between offset[c] + n_u(c) and offset[c + 1].
  std::vector<int> offset(size_t(n_parts) + 1, 0);
  std::vector<LayoutTopology> TP;
  for (int m = 0; m < n_parts; ++m) {
    const LayoutResolution& r = spec.parts[size_t(m)].resolution;
    if (r.n_v != nv || r.n_ring != nr || r.n_u < 1)
      throw InternalError("add_junction: part " + std::to_string(m) +
                          " does not share the whole's n_v and n_ring");
    TP.push_back(layout_topology(r));
    if (int(spec.parts[size_t(m)].vertex.size()) != TP.back().vertex_count)
      throw InternalError("add_junction: part vertex map has the wrong size");
    offset[size_t(m) + 1] = offset[size_t(m)] + r.n_u + (m + 1 < n_parts ? bridge : 0);
  }
  if (offset[size_t(n_parts)] != nu)
    throw InternalError("add_junction: the parts' n_u and the bridges do not add up to the whole's n_u");

  const std::vector<int> perim_w = perimeter_index(TW);
  auto wpos = [&](int w) { return V[size_t(spec.whole.vertex[size_t(w)])]; };
  JunctionStats stats;
  auto new_vertex = [&](const Vec3& p) {
    V.push_back(p);
    ++stats.new_vertices;
    return int(V.size()) - 1;
  };

  // pre[m][part vertex] = whole vertex it continues (-1: crotch ring interior).
  std::vector<std::vector<int>> pre(static_cast<size_t>(n_parts));
  for (int m = 0; m < n_parts; ++m) {
    const LayoutTopology& T = TP[size_t(m)];
    pre[size_t(m)].assign(size_t(T.vertex_count), -1);
    for (int v = 0; v < T.vertex_count; ++v) {
      const bool inner = T.vertex_label(v, 0) == 0;
      int r = 0, id = v;
      if (!inner) {
        r = T.vertex_label(v, 2);
        // The ring vertex's perimeter index: recover it from the ring numbering.
        const int base = (T.resolution.n_u + 1) * (nv + 1);
        const int k = (v - base) % T.loop_length();
        id = T.perimeter[size_t(k)];
      }
      const auto ij = inner_ij(T, id);
      const int g = TW.inner_id(offset[size_t(m)] + ij[0], ij[1]);
      if (inner) {
        pre[size_t(m)][size_t(v)] = g;
      } else if (perim_w[size_t(g)] >= 0) {
        pre[size_t(m)][size_t(v)] = TW.ring_id(r, perim_w[size_t(g)]);
      }
    }
  }

  // Arches: one per W column from the left to the right end of each cut's
  // bridge, arch[c][a][r][i] mesh vertex (basic: one arch per cut).
  using Arch = std::vector<std::vector<int>>;
  std::vector<std::vector<Arch>> arch(static_cast<size_t>(n_parts - 1));
  std::vector<Vec3> push_to;  // pushed positions of the cut columns (applied after the rays)
  std::vector<int> push_ids;
  for (int c = 0; c + 1 < n_parts; ++c) {
    const int s_left = offset[size_t(c) + 1] - bridge;
    // Top rows: the separatrix across the saddle, where the surface turns
    // from one part to the other. Column vertex i is joined to the surface
    // vertex i of part c's crotch side and to vertex nv - i of part c + 1's;
    // the ray of arch a aims at the point a fraction t_a of the way between
    // them (basic: the midpoint), in the gap between the parts, and stops at
    // the first surface it meets (the web between them). With a bridge the
    // web is shared out as the crotch stacks' K layers, `bridge` cells, K
    // layers. Aiming along the sweep at W's end instead goes wrong where W's
    // layouts slide along the slice from one level to the next (a short
    // branch between two events): the rays then lean over and leave through
    // a part's tip.
    const LayoutTopology& TA = TP[size_t(c)];
    const LayoutTopology& TB = TP[size_t(c) + 1];
    for (int a = 0; a <= bridge; ++a) {
      const int s = s_left + a;
      const double t_a = double(K + a) / double(2 * K + bridge);
      Arch A(size_t(nr) + 1, std::vector<int>(size_t(nv) + 1, -1));
      for (int i = 0; i <= nv; ++i) A[0][size_t(i)] = spec.whole.vertex[size_t(TW.inner_id(s, i))];
      const int k_bottom = perim_w[size_t(TW.inner_id(s, 0))], k_top = perim_w[size_t(TW.inner_id(s, nv))];
      for (int r = 1; r <= nr; ++r) {
        A[size_t(r)][0] = spec.whole.vertex[size_t(TW.ring_id(r, k_bottom))];
        A[size_t(r)][size_t(nv)] = spec.whole.vertex[size_t(TW.ring_id(r, k_top))];
      }
      std::vector<Vec3> origins, dirs, aims;
      for (int i = 1; i < nv; ++i) {
        const Vec3 o = wpos(TW.inner_id(s, i));
        const int va = spec.parts[size_t(c)]
                           .vertex[size_t(TA.ring_id(nr, (TA.corner_offset[1] + i) % TA.loop_length()))];
        const int vb = spec.parts[size_t(c) + 1]
                           .vertex[size_t(TB.ring_id(nr, (TB.corner_offset[3] + nv - i) % TB.loop_length()))];
        const Vec3 aim = (1 - t_a) * V[size_t(va)] + t_a * V[size_t(vb)];
        Vec3 d = aim - o;
        if (!(d.norm() > 0)) d = o - V[size_t(spec.whole_inward[size_t(TW.inner_id(s, i))])];
        origins.push_back(o);
        dirs.push_back(d.normalized());
        aims.push_back(aim);
      }
      std::vector<Vec3> top = first_exits(origins, dirs, projector, &stats.ray_misses);
      // Where the parts touch there is no gap: a ray that runs far past its
      // aim takes the surface point closest to the aim instead.
      for (size_t q = 0; q < top.size(); ++q)
        if ((top[q] - origins[q]).norm() > 2 * (aims[q] - origins[q]).norm())
          top[q] = projector.closest(aims[q]).point;
      for (int i = 1; i < nv; ++i) A[size_t(nr)][size_t(i)] = new_vertex(top[size_t(i) - 1]);
      // Push the column back into W's branch (paper: P0P1 pushed down along
      // -grad u), which keeps the arch's corners at the ring off 180 degrees.
      for (int i = 0; i <= nv; ++i) {
        const int w = TW.inner_id(s, i);
        const Vec3 p = wpos(w), in = V[size_t(spec.whole_inward[size_t(w)])];
        push_ids.push_back(spec.whole.vertex[size_t(w)]);
        push_to.push_back(p + 0.5 * (in - p));
      }
      arch[size_t(c)].push_back(std::move(A));
    }
  }
  for (size_t k = 0; k < push_ids.size(); ++k) V[size_t(push_ids[k])] = push_to[k];
  for (auto& cut : arch)
    for (Arch& A : cut) {
      // Coons patch of the four sides for the interior.
      for (int r = 1; r < nr; ++r)
        for (int i = 1; i < nv; ++i) {
          const double rho = double(r) / nr, sig = double(i) / nv;
          const Vec3 b = V[size_t(A[0][size_t(i)])], t = V[size_t(A[size_t(nr)][size_t(i)])];
          const Vec3 l = V[size_t(A[size_t(r)][0])], rr = V[size_t(A[size_t(r)][size_t(nv)])];
          const Vec3 b0 = V[size_t(A[0][0])], b1 = V[size_t(A[0][size_t(nv)])];
          const Vec3 t0 = V[size_t(A[size_t(nr)][0])], t1 = V[size_t(A[size_t(nr)][size_t(nv)])];
          const Vec3 p =
              (1 - rho) * b + rho * t + (1 - sig) * l + sig * rr -
              ((1 - rho) * (1 - sig) * b0 + (1 - rho) * sig * b1 + rho * (1 - sig) * t0 + rho * sig * t1);
          A[size_t(r)][size_t(i)] = new_vertex(p);
        }
    }
  if (saddle_patches)
    for (size_t c = 0; c < arch.size(); ++c)
      for (size_t a = 0; a < arch[c].size(); ++a) {
        SaddlePatch sp;
        sp.cut = int(c);
        sp.arch = int(a);
        sp.grid.resize(nr + 1, nv + 1);
        for (int r = 0; r <= nr; ++r)
          for (int i = 0; i <= nv; ++i) sp.grid(r, i) = arch[c][a][size_t(r)][size_t(i)];
        saddle_patches->push_back(std::move(sp));
      }

  // W-to-part stacks: layer k of part m's vertex v (k = 0: W, k = K: part).
  std::vector<std::vector<std::vector<int>>> stack(static_cast<size_t>(n_parts));  // [m][v][k]
  std::vector<int> to_project;
  for (int m = 0; m < n_parts; ++m) {
    const LayoutTopology& T = TP[size_t(m)];
    stack[size_t(m)].assign(size_t(T.vertex_count), std::vector<int>(size_t(K) + 1, -1));
    for (int v = 0; v < T.vertex_count; ++v) {
      const int w = pre[size_t(m)][size_t(v)];
      if (w < 0) continue;
      auto& col = stack[size_t(m)][size_t(v)];
      col[0] = spec.whole.vertex[size_t(w)];
      col[size_t(K)] = spec.parts[size_t(m)].vertex[size_t(v)];
      const bool on_surface = T.vertex_label(v, 0) != 0 && T.vertex_label(v, 2) == nr;
      for (int k = 1; k < K; ++k) {
        const double f = double(k) / K;
        col[size_t(k)] = new_vertex((1 - f) * V[size_t(col[0])] + f * V[size_t(col[size_t(K)])]);
        if (on_surface) to_project.push_back(col[size_t(k)]);
      }
    }
  }
  auto add_hex = [&](const std::array<int, 4>& lo, const std::array<int, 4>& hi, int patch) {
    H.push_back({lo[0], lo[1], lo[2], lo[3], hi[0], hi[1], hi[2], hi[3]});
    hex_patch.push_back(patch);
  };
  for (int m = 0; m < n_parts; ++m) {
    const LayoutTopology& T = TP[size_t(m)];
    const int L = T.loop_length();
    const int k1 = T.corner_offset[1], k3 = T.corner_offset[3];
    // Crotch grids: part vertex -> (r, i) on the arch it faces, per side.
    for (int side : {1, 3}) {
      const bool faces = side == 1 ? m + 1 < n_parts : m > 0;
      if (!faces) continue;
      // Side 1 faces the left arch of cut m, side 3 the right arch of cut m - 1.
      const Arch& A = side == 1 ? arch[size_t(m)].front() : arch[size_t(m) - 1].back();
      std::vector<std::array<int, 2>> ri(size_t(T.vertex_count), {-1, -1});
      for (int r = 0; r <= nr; ++r)
        for (int i = 0; i <= nv; ++i) {
          const int v = T.ring_id(r, ((side == 1 ? k1 + i : k3 + i) % L));
          ri[size_t(v)] = {r, side == 1 ? i : nv - i};
        }
      // Crotch stack vertices per layer.
      std::vector<std::vector<int>> col(size_t(T.vertex_count));
      for (int v = 0; v < T.vertex_count; ++v) {
        if (ri[size_t(v)][0] < 0) continue;
        const int r = ri[size_t(v)][0], i = ri[size_t(v)][1];
        std::vector<int> c(size_t(K) + 1, -1);
        c[0] = A[size_t(r)][size_t(i)];
        c[size_t(K)] = spec.parts[size_t(m)].vertex[size_t(v)];
        for (int k = 1; k < K; ++k) {
          if (pre[size_t(m)][size_t(v)] >= 0) {
            c[size_t(k)] = stack[size_t(m)][size_t(v)][size_t(k)];
          } else {
            const double f = double(k) / K;
            c[size_t(k)] = new_vertex((1 - f) * V[size_t(c[0])] + f * V[size_t(c[size_t(K)])]);
            if (r == nr) to_project.push_back(c[size_t(k)]);
          }
        }
        col[size_t(v)] = std::move(c);
      }
      const int patch = side + 1;  // ring patch c + 1 lies on side c
      for (int q = 0; q < T.quads.rows(); ++q) {
        if (T.quad_patch[q] != patch) continue;
        for (int k = 0; k < K; ++k) {
          std::array<int, 4> lo, hi;
          for (int c = 0; c < 4; ++c) {
            const auto& cc = col[size_t(T.quads(q, c))];
            if (cc.empty()) throw InternalError("add_junction: crotch quad outside its grid");
            lo[size_t(c)] = cc[size_t(k)];
            hi[size_t(c)] = cc[size_t(k) + 1];
          }
          add_hex(lo, hi, 8);
          ++stats.crotch_hexes;
        }
      }
    }
    // W-to-part stacks for every quad that continues a W quad.
    for (int q = 0; q < T.quads.rows(); ++q) {
      bool mapped = true;
      for (int c = 0; c < 4; ++c) mapped = mapped && pre[size_t(m)][size_t(T.quads(q, c))] >= 0;
      if (!mapped) continue;
      const bool crotch = (T.quad_patch[q] == 2 && m + 1 < n_parts) || (T.quad_patch[q] == 4 && m > 0);
      if (crotch) continue;  // a crotch quad whose corners all touch W: its hexes are in the crotch stack
      for (int k = 0; k < K; ++k) {
        std::array<int, 4> lo, hi;
        for (int c = 0; c < 4; ++c) {
          lo[size_t(c)] = stack[size_t(m)][size_t(T.quads(q, c))][size_t(k)];
          hi[size_t(c)] = stack[size_t(m)][size_t(T.quads(q, c))][size_t(k) + 1];
        }
        add_hex(lo, hi, 7);
        ++stats.hexes;
      }
    }
  }
  // Bridges: the hexes between consecutive arches of a cut, on W's quads
  // between the cut's two columns (inner strip at r = 0, ring strips at the
  // arches' sides) and under the web between the arches' top rows.
  for (const auto& cut : arch)
    for (size_t a = 0; a + 1 < cut.size(); ++a)
      for (int r = 0; r < nr; ++r)
        for (int i = 0; i < nv; ++i) {
          const Arch &P = cut[a], &Q = cut[a + 1];
          add_hex({P[size_t(r)][size_t(i)], P[size_t(r)][size_t(i) + 1], P[size_t(r) + 1][size_t(i) + 1],
                   P[size_t(r) + 1][size_t(i)]},
                  {Q[size_t(r)][size_t(i)], Q[size_t(r)][size_t(i) + 1], Q[size_t(r) + 1][size_t(i) + 1],
                   Q[size_t(r) + 1][size_t(i)]},
                  9);
          ++stats.bridge_hexes;
        }
  const int bridge_quads = (n_parts - 1) * bridge * (nv + 2 * nr);
  if (stats.hexes != K * (int(TW.quads.rows()) - bridge_quads))
    throw InternalError("add_junction: " + std::to_string(stats.hexes / K) + " of the whole layout's " +
                        std::to_string(int(TW.quads.rows()) - bridge_quads) +
                        " quads outside the bridges were continued");
  for (int v : to_project) V[size_t(v)] = projector.closest(V[size_t(v)]).point;
  return stats;
}

}  // namespace hexsweep
