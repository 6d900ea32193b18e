#pragma once
// Multipatch trivariate B-spline / NURBS volumes: the contract between fitting
// (lib/spline), certification and the exporters (iga_export/).
#include <array>
#include <string>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep {

// Clamped (open) knot vector: the first and last knots repeat degree+1 times.
struct KnotVector {
  int degree = 0;
  std::vector<double> knots;  // non-decreasing, size = number of basis functions + degree + 1
  int size() const { return int(knots.size()) - degree - 1; }  // number of basis functions
};

// Tensor-product volume x(u,v,w) = sum_ijk N_i(u) N_j(v) N_k(w) P_ijk (rational when
// weights are given). Control point (i,j,k) is row i + n_u * (j + n_v * k): u runs
// fastest, as in G+Smo's `coefs` and MFEM/GeoPDEs control nets.
struct SplineVolume {
  std::array<KnotVector, 3> basis;  // directions u, v, w
  Eigen::MatrixX3d control_points;  // n_u * n_v * n_w rows
  Eigen::VectorXd weights;          // empty: polynomial B-spline (all weights 1)
  bool rational() const { return weights.size() > 0; }
  int count(int dir) const { return basis[size_t(dir)].size(); }
  int index(int i, int j, int k) const { return i + count(0) * (j + count(1) * k); }
};

// Sides of the parameter cube, 0-based, in G+Smo's order (G+Smo's side id is side + 1):
// 0 west u=0, 1 east u=1, 2 south v=0, 3 north v=1, 4 front w=0, 5 back w=1.
enum PatchSide : int { side_u0 = 0, side_u1 = 1, side_v0 = 2, side_v1 = 3, side_w0 = 4, side_w1 = 5 };
inline int side_direction(int side) { return side / 2; }
inline bool side_is_max(int side) { return side % 2 == 1; }

// A face shared by two patches. Parameter direction d of patch a corresponds to
// direction `direction_map[d]` of patch b, running the same way when
// `direction_same[d]` is true (G+Smo's boundaryInterface dirMap/dirOrientation
// over all three directions; the normal direction maps to b's normal direction).
struct PatchInterface {
  int patch_a = -1, side_a = -1;
  int patch_b = -1, side_b = -1;
  std::array<int, 3> direction_map{{0, 1, 2}};
  std::array<bool, 3> direction_same{{true, true, true}};
};

// A patch face on the outer boundary of the multipatch.
struct PatchBoundary {
  int patch = -1, side = -1;
};

// What certification and measurement found for one patch (never filled with
// guesses: `status` is "certified" only when the Bernstein bound proved det J > 0).
struct PatchQuality {
  std::string status = "unchecked";  // "certified", "negative", "undecided", "unchecked"
  double min_det_bound = 0;          // lower bound of det J over the patch (from Bernstein coefficients)
  double scaled_jacobian_min = 0;    // sampled at Gauss points
  double scaled_jacobian_mean = 0;
  double deviation_max_rel = 0;      // surface deviation of outer faces / bbox diagonal (-1: no outer face)
  double deviation_rms_rel = 0;
  std::string remedy = "none";       // what the fitter changed to make the patch valid
  Vec3 negative_point = Vec3::Zero();  // a parameter point (u,v,w) with det J <= 0 when status is "negative"
};

struct Multipatch {
  std::vector<SplineVolume> patches;
  std::vector<PatchInterface> interfaces;
  std::vector<PatchBoundary> boundary;
  std::vector<PatchQuality> quality;  // empty or one per patch
};

}  // namespace hexsweep
