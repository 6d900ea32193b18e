#pragma once
// Hex element quality as Verdict defines it (DESIGN.md, "Definitions").
#include <array>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// Verdict's hex scaled Jacobian of the 8 VTK-ordered corners: range [-1, 1],
// <= 0 means inverted or degenerate.
double hex_scaled_jacobian(const std::array<Vec3, 8>& corners);

// Per-hex scaled Jacobian (parallel over hexes).
Eigen::VectorXd scaled_jacobians(const HexMesh& mesh);

struct QualitySummary {
  double min = 0, mean = 0;
  int inverted = 0;                 // elements with value <= 0
  std::vector<double> bin_edges;    // histogram edges, e.g. -1, 0, 0.1, ..., 1
  std::vector<int> histogram;       // counts per bin
  std::vector<int> worst;           // ids of up to 10 worst elements
};

// Summary of per-element values with the given bin edges (default: -1, 0, 0.1, ..., 1).
QualitySummary summarize_quality(const Eigen::VectorXd& values, std::vector<double> bin_edges = {});

}  // namespace hexsweep
