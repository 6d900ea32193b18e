#include "sweep/closed_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/error.h"
#include "skeleton2d/layout_topology.h"
#include "skeleton2d/rotate_layout.h"
#include "sweep/layer_sampling.h"

namespace hexsweep {

int closing_rotation(const std::array<Vec3, 4>& first, const std::array<Vec3, 4>& last) {
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int q = 0; q < 4; ++q) {
    double cost = 0;
    for (int c = 0; c < 4; ++c) cost += (last[size_t(c)] - first[size_t((c + q) % 4)]).norm();
    if (cost < best_cost) {
      best_cost = cost;
      best = q;
    }
  }
  return best;
}

void append_closing_layout(std::vector<SliceLayout>& chain, SliceLayout closing,
                           const AssembleConfig& config) {
  if (chain.size() < 2) throw TopologyError("a closed sweep needs at least two slice layouts");
  if (!(closing.resolution == chain.back().resolution))
    throw InternalError("append_closing_layout: the closing layout has another resolution");
  closing.level = chain.back().level + 1;
  closing.value = 1.0;
  const double h = mean_layout_edge(closing);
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
  chain.push_back(std::move(closing));
}

std::vector<int> merge_vertices(SweepHexes& s, const std::vector<int>& from, const std::vector<int>& to) {
  const Eigen::Index n = s.mesh.V.rows();
  if (from.size() != to.size()) throw InternalError("merge_vertices: from and to differ in size");
  std::vector<int> target(size_t(n), -1);  // from -> to
  for (size_t k = 0; k < from.size(); ++k) {
    if (from[k] < 0 || from[k] >= n || to[k] < 0 || to[k] >= n || target[size_t(from[k])] >= 0)
      throw InternalError("merge_vertices: bad vertex ids");
    target[size_t(from[k])] = to[k];
    s.mesh.V.row(to[k]) = 0.5 * (s.mesh.V.row(to[k]) + s.mesh.V.row(from[k]));
  }
  for (int t : to)
    if (target[size_t(t)] >= 0) throw InternalError("merge_vertices: a vertex is merged both ways");
  std::vector<int> new_id(size_t(n), -1);
  int next = 0;
  for (Eigen::Index v = 0; v < n; ++v)
    if (target[size_t(v)] < 0) new_id[size_t(v)] = next++;
  for (Eigen::Index v = 0; v < n; ++v)
    if (target[size_t(v)] < 0 && new_id[size_t(v)] != v) {
      s.mesh.V.row(new_id[size_t(v)]) = s.mesh.V.row(v);
      s.vertex_label.row(new_id[size_t(v)]) = s.vertex_label.row(v);
    }
  s.mesh.V.conservativeResize(next, 3);
  s.vertex_label.conservativeResize(next, 4);
  for (Eigen::Index h = 0; h < s.mesh.H.rows(); ++h)
    for (int k = 0; k < 8; ++k) {
      int v = s.mesh.H(h, k);
      if (target[size_t(v)] >= 0) v = target[size_t(v)];
      s.mesh.H(h, k) = new_id[size_t(v)];
    }
  std::vector<int> corners;
  for (int v : s.corner_vertices)
    if (new_id[size_t(v)] >= 0) corners.push_back(new_id[size_t(v)]);
  s.corner_vertices = std::move(corners);
  for (Eigen::Index q = 0; q < s.seam_faces.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      int v = s.seam_faces(q, k);
      if (target[size_t(v)] >= 0) v = target[size_t(v)];
      s.seam_faces(q, k) = new_id[size_t(v)];
    }
  return new_id;
}

SweepHexes assemble_closed_chain(std::vector<SliceLayout> chain, const AssembleConfig& config) {
  if (chain.size() < 2) throw TopologyError("a closed sweep needs at least two slice layouts");
  const LayoutResolution res = chain.front().resolution;
  const int q = closing_rotation(chain.front().boundary_corners, chain.back().boundary_corners);
  SliceLayout closing = rotate_layout(chain.front(), q);
  if (!(closing.resolution == chain.back().resolution))
    throw TopologyError("the sweep closes with its layout turned by a quarter, which swaps its " +
                        std::to_string(res.n_u) + " x " + std::to_string(res.n_v) +
                        " cells: a closed sweep turned that way needs n_u = n_v");
  append_closing_layout(chain, std::move(closing), config);
  SweepHexes out = assemble_chain(std::move(chain), nullptr, config, {true, true});
  if (out.n_w < 6)
    throw ConfigError("a closed sweep needs at least 6 hex layers around the loop (" + std::to_string(out.n_w) + " given)");
  const int nv = layout_topology(out.layers.front().resolution).vertex_count;
  const Eigen::Index n_all = out.mesh.V.rows();
  if (out.padded[0] || out.padded[1] || n_all != Eigen::Index(out.n_w + 1) * nv)
    throw InternalError("closed sweep: unexpected end blocks in the open chain");
  // Last layer, vertex v (renumbered layout) = first layer, vertex ids[v].
  const std::vector<int> ids = rotated_vertex_ids(res, q);
  const int last = out.n_w * nv;
  std::vector<int> from(static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v) from[size_t(v)] = last + v;
  merge_vertices(out, from, ids);  // (the last layer is the tail: no other id moves)
  // The cut and the layers a third and two thirds round (closed_sweep.h).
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
