#pragma once
// Analytic slice layouts for the procedural tubes of lib/shapes, so hex
// assembly, caps, resolution and optimisation are tested without the upstream
// field / slice / skeleton2d stages. Each cross-section of a tube (curve c(t),
// rotation-minimising frame N, B, elliptic twisted section) gets the five-patch
// layout of a unit-disk O-grid: the inner quad Q is the square [-s, s]^2, ring
// vertex k at depth r blends the square's perimeter point k with its radial
// projection onto the unit circle; the disk point (x, y) maps to
// c + a x' N + b y' B with (x', y') = (x, y) rotated by the section's twist,
// exactly like shapes::tube parameterises the surface. Quads counter-clockwise
// in (x, y) have normals along N x B = T, the sweep direction, as the
// SliceLayout contract demands.
#include <cmath>
#include <functional>
#include <vector>

#include "shapes/procedural.h"
#include "skeleton2d/slice_layout.h"

namespace hexsweep::testing {

struct TubeSpec {
  std::function<Vec3(double)> curve;
  std::function<shapes::TubeSection(double)> section;
};

inline TubeSpec cylinder_spec(double radius = 1.0, double height = 4.0) {
  return {[height](double t) { return Vec3(0, 0, height * t); },
          [radius](double) { return shapes::TubeSection{radius, radius, 0.0}; }};
}

inline TubeSpec bent_tube_spec(double R = 3.0, double r = 1.0) {
  return {[R](double t) {
            const double phi = 0.5 * M_PI * t;
            return Vec3(R * std::cos(phi), R * std::sin(phi), 0);
          },
          [r](double) { return shapes::TubeSection{r, r, 0.0}; }};
}

// Same parameters as shapes::twisted_u_tube().
inline TubeSpec twisted_u_tube_spec(double R = 2.0, double r = 0.8, double leg = 3.0, double twist = 0.5 * M_PI,
                                    double aspect = 0.6) {
  const double arc = M_PI * R, total = 2 * leg + arc;
  return {[=](double t) {
            const double s = t * total;
            if (s <= leg) return Vec3(-R, s, 0);
            if (s <= leg + arc) {
              const double phi = M_PI - (s - leg) / R;
              return Vec3(R * std::cos(phi), leg + R * std::sin(phi), 0);
            }
            return Vec3(R, leg - (s - leg - arc), 0);
          },
          [=](double t) { return shapes::TubeSection{r, aspect * r, twist * t}; }};
}

// Unit-disk position of every layout vertex (see file comment); s = half size of Q.
inline Eigen::MatrixX2d disk_ogrid(const LayoutTopology& topo, double s = 0.5) {
  const auto& res = topo.resolution;
  Eigen::MatrixX2d D(topo.vertex_count, 2);
  for (int j = 0; j <= res.n_v; ++j)
    for (int i = 0; i <= res.n_u; ++i)
      D.row(topo.inner_id(i, j)) << s * (2.0 * i / res.n_u - 1), s * (2.0 * j / res.n_v - 1);
  for (int k = 0; k < topo.loop_length(); ++k) {
    const Vec2 sq = D.row(topo.ring_id(0, k)).transpose();
    const Vec2 circ = sq.normalized();
    for (int r = 1; r <= res.n_ring; ++r) {
      const double w = double(r) / res.n_ring;
      D.row(topo.ring_id(r, k)) = ((1 - w) * sq + w * circ).transpose();
    }
  }
  return D;
}

// Rotation-minimising frame along the curve (double reflection, fine sampling),
// started like shapes::tube: N(0) is any_perpendicular(T(0)).
struct Frames {
  std::vector<Vec3> P, T, N;
  int samples = 0;
};

inline Frames rmf(const std::function<Vec3(double)>& curve, int samples = 4000) {
  Frames f;
  f.samples = samples;
  f.P.resize(size_t(samples) + 1);
  f.T.resize(size_t(samples) + 1);
  f.N.resize(size_t(samples) + 1);
  const double h = 1e-5;
  for (int i = 0; i <= samples; ++i) {
    const double t = double(i) / samples;
    f.P[size_t(i)] = curve(t);
    f.T[size_t(i)] = (curve(std::min(1.0, t + h)) - curve(std::max(0.0, t - h))).normalized();
  }
  const Vec3 t0 = f.T[0];
  const Vec3 a = std::abs(t0.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  f.N[0] = (a - a.dot(t0) * t0).normalized();
  for (int i = 0; i < samples; ++i) {
    const Vec3 v1 = f.P[size_t(i) + 1] - f.P[size_t(i)];
    const double c1 = v1.squaredNorm();
    const Vec3 rL = f.N[size_t(i)] - (2 / c1) * v1.dot(f.N[size_t(i)]) * v1;
    const Vec3 tL = f.T[size_t(i)] - (2 / c1) * v1.dot(f.T[size_t(i)]) * v1;
    const Vec3 v2 = f.T[size_t(i) + 1] - tL;
    const double c2 = v2.squaredNorm();
    Vec3 n = c2 > 1e-30 ? Vec3(rL - (2 / c2) * v2.dot(rL) * v2) : rL;
    f.N[size_t(i) + 1] = (n - n.dot(f.T[size_t(i) + 1]) * f.T[size_t(i) + 1]).normalized();
  }
  return f;
}

// `count` layouts at t = t0 .. t1 (inclusive, equally spaced in t).
inline std::vector<SliceLayout> tube_layouts(const TubeSpec& spec, const LayoutResolution& res, int count,
                                             double t0 = 0.01, double t1 = 0.99) {
  const LayoutTopology topo = layout_topology(res);
  const Eigen::MatrixX2d D = disk_ogrid(topo);
  const Frames f = rmf(spec.curve);
  std::vector<SliceLayout> out;
  for (int s = 0; s < count; ++s) {
    const double t = count == 1 ? t0 : t0 + (t1 - t0) * s / (count - 1);
    const int i = std::min(f.samples, int(std::lround(t * f.samples)));
    const Vec3 P = spec.curve(t), T = f.T[size_t(i)];
    const Vec3 N = (f.N[size_t(i)] - f.N[size_t(i)].dot(T) * T).normalized(), B = T.cross(N);
    const shapes::TubeSection sec = spec.section(t);
    SliceLayout L;
    L.level = s;
    L.component = 0;
    L.value = t;
    L.resolution = res;
    L.uv = D;
    L.V.resize(topo.vertex_count, 3);
    const double c = std::cos(sec.twist), sn = std::sin(sec.twist);
    for (int v = 0; v < topo.vertex_count; ++v) {
      const double x = D(v, 0), y = D(v, 1);
      const double xr = c * x - sn * y, yr = sn * x + c * y;
      L.V.row(v) = (P + sec.a * xr * N + sec.b * yr * B).transpose();
    }
    for (size_t k = 0; k < 4; ++k) {
      L.boundary_corners[k] = L.V.row(topo.boundary_corner[k]).transpose();
      L.inner_corners[k] = L.V.row(topo.inner_corner[k]).transpose();
    }
    L.corner_rule = "synthetic";
    out.push_back(std::move(L));
  }
  return out;
}

}  // namespace hexsweep::testing
