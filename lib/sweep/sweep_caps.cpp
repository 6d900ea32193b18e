#include "sweep/sweep_caps.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mesh/error.h"

namespace hexsweep {
namespace {

// Möller-Trumbore: ray parameter of the hit of o + t d with triangle (a, b, c), or -1.
double ray_triangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return -1;
  const double inv = 1.0 / det;
  const Vec3 s = o - a;
  const double u = s.dot(p) * inv;
  if (u < -1e-12 || u > 1 + 1e-12) return -1;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < -1e-12 || u + v > 1 + 1e-12) return -1;
  return e2.dot(q) * inv;
}

// Triangles whose bounding box meets the box [lo, hi] grown by `reach`: the
// candidates for rays leaving the volume near an end (within a few layout
// diameters).
std::vector<int> triangles_near_box(const SurfaceMesh& surface, const Vec3& lo, const Vec3& hi, double reach) {
  std::vector<int> near;
  for (int f = 0; f < surface.F.rows(); ++f) {
    Vec3 tlo = surface.V.row(surface.F(f, 0)).transpose(), thi = tlo;
    for (int k = 1; k < 3; ++k) {
      tlo = tlo.cwiseMin(surface.V.row(surface.F(f, k)).transpose());
      thi = thi.cwiseMax(surface.V.row(surface.F(f, k)).transpose());
    }
    if (((tlo.array() <= (hi.array() + reach)) && (thi.array() >= (lo.array() - reach))).all()) near.push_back(f);
  }
  return near;
}

}  // namespace

CapResult cap_layout(const SliceLayout& end, const SliceLayout& neighbour, const SurfaceProjector& projector) {
  const LayoutTopology topo = layout_topology(end.resolution);
  if (end.V.rows() != topo.vertex_count || neighbour.V.rows() != topo.vertex_count)
    throw InternalError("cap_layout: layouts do not match their resolution");
  const SurfaceMesh& surface = projector.surface();
  const int n = topo.vertex_count;

  // One direction for every ray: the end's mean sweep direction. Each
  // vertex's own (from its neighbour layout through it) converges where the
  // sweep narrows, and on a thin tip oblique to the level sets neighbouring
  // rays cross before they leave the volume: the cap layout folds over the
  // tip (the bunny's ear tips with examples/bunny.json: 9 of 39 inverted
  // top-layer hexes had their cap face turned over; 6 inverted hexes left
  // after the untangler, 1 with parallel rays). Parallel rays cannot cross:
  // the cap is the end layout projected along one direction, one to one
  // wherever the end surface is a height field over it in that direction
  // (a flat end face, a dome).
  Vec3 mean_dir = (end.V - neighbour.V).colwise().sum().transpose();
  if (mean_dir.norm() == 0) throw TopologyError("cap: the last two slice layouts coincide");
  mean_dir.normalize();
  // Candidate triangles: those near the end layout (a ray leaving the volume
  // near the end of the sweep exits within a few layout diameters).
  const Vec3 lo = end.V.colwise().minCoeff().transpose(), hi = end.V.colwise().maxCoeff().transpose();
  const double reach = 2.0 * (hi - lo).norm() + 1e-12;
  const std::vector<int> near = triangles_near_box(surface, lo, hi, reach);

  std::vector<char> on_boundary(size_t(n), 0);
  for (int v : topo.boundary_loop) on_boundary[size_t(v)] = 1;

  CapResult result;
  result.layout = end;
  std::vector<double> travel(size_t(n), 0.0);
  std::vector<char> missed(size_t(n), 0);
  // Interior vertices: first exit of the ray along the mean sweep direction.
  tbb::parallel_for(0, n, [&](int v) {
    if (on_boundary[size_t(v)]) return;
    const Vec3 o = end.V.row(v).transpose();
    const Vec3& d = mean_dir;
    double best = std::numeric_limits<double>::infinity();
    for (int f : near) {
      const double t = ray_triangle(o, d, surface.V.row(surface.F(f, 0)).transpose(),
                                    surface.V.row(surface.F(f, 1)).transpose(),
                                    surface.V.row(surface.F(f, 2)).transpose());
      if (t >= 0 && t < best) best = t;
    }
    Vec3 p;
    if (std::isfinite(best)) {
      p = o + best * d;
    } else {
      p = projector.closest(o).point;
      missed[size_t(v)] = 1;
    }
    result.layout.V.row(v) = p.transpose();
    travel[size_t(v)] = (p - o).norm();
  });
  // Boundary vertices follow their inner neighbour's travel along the surface.
  const int L = topo.loop_length(), nr = end.resolution.n_ring;
  for (int k = 0; k < L; ++k) {
    const int b = topo.ring_id(nr, k), a = topo.ring_id(nr - 1, k);
    const Vec3 o = end.V.row(b).transpose();
    const Vec3 p = projector.closest(o + travel[size_t(a)] * mean_dir).point;
    result.layout.V.row(b) = p.transpose();
    travel[size_t(b)] = (p - o).norm();
  }
  for (size_t c = 0; c < 4; ++c) {
    result.layout.boundary_corners[c] = result.layout.V.row(topo.boundary_corner[c]).transpose();
    result.layout.inner_corners[c] = result.layout.V.row(topo.inner_corner[c]).transpose();
  }
  result.layout.level = -1;
  result.layout.corner_rule = "cap";
  for (int v = 0; v < n; ++v) {
    result.mean_travel += travel[size_t(v)] / n;
    result.max_travel = std::max(result.max_travel, travel[size_t(v)]);
    result.ray_misses += missed[size_t(v)];
  }
  // Extrapolate the iso value by the travel so resampled values stay monotone.
  const double dist = (end.V - neighbour.V).rowwise().norm().mean();
  if (dist > 0) result.layout.value = end.value + (end.value - neighbour.value) * result.mean_travel / dist;
  return result;
}

std::vector<Vec3> first_exits(const std::vector<Vec3>& origins, const std::vector<Vec3>& dirs,
                              const SurfaceProjector& projector, int* misses) {
  const SurfaceMesh& surface = projector.surface();
  std::vector<Vec3> out(origins.size());
  if (origins.empty()) return out;
  Vec3 lo = origins[0], hi = origins[0];
  for (const Vec3& o : origins) lo = lo.cwiseMin(o), hi = hi.cwiseMax(o);
  const std::vector<int> near = triangles_near_box(surface, lo, hi, 2.0 * (hi - lo).norm() + 1e-12);
  std::vector<char> missed(origins.size(), 0);
  tbb::parallel_for(size_t(0), origins.size(), [&](size_t i) {
    double best = std::numeric_limits<double>::infinity();
    for (int f : near) {
      const double t = ray_triangle(origins[i], dirs[i], surface.V.row(surface.F(f, 0)).transpose(),
                                    surface.V.row(surface.F(f, 1)).transpose(),
                                    surface.V.row(surface.F(f, 2)).transpose());
      if (t >= 0 && t < best) best = t;
    }
    if (std::isfinite(best)) {
      out[i] = origins[i] + best * dirs[i];
    } else {
      out[i] = projector.closest(origins[i]).point;
      missed[i] = 1;
    }
  });
  if (misses) *misses += int(std::count(missed.begin(), missed.end(), 1));
  return out;
}

}  // namespace hexsweep
