#pragma once
// Point location in the flattened domain of a slice: uv point -> triangle and
// barycentric coordinates -> 3D point on the slice (the inverse flattening).
//
//   UvLocator loc(slice);  Vec3 X = loc.to_3d(uv);
//   Points outside every triangle (round-off at the boundary) use the nearest
//   triangle with clamped barycentrics.
#include <vector>

#include "slice/slice.h"

namespace hexsweep {

class UvLocator {
 public:
  explicit UvLocator(const SliceComponent& slice);
  // Triangle containing x (or nearest), barycentrics in *bary.
  int locate(const Vec2& x, Eigen::Vector3d* bary) const;
  Vec3 to_3d(const Vec2& x) const;

 private:
  const SliceComponent* s_;
  Vec2 lo_ = Vec2::Zero();
  double h_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, items_;
  bool bary_of(int f, const Vec2& x, Eigen::Vector3d& l) const;
};

}  // namespace hexsweep
