#pragma once
// How each vertex of a hex mesh may move while the mesh is improved: the rule
// shared by the local optimiser (optimize_hex_mesh.h) and the global
// untangler (untangle_hex_mesh.h).
//
//  - fixed:   stays;
//  - free:    anywhere (interior vertices);
//  - surface: slides on the input surface (tangent plane of the hex boundary,
//             then the closest point on the surface);
//  - curve:   slides along its curve: an input feature chain it was snapped on
//             (closest point on the chain), or the mesh curve through its two
//             curve neighbours (tangent line, then back onto the surface when
//             on the boundary).
// The rule reads the current positions of `mesh`, so directions follow the
// mesh as it moves.
#include <array>
#include <vector>

#include "geometry/feature_curves.h"
#include "geometry/surface_projector.h"
#include "optimize/hex_structure.h"
#include "optimize/snap_features.h"

namespace hexsweep {

class VertexMotion {
 public:
  // Preconditions: s = hex_structure(mesh) (mobility possibly changed by the
  // caller); `snap` from snap_to_features on the same mesh, or nullptr;
  // `features` the curves `snap` refers to. projector nullptr: boundary
  // vertices that are not free stay where they are.
  VertexMotion(const HexMesh& mesh, const HexStructure& s, const SurfaceProjector* projector,
               const FeatureCurves* features = nullptr, const FeatureSnap* snap = nullptr);

  VertexMobility mobility(int v) const { return s_.mobility[size_t(v)]; }
  bool on_boundary(int v) const { return !s_.boundary_neighbours[size_t(v)].empty(); }
  int feature_chain(int v) const { return snap_ ? snap_->vertex_chain[size_t(v)] : -1; }

  // Unit tangent of v's curve (its two curve neighbours), zero if degenerate.
  Vec3 curve_tangent(int v) const;
  // Unit outward normal of the hex boundary at v (mean of its boundary quads).
  Vec3 boundary_normal(int v) const;
  // Where v may go when asked to go to p.
  Vec3 constrain(int v, const Vec3& p) const;
  // An orthonormal basis of v's first-order motion at its current position:
  // 3 directions (free), 2 (surface: tangent plane), 1 (curve), 0 (fixed).
  // `interior_curves_free`: interior curve vertices count as free.
  int motion_basis(int v, std::array<Vec3, 3>& basis, bool interior_curves_free) const;

 private:
  const HexMesh& mesh_;
  const HexStructure& s_;
  const SurfaceProjector* projector_;
  const FeatureCurves* features_;
  const FeatureSnap* snap_;
  std::vector<std::vector<int>> boundary_quads_of_;  // per vertex
};

}  // namespace hexsweep
