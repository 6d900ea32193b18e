#include "geometry/surface_projector.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <vector>

namespace hexsweep {
namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
}  // namespace

struct SurfaceProjector::Impl {
  SurfaceMesh surface;
  std::vector<Triangle> triangles;
  Tree tree;
};

SurfaceProjector::SurfaceProjector(const SurfaceMesh& surface) : impl_(std::make_unique<Impl>()) {
  impl_->surface = surface;
  auto P = [&](int v) { return Point(surface.V(v, 0), surface.V(v, 1), surface.V(v, 2)); };
  impl_->triangles.reserve(size_t(surface.F.rows()));
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f)
    impl_->triangles.emplace_back(P(surface.F(f, 0)), P(surface.F(f, 1)), P(surface.F(f, 2)));
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

SurfaceProjector::~SurfaceProjector() = default;
SurfaceProjector::SurfaceProjector(SurfaceProjector&&) noexcept = default;
SurfaceProjector& SurfaceProjector::operator=(SurfaceProjector&&) noexcept = default;

SurfacePoint SurfaceProjector::closest(const Vec3& q) const {
  const Point query(q.x(), q.y(), q.z());
  const auto hit = impl_->tree.closest_point_and_primitive(query);
  SurfacePoint r;
  r.point = Vec3(hit.first.x(), hit.first.y(), hit.first.z());
  r.triangle = int(hit.second - impl_->triangles.cbegin());
  r.distance = (r.point - q).norm();
  return r;
}

double SurfaceProjector::squared_distance(const Vec3& q) const {
  return impl_->tree.squared_distance(Point(q.x(), q.y(), q.z()));
}

const SurfaceMesh& SurfaceProjector::surface() const { return impl_->surface; }

}  // namespace hexsweep
