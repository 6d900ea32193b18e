#pragma once
// Shear along the sweep: how far the hex edges that run along the sweep (node k
// to node k + 4 of a sweep hex) lean away from the normal of the slice they
// leave (the hex's bottom face). Consecutive layouts that rotate or slide
// against each other show up here before they show up in the scaled
// Jacobian. 0 degrees: the edge is orthogonal to the slice.
//
//   SweepShear sweep_shear(mesh, hex_layer, n_layers)
//     mesh:      hexes with nodes 0-3 on one layer and 4-7 on the next
//                (join_layouts' contract);
//     hex_layer: layer per hex (SweepHexes::hex_layer), n_layers layers.
//   Returns the mean and maximum angle over all sweep edges and the mean per
//   layer (the scaled Jacobian per layer follows from HexStageResult's
//   scaled_jacobian and hex_layer).
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

struct SweepShear {
  double mean_deg = 0, max_deg = 0;
  std::vector<double> layer_mean_deg;  // per layer
};

SweepShear sweep_shear(const HexMesh& mesh, const Eigen::VectorXi& hex_layer, int n_layers);

}  // namespace hexsweep
