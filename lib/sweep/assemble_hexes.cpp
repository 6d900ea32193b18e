#include "sweep/assemble_hexes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "mesh/error.h"
#include "sweep/layer_sampling.h"
#include "sweep/padded_end.h"
#include "sweep/smooth_layout.h"
#include "sweep/sweep_caps.h"

namespace hexsweep {
namespace {
// Signed volume of a hex by its 6-tet split along the 0-6 diagonal; exact
// for planar-faced hexes and a good sign test for the whole stack.
double hex_volume6(const HexMesh& m, int h) {
  static constexpr int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                     {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  double v = 0;
  for (const auto& t : tets)
    v += tet_volume(m.V.row(m.H(h, t[0])), m.V.row(m.H(h, t[1])), m.V.row(m.H(h, t[2])), m.V.row(m.H(h, t[3])));
  return v;
}
}  // namespace

SweepHexes join_layouts(const std::vector<SliceLayout>& layers, std::array<bool, 2> padded) {
  if (layers.size() < 2) throw InternalError("join_layouts: need at least two layouts");
  const LayoutTopology topo = layout_topology(layers.front().resolution);
  const int nv = topo.vertex_count, nq = int(topo.quads.rows()), nl = int(layers.size());
  const int nu = topo.resolution.n_u, nvv = topo.resolution.n_v, m = topo.resolution.n_ring;
  for (int l = 0; l < nl; ++l)
    if (!(layers[size_t(l)].resolution == topo.resolution) || layers[size_t(l)].V.rows() != nv)
      throw ConfigError("slice layouts of one sweep must share one resolution");
  SweepHexes out;
  out.layers = layers;
  out.n_w = nl - 1;
  out.padded = padded;
  const int pad_min = padded[0] ? m : 0, pad_max = padded[1] ? m : 0;
  const int W = out.n_w - pad_min - pad_max;  // body layers
  const int pads = int(padded[0]) + int(padded[1]);
  if (pads > 0 && W < m + 1)
    throw ConfigError("padded sweep ends need at least " + std::to_string(pads * m + m + 1) +
                      " hex layers along the sweep (" + std::to_string(out.n_w) + " given)");
  out.body_layers = W;

  // Body: W + 1 full layouts. Q vertices sit on layer pad_min + w; ring-r
  // vertices at the fractional layer s_r(w), which runs r layers further out at
  // a padded end (ring r ends on disk r of the end block) and blends back to
  // pad_min + w over the last `ramp` body layers.
  const int ramp = pads > 0 ? std::clamp(2 * m, 1, std::max(1, W / pads)) : 1;
  auto ring_layer = [&](int r, int w) {
    double s = pad_min + w;
    if (padded[0]) s -= r * std::max(0.0, 1.0 - double(w) / ramp);
    if (padded[1]) s += r * std::max(0.0, 1.0 - double(W - w) / ramp);
    return s;
  };
  auto stack_point = [&](double s, int v) {
    const int l = std::clamp(int(std::floor(s)), 0, nl - 2);
    const double f = std::clamp(s - l, 0.0, 1.0);
    return Eigen::RowVector3d((1 - f) * layers[size_t(l)].V.row(v) + f * layers[size_t(l) + 1].V.row(v));
  };
  const int n_inner = (nu - 1) * (nvv - 1);  // new vertices per end-block disk t >= 1
  const Eigen::Index n_body = Eigen::Index(W + 1) * nv;
  const Eigen::Index n_vertices = n_body + Eigen::Index(pads) * m * n_inner;
  out.mesh.V.resize(n_vertices, 3);
  out.vertex_label.resize(n_vertices, 4);
  // Body vertices and hexes, layer by layer (each layer writes its own rows).
  const size_t n_body_hexes = size_t(W) * size_t(nq);
  const size_t n_end_hexes = size_t(pads) * size_t(m) * size_t(nu) * size_t(nvv);
  std::vector<Eigen::Matrix<int, 1, 8>> hexes;
  std::vector<int> patch, layer;
  hexes.reserve(n_body_hexes + n_end_hexes);
  patch.reserve(n_body_hexes + n_end_hexes);
  layer.reserve(n_body_hexes + n_end_hexes);
  hexes.resize(n_body_hexes);
  patch.resize(n_body_hexes);
  layer.resize(n_body_hexes);
  tbb::parallel_for(0, W + 1, [&](int w) {
    for (int v = 0; v < nv; ++v) {
      const Eigen::Index id = Eigen::Index(w) * nv + v;
      const int r = topo.vertex_label(v, 0) == 0 ? 0 : topo.vertex_label(v, 2);
      out.mesh.V.row(id) = r == 0 ? Eigen::RowVector3d(layers[size_t(pad_min + w)].V.row(v)) : stack_point(ring_layer(r, w), v);
      out.vertex_label.row(id) << topo.vertex_label(v, 0), topo.vertex_label(v, 1), topo.vertex_label(v, 2), pad_min + w;
    }
    if (w == W) return;
    for (int q = 0; q < nq; ++q) {
      const size_t k = size_t(w) * size_t(nq) + size_t(q);
      for (int c = 0; c < 4; ++c) {
        hexes[k][c] = w * nv + topo.quads(q, c);
        hexes[k][4 + c] = (w + 1) * nv + topo.quads(q, c);
      }
      patch[k] = topo.quad_patch[q];
      layer[k] = pad_min + w;
    }
  });

  // End blocks: disk t on layer e + t (max end) or e - t (min end), perimeter
  // shared with ring t of the first / last body layer, interior new.
  std::vector<int> perimeter_index(size_t((nu + 1) * (nvv + 1)), -1);
  for (int k = 0; k < topo.loop_length(); ++k) perimeter_index[size_t(topo.perimeter[size_t(k)])] = k;
  Eigen::Index next = n_body;
  for (int end = 0; end < 2; ++end) {
    if (!padded[size_t(end)]) continue;
    const int body_w = end == 0 ? 0 : W;
    const int sign = end == 0 ? -1 : 1;
    std::vector<std::vector<int>> disk(size_t(m) + 1, std::vector<int>(perimeter_index.size()));
    for (int t = 0; t <= m; ++t) {
      const int l = pad_min + body_w + sign * t;
      const Eigen::MatrixX3d D = t == 0 ? Eigen::MatrixX3d() : end_block_disk(layers[size_t(l)], topo, t);
      for (int b = 0; b <= nvv; ++b)
        for (int a = 0; a <= nu; ++a) {
          const int g = topo.inner_id(a, b);
          const int k = perimeter_index[size_t(g)];
          if (t == 0) {
            disk[0][size_t(g)] = body_w * nv + g;
          } else if (k >= 0) {
            disk[size_t(t)][size_t(g)] = body_w * nv + topo.ring_id(t, k);
          } else {
            out.mesh.V.row(next) = D.row(g);
            out.vertex_label.row(next) << 5 + end, a, b, l;
            disk[size_t(t)][size_t(g)] = int(next++);
          }
        }
    }
    for (int t = 0; t < m; ++t) {
      // Along the sweep: the max end's disk t comes before disk t + 1, the min end's after.
      const auto& low = disk[size_t(end == 0 ? t + 1 : t)];
      const auto& high = disk[size_t(end == 0 ? t : t + 1)];
      for (int b = 0; b < nvv; ++b)
        for (int a = 0; a < nu; ++a) {
          const int quad[4] = {topo.inner_id(a, b), topo.inner_id(a + 1, b), topo.inner_id(a + 1, b + 1),
                               topo.inner_id(a, b + 1)};
          Eigen::Matrix<int, 1, 8> h;
          for (int c = 0; c < 4; ++c) {
            h[c] = low[size_t(quad[c])];
            h[4 + c] = high[size_t(quad[c])];
          }
          hexes.push_back(h);
          patch.push_back(5 + end);
          layer.push_back(end == 0 ? pad_min - t - 1 : pad_min + W + t);
        }
    }
  }
  if (next != n_vertices) throw InternalError("join_layouts: end-block vertex count");

  const Eigen::Index nh = Eigen::Index(hexes.size());
  out.mesh.H.resize(nh, 8);
  out.hex_patch.resize(nh);
  out.hex_layer.resize(nh);
  tbb::parallel_for(Eigen::Index(0), nh, [&](Eigen::Index h) {
    out.mesh.H.row(h) = hexes[size_t(h)];
    out.hex_patch[h] = patch[size_t(h)];
    out.hex_layer[h] = layer[size_t(h)];
  });
  // Volumes in parallel, summed in hex order (the same sum on any thread count).
  std::vector<double> volume(static_cast<size_t>(nh));
  tbb::parallel_for(Eigen::Index(0), nh,
                    [&](Eigen::Index h) { volume[size_t(h)] = hex_volume6(out.mesh, int(h)); });
  double total = 0;
  for (double v : volume) total += v;
  if (total < 0) {
    out.flipped = true;
    Eigen::MatrixX4i low = out.mesh.H.leftCols(4);
    out.mesh.H.leftCols(4) = out.mesh.H.rightCols(4);
    out.mesh.H.rightCols(4) = low;
  }
  for (int w : {0, W})
    for (int v : topo.boundary_corner) out.corner_vertices.push_back(w * nv + v);
  return out;
}

SweepHexes assemble_hexes(const SweepGraph& graph, const SurfaceProjector* projector, const AssembleConfig& config) {
  const std::vector<int> order = chain_order(graph);
  std::vector<SliceLayout> chain;
  chain.reserve(order.size() + 2);
  for (int v : order) chain.push_back(graph.nodes[size_t(v)]);
  return assemble_chain(std::move(chain), projector, config);
}

std::array<int, 2> sweep_end_zone_span(int n_w, int side) {
  const int zone = std::max(2, n_w / 8);
  return side == 0 ? std::array<int, 2>{0, zone - 1} : std::array<int, 2>{n_w - zone, n_w - 1};
}

SweepHexes assemble_chain(std::vector<SliceLayout> chain, const SurfaceProjector* projector,
                          const AssembleConfig& config, std::array<bool, 2> open_end) {
  // Ends carried onto the surface: asked for, and not continued by a junction.
  const std::array<bool, 2> cap = {config.cap_min && !open_end[0], config.cap_max && !open_end[1]};
  double travel[2] = {0, 0};
  int misses = 0;
  if (projector && chain.size() >= 2) {
    // A cap that does not move (the chain already ends on the surface) adds nothing.
    const double tiny = 1e-9 * (1 + mean_layout_edge(chain.front()));
    if (cap[0]) {
      CapResult c = cap_layout(chain[0], chain[1], *projector);
      travel[0] = c.mean_travel;
      misses += c.ray_misses;
      if (c.max_travel > tiny) chain.insert(chain.begin(), std::move(c.layout));
    }
    if (cap[1]) {
      CapResult c = cap_layout(chain[chain.size() - 1], chain[chain.size() - 2], *projector);
      travel[1] = c.mean_travel;
      misses += c.ray_misses;
      if (c.max_travel > tiny) chain.push_back(std::move(c.layout));
    }
  }
  if (chain.size() < 2) throw TopologyError("sweep has a single slice layout: nothing to stack into hexes");
  const int n_w = config.n_w > 0 ? config.n_w : default_layer_count(chain, config.layer_scale);
  std::vector<SliceLayout> layers = resample_layouts(chain, n_w);
  if (config.layout_smoothing > 0) {
    // Each layer is smoothed on its own (Jacobi sweeps): in parallel, the same result.
    tbb::parallel_for(size_t(0), layers.size(),
                      [&](size_t l) { smooth_layout(layers[l], config.layout_smoothing); });
    // Cap layers lie on the surface: put their interior back onto it.
    if (projector) {
      const LayoutTopology topo = layout_topology(layers.front().resolution);
      for (size_t l : {size_t(0), layers.size() - 1})
        if ((l == 0 && cap[0]) || (l + 1 == layers.size() && cap[1]))
          for (int v = 0; v < topo.vertex_count; ++v)
            layers[l].V.row(v) = projector->closest(layers[l].V.row(v).transpose()).point.transpose();
    }
  }
  // Pad an end where the cap would leave rim hexes with two faces on one
  // smooth surface (padded_end.h), if there are layers enough for it.
  std::array<bool, 2> padded = {false, false};
  std::array<double, 2> rim = {0, 0};
  const int m = layers.front().resolution.n_ring;
  // The rim angle at two cells (see end_rim_angle): a fillet below the mesh's
  // resolution is a crease there.
  const double scale = 2 * mean_layout_edge(layers[layers.size() / 2]);
  // padding_angle is meant one cell from the rim; on a smooth end the angle's
  // deficit from 180 grows with the distance it is seen at (twice at two
  // cells), a crease's does not, so the same curvature reads 180 - 2 (180 -
  // padding_angle) here (150 -> 120).
  const double threshold = 180.0 - 2.0 * (180.0 - config.padding_angle);
  std::array<std::string, 2> reason;
  std::array<bool, 2> borderline = {false, false};
  for (int end = 0; end < 2; ++end) {
    rim[size_t(end)] = end_rim_angle(layers, end, scale);
    const bool capped = projector && cap[size_t(end)];
    std::ostringstream why;
    why.precision(3);
    why << "rim angle " << rim[size_t(end)] << " deg at " << scale << " (two cells)";
    if (open_end[size_t(end)]) {
      reason[size_t(end)] = "joins a bifurcation";
      continue;
    }
    const SweepEnd style = config.ends;
    if (style == SweepEnd::padded) {
      padded[size_t(end)] = true;
      why << "; padded as requested";
    } else if (style == SweepEnd::cap) {
      why << "; capped as requested";
    } else if (!capped) {
      why << "; the end is not carried onto the surface, capped";
    } else if (rim[size_t(end)] > threshold) {
      padded[size_t(end)] = true;
      why << " > " << threshold << ": the end surface continues the wall, padded";
    } else {
      why << " <= " << threshold << ": a crease, capped";
    }
    borderline[size_t(end)] = style == SweepEnd::automatic && capped &&
                              std::abs(rim[size_t(end)] - threshold) <= config.borderline_degrees;
    const bool switched = !config.switch_ends.empty() && config.switch_ends.front()[size_t(end)];
    if (style == SweepEnd::automatic && capped && switched) {
      padded[size_t(end)] = !padded[size_t(end)];
      why << "; " << (padded[size_t(end)] ? "padded" : "capped") << " instead, to try the other style";
    }
    reason[size_t(end)] = why.str();
  }
  if (config.ends == SweepEnd::automatic)
    while ((padded[0] || padded[1]) && n_w - m * (int(padded[0]) + int(padded[1])) < m + 1) {
      // Too few layers to pad both ends: pad the worse one, or none.
      const int drop = padded[0] && padded[1] ? (rim[0] < rim[1] ? 0 : 1) : (padded[0] ? 0 : 1);
      padded[size_t(drop)] = false;
      reason[size_t(drop)] += "; too few layers to pad, capped";
    }
  SweepHexes out = join_layouts(layers, padded);
  // A bifurcation continues an open end: its corners are not base-complex corners.
  std::vector<int> corners;
  const int nv = layout_topology(layers.front().resolution).vertex_count;
  for (int v : out.corner_vertices) {
    const bool first = v < nv;
    if (!(first ? open_end[0] : open_end[1])) corners.push_back(v);
  }
  out.corner_vertices = std::move(corners);
  out.rim_angle = rim;
  out.end_reason = reason;
  for (int end = 0; end < 2; ++end)
    if (!open_end[size_t(end)]) {
      const std::array<int, 2> span = sweep_end_zone_span(out.n_w, end);
      out.end_zones.push_back(
          {end, 0, span[0], span[1], padded[size_t(end)], rim[size_t(end)], borderline[size_t(end)]});
    }
  out.sweep_length = chain_arc_length(chain).back();
  out.cap_travel[0] = travel[0];
  out.cap_travel[1] = travel[1];
  out.cap_ray_misses = misses;
  return out;
}

}  // namespace hexsweep
