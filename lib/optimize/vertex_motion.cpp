#include "optimize/vertex_motion.h"

namespace hexsweep {

VertexMotion::VertexMotion(const HexMesh& mesh, const HexStructure& s, const SurfaceProjector* projector,
                           const FeatureCurves* features, const FeatureSnap* snap)
    : mesh_(mesh),
      s_(s),
      projector_(projector),
      features_(features),
      snap_(snap && !snap->vertex_chain.empty() ? snap : nullptr),
      boundary_quads_of_(size_t(mesh.V.rows())) {
  for (int q = 0; q < s.boundary_quads.rows(); ++q)
    for (int c = 0; c < 4; ++c) boundary_quads_of_[size_t(s.boundary_quads(q, c))].push_back(q);
}

Vec3 VertexMotion::curve_tangent(int v) const {
  const auto& nb = s_.curve_neighbours[size_t(v)];
  const Vec3 t = (mesh_.V.row(nb[1]) - mesh_.V.row(nb[0])).transpose();
  const double n = t.norm();
  return n > 0 ? Vec3(t / n) : Vec3::Zero();
}

Vec3 VertexMotion::boundary_normal(int v) const {
  Vec3 n = Vec3::Zero();
  for (int q : boundary_quads_of_[size_t(v)]) {
    const Vec3 p0 = mesh_.V.row(s_.boundary_quads(q, 0)), p1 = mesh_.V.row(s_.boundary_quads(q, 1));
    const Vec3 p2 = mesh_.V.row(s_.boundary_quads(q, 2)), p3 = mesh_.V.row(s_.boundary_quads(q, 3));
    n += (p2 - p0).cross(p3 - p1);
  }
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::UnitZ();
}

Vec3 VertexMotion::constrain(int v, const Vec3& p) const {
  const Vec3 cur = mesh_.V.row(v).transpose();
  switch (s_.mobility[size_t(v)]) {
    case VertexMobility::fixed:
      return cur;
    case VertexMobility::free:
      return p;
    case VertexMobility::surface:
      return projector_ ? projector_->closest(p).point : cur;
    case VertexMobility::curve: {
      if (feature_chain(v) >= 0) return closest_on_chain(*features_, feature_chain(v), p);
      const Vec3 t = curve_tangent(v);
      const Vec3 q = cur + (p - cur).dot(t) * t;
      if (!on_boundary(v)) return q;
      return projector_ ? projector_->closest(q).point : cur;
    }
  }
  return cur;
}

int VertexMotion::motion_basis(int v, std::array<Vec3, 3>& basis, bool interior_curves_free) const {
  VertexMobility m = s_.mobility[size_t(v)];
  if (m == VertexMobility::curve && interior_curves_free && !on_boundary(v)) m = VertexMobility::free;
  if (!projector_ && on_boundary(v) && m != VertexMobility::free) return 0;
  switch (m) {
    case VertexMobility::free:
      basis = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
      return 3;
    case VertexMobility::surface: {
      const Vec3 n = boundary_normal(v);
      basis[0] = n.unitOrthogonal();
      basis[1] = n.cross(basis[0]);
      return 2;
    }
    case VertexMobility::curve: {
      Vec3 t = curve_tangent(v);
      if (feature_chain(v) >= 0) {
        // The chain's own direction at v: its closest points a little either side.
        const Vec3 cur = mesh_.V.row(v).transpose();
        const double h = 1e-3 * (mesh_.V.row(s_.curve_neighbours[size_t(v)][0]) - mesh_.V.row(v)).norm();
        const Vec3 d = closest_on_chain(*features_, feature_chain(v), cur + h * t) -
                       closest_on_chain(*features_, feature_chain(v), cur - h * t);
        if (d.norm() > 0) t = d.normalized();
      }
      if (!(t.norm() > 0)) return 0;
      basis[0] = t;
      return 1;
    }
    case VertexMobility::fixed:
      return 0;
  }
  return 0;
}

}  // namespace hexsweep
