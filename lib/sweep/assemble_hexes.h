#pragma once
// Hex assembly of a bifurcation-free sweep (paper §6): choose n_W + 1 layouts
// by arc length, carry the ends onto the surface (sweep_caps.h), and join quad k
// of layer l with quad k of layer l + 1 into hex (nodes 0-3 on layer l, 4-7 on
// layer l + 1), which the SliceLayout contract makes positively oriented.
#include <vector>

#include "geometry/surface_projector.h"
#include "sweep/sweep_graph.h"

namespace hexsweep {

struct AssembleConfig {
  int n_w = 0;              // hex layers along the sweep; 0: from arc length (below)
  double layer_scale = 1.0; // with n_w = 0: layer thickness / mean in-slice edge length
  bool cap_min = true;      // carry the first layout onto the surface before it
  bool cap_max = true;      // carry the last layout onto the surface beyond it
  int layout_smoothing = 30;  // in-slice Laplacian sweeps per layer (smooth_layout.h); 0: off
};

struct SweepHexes {
  HexMesh mesh;
  Eigen::VectorXi hex_patch;      // layout patch (0 = inner quad Q, 1..4 ring) per hex
  Eigen::VectorXi hex_layer;      // layer 0..n_w-1 along the sweep per hex
  Eigen::MatrixX4i vertex_label;  // (patch, i, j, layer) per vertex (layout labels + layer)
  std::vector<SliceLayout> layers;  // the n_w + 1 layouts that were joined
  int n_w = 0;
  double sweep_length = 0;        // arc length of the capped chain
  double cap_travel[2] = {0, 0};  // mean distance the end layouts were carried (min, max)
  int cap_ray_misses = 0;
  bool flipped = false;           // true if the layouts were clockwise (node order was fixed)
};

// Joins consecutive layouts of one numbering into hexes. If the stack is
// negatively oriented overall (layouts clockwise with respect to the sweep,
// against the contract) node rows 0-3 and 4-7 are swapped and `flipped` is set.
// Preconditions: at least two layouts, one resolution.
SweepHexes join_layouts(const std::vector<SliceLayout>& layers);

// The whole assembly from the layout graph. `projector` (the input surface) is
// needed for caps; pass nullptr to join the chain as it is. Throws TopologyError
// for a branching graph (bifurcations come later).
SweepHexes assemble_hexes(const SweepGraph& graph, const SurfaceProjector* projector,
                          const AssembleConfig& config = {});

}  // namespace hexsweep
