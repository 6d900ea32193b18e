#pragma once
// Test helper: a clamped knot vector on [0, 1] of degree p with the given
// interior knots (sorted, repeated for multiplicity).
#include <vector>

#include "spline/multipatch.h"

namespace hexsweep::test {

inline KnotVector knots(int p, const std::vector<double>& interior) {
  KnotVector kv;
  kv.degree = p;
  for (int i = 0; i <= p; ++i) kv.knots.push_back(0);
  for (double t : interior) kv.knots.push_back(t);
  for (int i = 0; i <= p; ++i) kv.knots.push_back(1);
  return kv;
}

}  // namespace hexsweep::test
