#include "sweep/hexmesh_from_layouts.h"

#include <chrono>

#include "geometry/feature_curves.h"
#include "quality/compute_base_complex.h"

namespace hexsweep {

std::vector<char> sweep_locked_vertices(const SweepHexes& sweep) {
  std::vector<char> locked(size_t(sweep.mesh.V.rows()), 0);
  for (int v : sweep.corner_vertices) locked[size_t(v)] = 1;
  return locked;
}

HexStageResult hexmesh_from_layouts(const SweepGraph& graph, const SurfaceMesh& surface,
                                    const SurfaceProjector& projector, const HexStageConfig& config) {
  using Clock = std::chrono::steady_clock;
  HexStageResult r;
  auto t0 = Clock::now();
  r.sweep = assemble_hexes(graph, &projector, config.assemble);
  r.mesh = r.sweep.mesh;
  auto t1 = Clock::now();
  if (config.optimize_mesh) {
    const std::vector<char> locked = sweep_locked_vertices(r.sweep);
    FeatureCurves features;
    if (config.feature_angle > 0) {
      FeatureOptions fo;
      fo.angle_degrees = config.feature_angle;
      fo.min_length = config.feature_min_length *
                      (surface.V.colwise().maxCoeff() - surface.V.colwise().minCoeff()).norm();
      features = detect_feature_curves(surface, fo);
    }
    r.feature_chains = int(features.chains.size());
    r.feature_corners = int(features.corners.size());
    r.optimization = optimize_hex_mesh(r.mesh, &projector, config.optimize, &locked, &features);
  }
  auto t2 = Clock::now();
  r.scaled_jacobian = scaled_jacobians(r.mesh);
  r.quality = summarize_quality(r.scaled_jacobian);
  r.base_complex = compute_base_complex(r.mesh);
  r.fidelity = measure_fidelity(r.mesh, surface, projector);
  auto t3 = Clock::now();
  r.seconds_assemble = std::chrono::duration<double>(t1 - t0).count();
  r.seconds_optimize = std::chrono::duration<double>(t2 - t1).count();
  r.seconds_quality = std::chrono::duration<double>(t3 - t2).count();
  return r;
}

}  // namespace hexsweep
