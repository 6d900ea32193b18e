#include "sweep/closed_sweep.h"

#include <algorithm>
#include <limits>

#include "mesh/error.h"
#include "skeleton2d/layout_topology.h"
#include "skeleton2d/rotate_layout.h"

namespace hexsweep {

int closing_rotation(const SliceLayout& first, const SliceLayout& last) {
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int q = 0; q < 4; ++q) {
    double cost = 0;
    for (int c = 0; c < 4; ++c)
      cost += (last.boundary_corners[size_t(c)] - first.boundary_corners[size_t((c + q) % 4)]).norm();
    if (cost < best_cost) {
      best_cost = cost;
      best = q;
    }
  }
  return best;
}

SweepHexes assemble_closed_chain(std::vector<SliceLayout> chain, const AssembleConfig& config) {
  if (chain.size() < 2) throw TopologyError("a closed sweep needs at least two slice layouts");
  const LayoutResolution res = chain.front().resolution;
  const int q = closing_rotation(chain.front(), chain.back());
  SliceLayout closing = rotate_layout(chain.front(), q);
  if (!(closing.resolution == chain.back().resolution))
    throw TopologyError("the sweep closes with its layout turned by a quarter, which swaps its " +
                        std::to_string(res.n_u) + " x " + std::to_string(res.n_v) +
                        " cells: a closed sweep turned that way needs n_u = n_v");
  closing.level = chain.back().level + 1;
  closing.value = 1.0;
  chain.push_back(std::move(closing));
  SweepHexes out = assemble_chain(std::move(chain), nullptr, config, {true, true});
  if (out.n_w < 4)
    throw ConfigError("a closed sweep needs at least 4 hex layers around the loop (" + std::to_string(out.n_w) + " given)");
  const int nv = layout_topology(out.layers.front().resolution).vertex_count;
  const Eigen::Index n_all = out.mesh.V.rows();
  if (out.padded[0] || out.padded[1] || n_all != Eigen::Index(out.n_w + 1) * nv)
    throw InternalError("closed sweep: unexpected end blocks in the open chain");
  // Last layer, vertex v (renumbered layout) = first layer, vertex ids[v].
  const std::vector<int> ids = rotated_vertex_ids(res, q);
  const Eigen::Index last = Eigen::Index(out.n_w) * nv;
  for (int v = 0; v < nv; ++v)
    out.mesh.V.row(ids[size_t(v)]) = 0.5 * (out.mesh.V.row(ids[size_t(v)]) + out.mesh.V.row(last + v));
  for (Eigen::Index h = 0; h < out.mesh.H.rows(); ++h)
    for (int k = 0; k < 8; ++k)
      if (out.mesh.H(h, k) >= last) out.mesh.H(h, k) = ids[size_t(out.mesh.H(h, k) - last)];
  out.mesh.V.conservativeResize(last, 3);
  out.vertex_label.conservativeResize(last, 4);
  std::vector<int> corners;
  for (int v : out.corner_vertices)
    if (v < last) corners.push_back(v);
  out.corner_vertices = std::move(corners);
  // The cut, and the layer halfway round: a block that closed on itself would
  // have its first and last grid layers on the same vertices, so its faces
  // along the sweep would have coincident corners, which the multipatch
  // interface rules (block faces identified by their corners) cannot express.
  const Eigen::MatrixX4i quads = layout_topology(res).quads;
  const int half = std::max(1, out.n_w / 2);
  out.seam_faces.resize(2 * quads.rows(), 4);
  out.seam_faces.topRows(quads.rows()) = quads;
  out.seam_faces.bottomRows(quads.rows()) = quads.array() + half * nv;
  out.closed = true;
  out.seam_rotation = q;
  out.end_reason = {"closed: the cut", "closed: the cut"};
  return out;
}

}  // namespace hexsweep
