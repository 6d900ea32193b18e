#pragma once
// Selector factories for sweep constraints built in code (the built-in
// example, tests, benches) rather than read from JSON.
#include <utility>
#include <vector>

#include "field/sweep_config.h"

namespace hexsweep {

// The surface points x with n.x <= offset, n = normal / |normal| (offset is
// taken as given, so pass a unit normal when offset is a distance).
inline Selector halfspace_selector(const Vec3& normal, double offset) {
  Selector s;
  s.kind = Selector::Kind::halfspace;
  s.normal = normal.normalized();
  s.offset = offset;
  return s;
}

// The points every child selects.
inline Selector all_selector(std::vector<Selector> children) {
  Selector s;
  s.kind = Selector::Kind::all;
  s.children = std::move(children);
  return s;
}

}  // namespace hexsweep
