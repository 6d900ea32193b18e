#pragma once
// Closest-point queries against a triangle surface (CGAL AABB tree behind a
// plain interface, so CGAL headers stay in one .cpp).
//
// Used wherever a point must land on, or be measured against, the input
// surface: hex boundary projection, spline surface deviation.
#include <memory>

#include "mesh/meshes.h"

namespace hexsweep {

struct SurfacePoint {
  Vec3 point;            // closest point on the surface
  int triangle = -1;     // triangle containing it
  double distance = 0;   // Euclidean distance from the query
};

class SurfaceProjector {
 public:
  // Precondition: surface has at least one non-degenerate triangle.
  explicit SurfaceProjector(const SurfaceMesh& surface);
  ~SurfaceProjector();
  SurfaceProjector(SurfaceProjector&&) noexcept;
  SurfaceProjector& operator=(SurfaceProjector&&) noexcept;

  // Thread-safe (const queries on a built tree).
  SurfacePoint closest(const Vec3& query) const;
  double squared_distance(const Vec3& query) const;

  const SurfaceMesh& surface() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexsweep
