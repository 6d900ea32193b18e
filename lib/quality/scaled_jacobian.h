#pragma once
// Hex element quality as Verdict defines it (DESIGN.md, "Definitions").
#include <array>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// Verdict's hex scaled Jacobian of the 8 VTK-ordered corners: range [-1, 1],
// <= 0 means inverted or degenerate. Equal to Verdict / vtkMeshQuality
// (HexScaledJacobian) except on hexes with a zero-length frame edge (squared
// length <= 1e-30), where Verdict returns 1e30 and we return 0 (degenerate).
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
// Bin k holds values in (edge_k, edge_k+1], the first bin also its lower edge, so
// the default first bin [-1, 0] counts exactly the inverted/degenerate elements;
// values outside [edge_0, edge_last] go to the nearest end bin. Throws
// ConfigError if the edges do not increase.
QualitySummary summarize_quality(const Eigen::VectorXd& values, std::vector<double> bin_edges = {});

}  // namespace hexsweep
