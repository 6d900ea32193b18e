#include "sweep/closed_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/error.h"
#include "skeleton2d/layout_topology.h"
#include "skeleton2d/rotate_layout.h"
#include "sweep/layer_sampling.h"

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
  // The corners are carried slice by slice around the loop and come back a
  // little off where they started: the last layout meets the renumbered first
  // one turned by some amount t (beyond the step between consecutive slices).
  // Joined directly, one hex layer would take all of that twist; instead the
  // last layouts within about t / 0.3 cells of the end are left out, so the
  // resampled layers blend it in over several layers (each shearing by at
  // most about 0.3 of a cell).
  {
    const double h = mean_layout_edge(chain.front());
    std::vector<double> steps;
    for (size_t i = 1; i < chain.size(); ++i) steps.push_back(layout_distance(chain[i - 1], chain[i]));
    std::nth_element(steps.begin(), steps.begin() + long(steps.size() / 2), steps.end());
    const double step = steps[steps.size() / 2];
    const double close = layout_distance(chain.back(), closing);
    const double twist = std::sqrt(std::max(0.0, close * close - step * step));
    const double span = std::ceil(twist / (0.3 * h)) * h * std::max(0.1, config.layer_scale);
    double dropped = 0;
    while (chain.size() > std::max<size_t>(3, chain.size() / 2 + 1) && dropped < span) {
      dropped += layout_distance(chain[chain.size() - 2], chain.back());
      chain.pop_back();
    }
  }
  chain.push_back(std::move(closing));
  SweepHexes out = assemble_chain(std::move(chain), nullptr, config, {true, true});
  if (out.n_w < 6)
    throw ConfigError("a closed sweep needs at least 6 hex layers around the loop (" + std::to_string(out.n_w) + " given)");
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
  // The cut and the layers a third and two thirds round: a block that closed
  // on itself would have its first and last grid layers on the same vertices
  // (faces with coincident corners), and with two seams the two halves of a
  // ring would share both end cross-sections, so two block edges would join
  // the same two corners, which MFEM's NURBS topology (edges identified by
  // their end vertices) cannot hold.
  const Eigen::MatrixX4i quads = layout_topology(res).quads;
  out.seam_faces.resize(3 * quads.rows(), 4);
  for (int s = 0; s < 3; ++s) {
    const int layer = (s * out.n_w) / 3;
    out.seam_faces.middleRows(s * quads.rows(), quads.rows()) = quads.array() + layer * nv;
  }
  out.closed = true;
  out.seam_rotation = q;
  out.end_reason = {"closed: the cut", "closed: the cut"};
  return out;
}

}  // namespace hexsweep
