#include "sweep/hexmesh_from_layouts.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <chrono>
#include <sstream>

#include "geometry/feature_curves.h"
#include "quality/compute_base_complex.h"
#include "quality/trilinear_jacobian.h"

namespace hexsweep {

std::vector<char> sweep_locked_vertices(const SweepHexes& sweep) {
  std::vector<char> locked(size_t(sweep.mesh.V.rows()), 0);
  for (int v : sweep.corner_vertices) locked[size_t(v)] = 1;
  return locked;
}

int sweep_end_zone_of(const SweepHexes& sweep, int layer) {
  for (size_t z = 0; z < sweep.end_zones.size(); ++z)
    if (sweep.end_zones[z].holds(layer)) return int(z);
  return -1;
}

std::string inverted_hex_summary(const HexStageResult& r) {
  std::vector<int> layers;
  for (Eigen::Index e = 0; e < r.scaled_jacobian.size(); ++e)
    if (r.scaled_jacobian[e] <= 0) layers.push_back(e < r.sweep.hex_layer.size() ? r.sweep.hex_layer[e] : -1);
  if (layers.empty()) return "";
  std::sort(layers.begin(), layers.end());
  layers.erase(std::unique(layers.begin(), layers.end()), layers.end());
  std::ostringstream s;
  const int n_w = r.sweep.n_w;
  s << (r.scaled_jacobian.array() <= 0).count() << " inverted hexes";
  if (layers.front() < 0 || n_w <= 0) return s.str();
  s << ", in layer" << (layers.size() > 1 ? "s " : " ");
  bool near_min = false, near_max = false, middle = false;
  for (size_t i = 0; i < layers.size();) {
    size_t j = i;
    while (j + 1 < layers.size() && layers[j + 1] == layers[j] + 1) ++j;
    s << (i ? ", " : "") << layers[i];
    if (j > i) s << "-" << layers[j];
    i = j + 1;
  }
  for (int l : layers) {
    const int z = sweep_end_zone_of(r.sweep, l);
    near_min |= z >= 0 && r.sweep.end_zones[size_t(z)].side == 0;
    near_max |= z >= 0 && r.sweep.end_zones[size_t(z)].side == 1;
    middle |= z < 0;
  }
  s << " of " << n_w << " (";
  std::string where;
  if (near_min) where += "min end";
  if (middle) where += std::string(where.empty() ? "" : ", ") + "mid-sweep";
  if (near_max) where += std::string(where.empty() ? "" : ", ") + "max end";
  s << where << ")";
  return s.str();
}

HexStageResult hexmesh_from_layouts(const SweepGraph& graph, const SurfaceMesh& surface,
                                    const SurfaceProjector& projector, const HexStageConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepHexes sweep = assemble_hexes(graph, &projector, config.assemble);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return finish_hex_stage(std::move(sweep), seconds, surface, projector, config);
}

HexStageResult finish_hex_stage(SweepHexes sweep, double seconds_assemble, const SurfaceMesh& surface,
                                const SurfaceProjector& projector, const HexStageConfig& config) {
  using Clock = std::chrono::steady_clock;
  HexStageResult r;
  r.sweep = std::move(sweep);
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
    r.optimization = optimize_hex_mesh(r.mesh, &projector, config.optimize, &locked,
                                       config.feature_angle > 0 ? &features : nullptr);
  }
  auto t2 = Clock::now();
  // Independent read-only measures of the finished mesh, each writing its
  // own result: run side by side (the base complex is the longest, 3 s of
  // the 4.6 s at 1M hexes). Each is deterministic on its own, so the result
  // does not depend on the thread count.
  tbb::parallel_invoke(
      [&] {
        r.scaled_jacobian = scaled_jacobians(r.mesh);
        r.quality = summarize_quality(r.scaled_jacobian);
        r.folded_inside = hexes_folded_inside(r.mesh, r.scaled_jacobian);
        r.aspect = summarize_aspect(r.mesh);
        r.shear = sweep_shear(r.mesh, r.sweep.hex_layer, r.sweep.n_w);
      },
      [&] { r.base_complex = compute_base_complex(r.mesh, r.sweep.seam_faces); },
      [&] { r.fidelity = measure_fidelity(r.mesh, surface, projector); });
  auto t3 = Clock::now();
  r.seconds_assemble = seconds_assemble;
  r.seconds_optimize = std::chrono::duration<double>(t2 - t1).count();
  r.seconds_quality = std::chrono::duration<double>(t3 - t2).count();
  return r;
}

}  // namespace hexsweep
