#pragma once
// Flattening of disk slices to the plane (paper §3.2): LSCM with two pinned
// boundary vertices, checked for bijectivity, with a provably bijective
// fallback (Floater mean-value / Tutte map onto a circle).
#include <vector>

#include "slice/slice.h"

namespace hexsweep {

enum class FlattenMethod { lscm, tutte };

// Flattens one component. Non-disks are left alone (flattening "none").
// LSCM (Lévy et al. 2002, the least-squares Cauchy-Riemann residual per
// triangle in its own orthonormal frame, Eigen sparse normal equations) with
// the two boundary vertices farthest apart (a 2-pass farthest-point search in
// 3D) pinned at (0,0) and (d,0), d their 3D distance, so uv keeps the 3D scale.
// If LSCM folds (a triangle with uv area <= 0, or a self-intersecting boundary
// polygon), falls back to the mean-value map with the boundary on a circle of
// the same perimeter by arc length, then to uniform Tutte weights; all three
// are checked. uv is oriented positively (counter-clockwise triangles), so
// boundary_loops[0] runs counter-clockwise in uv. Sets uv, flattening
// ("lscm" or "tutte"), area_distortion, angle_distortion.
// `method = tutte` skips LSCM (for comparison and tests).
// Throws InternalError if no method gives a bijective map.
void flatten_component(SliceComponent& c, FlattenMethod method = FlattenMethod::lscm);

// Flattens every disk component of every level set, in parallel (TBB).
void flatten_level_sets(std::vector<LevelSet>& levels, FlattenMethod method = FlattenMethod::lscm);

// True iff every triangle has positive signed area in uv and the polygon `loop`
// is simple (no two non-adjacent edges intersect).
bool is_bijective(const Eigen::MatrixX2d& uv, const Eigen::MatrixX3i& F, const std::vector<int>& loop);

// Distortion of a map: sets area (max over triangles of max(r, 1/r), r = uv area
// share / 3D area share) and angle (3D-area-weighted mean of sigma1/sigma2 of
// the per-triangle Jacobian).
void flattening_distortion(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv,
                           double& area, double& angle);

// The inverse map: the triangle containing `p` in uv and its barycentric
// coordinates (triangle -1 if p is outside). Linear time; for occasional
// queries (bulk users should build a 2D tree).
struct UvLocation {
  int triangle = -1;
  Vec3 barycentric = Vec3::Zero();
};
UvLocation locate_uv(const SliceComponent& c, const Vec2& p);

// 3D point of a located uv point (requires loc.triangle >= 0).
Vec3 uv_to_3d(const SliceComponent& c, const UvLocation& loc);

}  // namespace hexsweep
