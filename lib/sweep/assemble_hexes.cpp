#include "sweep/assemble_hexes.h"

#include "mesh/error.h"
#include "sweep/layer_sampling.h"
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

SweepHexes join_layouts(const std::vector<SliceLayout>& layers) {
  if (layers.size() < 2) throw InternalError("join_layouts: need at least two layouts");
  const LayoutTopology topo = layout_topology(layers.front().resolution);
  const int nv = topo.vertex_count, nq = int(topo.quads.rows()), nl = int(layers.size());
  SweepHexes out;
  out.layers = layers;
  out.n_w = nl - 1;
  out.mesh.V.resize(Eigen::Index(nl) * nv, 3);
  out.vertex_label.resize(Eigen::Index(nl) * nv, 4);
  for (int l = 0; l < nl; ++l) {
    if (!(layers[size_t(l)].resolution == topo.resolution) || layers[size_t(l)].V.rows() != nv)
      throw ConfigError("slice layouts of one sweep must share one resolution");
    out.mesh.V.middleRows(Eigen::Index(l) * nv, nv) = layers[size_t(l)].V;
    out.vertex_label.middleRows(Eigen::Index(l) * nv, nv).leftCols(3) = topo.vertex_label;
    out.vertex_label.middleRows(Eigen::Index(l) * nv, nv).col(3).setConstant(l);
  }
  const Eigen::Index nh = Eigen::Index(nl - 1) * nq;
  out.mesh.H.resize(nh, 8);
  out.hex_patch.resize(nh);
  out.hex_layer.resize(nh);
  for (int l = 0; l + 1 < nl; ++l)
    for (int q = 0; q < nq; ++q) {
      const Eigen::Index h = Eigen::Index(l) * nq + q;
      for (int c = 0; c < 4; ++c) {
        out.mesh.H(h, c) = l * nv + topo.quads(q, c);
        out.mesh.H(h, 4 + c) = (l + 1) * nv + topo.quads(q, c);
      }
      out.hex_patch[h] = topo.quad_patch[q];
      out.hex_layer[h] = l;
    }
  double total = 0;
  for (Eigen::Index h = 0; h < nh; ++h) total += hex_volume6(out.mesh, int(h));
  if (total < 0) {
    out.flipped = true;
    Eigen::MatrixX4i low = out.mesh.H.leftCols(4);
    out.mesh.H.leftCols(4) = out.mesh.H.rightCols(4);
    out.mesh.H.rightCols(4) = low;
  }
  return out;
}

SweepHexes assemble_hexes(const SweepGraph& graph, const SurfaceProjector* projector, const AssembleConfig& config) {
  const std::vector<int> order = chain_order(graph);
  std::vector<SliceLayout> chain;
  chain.reserve(order.size() + 2);
  for (int v : order) chain.push_back(graph.nodes[size_t(v)]);
  double travel[2] = {0, 0};
  int misses = 0;
  if (projector && chain.size() >= 2) {
    // A cap that does not move (the chain already ends on the surface) adds nothing.
    const double tiny = 1e-9 * (1 + mean_layout_edge(chain.front()));
    if (config.cap_min) {
      CapResult c = cap_layout(chain[0], chain[1], *projector);
      travel[0] = c.mean_travel;
      misses += c.ray_misses;
      if (c.max_travel > tiny) chain.insert(chain.begin(), std::move(c.layout));
    }
    if (config.cap_max) {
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
    for (size_t l = 0; l < layers.size(); ++l) smooth_layout(layers[l], config.layout_smoothing);
    // Cap layers lie on the surface: put their interior back onto it.
    if (projector) {
      const LayoutTopology topo = layout_topology(layers.front().resolution);
      for (size_t l : {size_t(0), layers.size() - 1})
        if ((l == 0 && config.cap_min) || (l + 1 == layers.size() && config.cap_max))
          for (int v = 0; v < topo.vertex_count; ++v)
            layers[l].V.row(v) = projector->closest(layers[l].V.row(v).transpose()).point.transpose();
    }
  }
  SweepHexes out = join_layouts(layers);
  out.sweep_length = chain_arc_length(chain).back();
  out.cap_travel[0] = travel[0];
  out.cap_travel[1] = travel[1];
  out.cap_ray_misses = misses;
  return out;
}

}  // namespace hexsweep
