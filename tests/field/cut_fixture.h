#pragma once
// A cut disk as the config parser would build it (field/sweep_config.h), for
// the tests of the cut tet mesh (tests/field) and of closed sweeps (tests/sweep).
#include "field/sweep_config.h"

namespace hexsweep::testing {

inline Cut cut_at(const Vec3& point, const Vec3& normal, double radius) {
  Cut c;
  c.point = point;
  c.normal = normal.normalized();
  c.radius = radius;
  c.where = "cuts[0]";
  return c;
}

}  // namespace hexsweep::testing
