#pragma once
// Sharp feature curves of a triangle surface: the creases a hex mesh of a
// CAD-like part must follow (u.off's box edges, a fandisk's ridges), so its
// boundary does not cut the corners off.
//
// A feature edge is an edge whose two triangles' normals differ by more than
// `angle_degrees`. Feature edges are chained into polylines between corners:
// vertices where the number of feature edges is not 2, or where a chain turns
// by more than `corner_degrees`. A chain without corners is a closed loop
// (first vertex repeated at the end). Chains shorter than `min_length` (noise
// on scanned surfaces) are dropped, and corners that end only dropped chains
// with them.
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

struct FeatureOptions {
  double angle_degrees = 45.0;   // normal deviation across an edge that makes it a feature
  double corner_degrees = 60.0;  // turning angle along a chain that makes a corner
  double min_length = 0.0;       // absolute; chains shorter than this are dropped
};

struct FeatureCurves {
  Eigen::MatrixX3d V;                    // the surface's vertex positions
  std::vector<std::vector<int>> chains;  // vertex ids along each chain (closed: front() == back())
  std::vector<int> corners;              // vertex ids of corners that end kept chains
  bool closed(int c) const { return chains[size_t(c)].size() > 2 && chains[size_t(c)].front() == chains[size_t(c)].back(); }
  double length(int c) const;
};

// Precondition: closed, consistently oriented, edge-manifold surface.
FeatureCurves detect_feature_curves(const SurfaceMesh& surface, const FeatureOptions& options = {});

// Closest point to p on chain c (a polyline); `distance` (optional) receives |p - point|.
Vec3 closest_on_chain(const FeatureCurves& features, int c, const Vec3& p, double* distance = nullptr);

// The same on the part of chain c from its vertex `first` to its vertex `last`
// (indices into chains[c], first < last).
Vec3 closest_on_chain_part(const FeatureCurves& features, int c, size_t first, size_t last, const Vec3& p,
                           double* distance = nullptr);

}  // namespace hexsweep
