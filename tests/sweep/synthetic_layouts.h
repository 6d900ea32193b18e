#pragma once
// Analytic slice layouts for the procedural tubes of lib/shapes, so hex
// assembly, caps, resolution and optimisation are tested without the upstream
// field / slice / skeleton2d stages. Each cross-section of a tube (curve c(t),
// rotation-minimising frame N, B, elliptic twisted section) gets the five-patch
// layout of an O-grid of the section ellipse (ellipse_ogrid below); the section
// point (x, y) maps to c + x N + y B like shapes::tube places its surface.
// Quads counter-clockwise in (x, y) have normals along N x B = T, the sweep
// direction, as the SliceLayout contract demands.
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

// Section-plane position (units of the section, x along N, y along B) of every
// layout vertex of an ellipse with semi-axes a, b: Q is the rectangle
// [-s a, s a] x [-s b, s b]; perimeter vertex k sends a ray outwards whose angle
// turns linearly from one corner's bisector to the next along each side (so the
// ring cells at the inner corners q_c split the exterior 270 degrees evenly, as
// a good O-grid does); ring vertices blend the perimeter point with the ray's
// hit on the ellipse.
inline Eigen::MatrixX2d ellipse_ogrid(const LayoutTopology& topo, double a, double b, double s = 0.5) {
  const auto& res = topo.resolution;
  Eigen::MatrixX2d D(topo.vertex_count, 2);
  for (int j = 0; j <= res.n_v; ++j)
    for (int i = 0; i <= res.n_u; ++i)
      D.row(topo.inner_id(i, j)) << s * a * (2.0 * i / res.n_u - 1), s * b * (2.0 * j / res.n_v - 1);
  const double bisector[4] = {1.25 * M_PI, 1.75 * M_PI, 2.25 * M_PI, 2.75 * M_PI};
  for (int c = 0; c < 4; ++c) {
    const int k0 = topo.corner_offset[size_t(c)];
    const int len = (c % 2 == 0) ? res.n_u : res.n_v;
    for (int m = 0; m < len; ++m) {
      const int k = k0 + m;
      const double theta = bisector[c] + 0.5 * M_PI * double(m) / len;
      const Vec2 d(std::cos(theta), std::sin(theta));
      const Vec2 o = D.row(topo.ring_id(0, k)).transpose();
      // (o + t d) on the ellipse: quadratic in t, the positive root.
      const double A = d.x() * d.x() / (a * a) + d.y() * d.y() / (b * b);
      const double B = 2 * (o.x() * d.x() / (a * a) + o.y() * d.y() / (b * b));
      const double C = o.x() * o.x() / (a * a) + o.y() * o.y() / (b * b) - 1;
      const double t = (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A);
      const Vec2 e = o + t * d;
      for (int r = 1; r <= res.n_ring; ++r) {
        const double w = double(r) / res.n_ring;
        D.row(topo.ring_id(r, k)) = ((1 - w) * o + w * e).transpose();
      }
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
  const Frames f = rmf(spec.curve);
  std::vector<SliceLayout> out;
  for (int s = 0; s < count; ++s) {
    const double t = count == 1 ? t0 : t0 + (t1 - t0) * s / (count - 1);
    const int i = std::min(f.samples, int(std::lround(t * f.samples)));
    const Vec3 P = spec.curve(t), T = f.T[size_t(i)];
    const Vec3 N0 = (f.N[size_t(i)] - f.N[size_t(i)].dot(T) * T).normalized(), B0 = T.cross(N0);
    const shapes::TubeSection sec = spec.section(t);
    // shapes::tube turns the section's axes by the twist about T.
    const Vec3 N = std::cos(sec.twist) * N0 + std::sin(sec.twist) * B0, B = T.cross(N);
    const Eigen::MatrixX2d D = ellipse_ogrid(topo, sec.a, sec.b);
    SliceLayout L;
    L.level = s;
    L.component = 0;
    L.value = t;
    L.resolution = res;
    L.uv = D;
    L.V.resize(topo.vertex_count, 3);
    for (int v = 0; v < topo.vertex_count; ++v) L.V.row(v) = (P + D(v, 0) * N + D(v, 1) * B).transpose();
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
