#include "pipeline/builtin_example.h"

#include "field/selectors.h"
#include "shapes/procedural.h"

namespace hexsweep {
namespace {

// The cap selectors reach 1e-3 past the cap plane y = 0: TetGen's Steiner
// points on a cap sit up to ~1e-6 off it, and one outside the selector would
// leave part of the cap unconstrained (`hexsweep hexmesh` and `hexsweep run`
// must sweep identically).
constexpr double kCapReach = 1e-3;

}  // namespace

SurfaceMesh builtin_example_surface() { return shapes::twisted_u_tube(); }

void builtin_example_constraints(SweepConfig& sweep) {
  if (!sweep.automatic()) return;
  Selector lo, hi;
  lo.kind = hi.kind = Selector::Kind::all;
  lo.children = {halfspace_selector({0, 1, 0}, kCapReach), halfspace_selector({1, 0, 0}, 0)};
  hi.children = {halfspace_selector({0, 1, 0}, kCapReach), halfspace_selector({-1, 0, 0}, 0)};
  lo.where = "built-in min";
  hi.where = "built-in max";
  sweep.min = {lo};
  sweep.max = {hi};
}

}  // namespace hexsweep
