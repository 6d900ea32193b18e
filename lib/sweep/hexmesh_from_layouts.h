#pragma once
// Stages 9-11 of the pipeline on their own: slice layouts -> capped hex mesh ->
// smoothed and optimised mesh -> quality, base complex and fidelity. The full
// pipeline (hexmesh_pipeline.h) calls this after computing the layouts; tests
// call it with analytic layouts.
#include <string>
#include <vector>

#include "geometry/surface_projector.h"
#include "optimize/optimize_hex_mesh.h"
#include "quality/base_complex.h"
#include "quality/hex_aspect.h"
#include "quality/scaled_jacobian.h"
#include "sweep/assemble_hexes.h"
#include "sweep/hex_fidelity.h"
#include "sweep/sweep_shear.h"

namespace hexsweep {

struct HexStageConfig {
  AssembleConfig assemble;
  OptimizeConfig optimize;
  bool optimize_mesh = true;
  // Sharp input creases the hex boundary is snapped onto (geometry/feature_curves.h,
  // optimize/snap_features.h): normal deviation in degrees (0: no snapping) and
  // the shortest chain kept, relative to the bounding-box diagonal.
  double feature_angle = 45.0;
  double feature_min_length = 0.02;
};

struct HexStageResult {
  SweepHexes sweep;          // as assembled (before optimisation): labels, layers, caps
  HexMesh mesh;              // final (optimised) mesh
  OptimizeResult optimization;
  int feature_chains = 0, feature_corners = 0;  // detected on the input (snapping: see optimization)
  Eigen::VectorXd scaled_jacobian;  // per hex, lib/quality (Verdict)
  QualitySummary quality;
  // Hexes valid at their corners whose trilinear det J is not proven positive
  // inside (quality/trilinear_jacobian.h): their patches cannot be certified.
  std::vector<int> folded_inside;
  BaseComplex base_complex;
  HexFidelity fidelity;
  AspectSummary aspect;      // Verdict hex aspect ratio (quality/hex_aspect.h)
  SweepShear shear;          // lean of the sweep edges, overall and per layer (sweep_shear.h)
  double seconds_assemble = 0, seconds_optimize = 0, seconds_quality = 0;
};

// Preconditions: `surface` closed and outward oriented, `projector` built on it,
// graph layouts on that surface's interior slices (SliceLayout contract).
HexStageResult hexmesh_from_layouts(const SweepGraph& graph, const SurfaceMesh& surface,
                                    const SurfaceProjector& projector, const HexStageConfig& config = {});

// Stages 10-11 on an assembled mesh (hexmesh_from_layouts after assembly; the
// branching sweep assembles its own): snapping and optimisation, quality,
// base complex, fidelity, shape figures.
HexStageResult finish_hex_stage(SweepHexes sweep, double seconds_assemble, const SurfaceMesh& surface,
                                const SurfaceProjector& projector, const HexStageConfig& config = {});

// One line saying how many hexes are inverted and where along the sweep, e.g.
// "98 inverted hexes, in layers 0-6 and 64-65 of 66 (min end, max end)";
// empty when none is.
std::string inverted_hex_summary(const HexStageResult& result);

// The free end whose layers hold hex layer `layer` (an index into
// sweep.end_zones: the first such), or -1 (mid-sweep, a junction, or no free
// end). inverted_hex_summary's "min end" / "max end", and the hexes a sweep
// end's style can spoil.
int sweep_end_zone_of(const SweepHexes& sweep, int layer);

// Vertices the optimiser must keep: the boundary corners p_c of the first and
// last layer (the base-complex corners on the cap rims; the singular curves'
// end points are found fixed from the mesh alone).
std::vector<char> sweep_locked_vertices(const SweepHexes& sweep);

}  // namespace hexsweep
